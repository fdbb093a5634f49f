#pragma once
/// \file
/// A robot as the actuation code sees it: a disk-shaped body and a disk-shaped reach, optionally
/// cut by line of sight (line_of_sight.hpp), and the rule its name follows.
///
/// The name rule, one for the whole project (Python checks the same rule once, where a scenario
/// file is read: actmap.scenario.check_name): a name is a PDDL name, a letter then letters,
/// digits, '_' or '-', at most kMaxRobotName characters (it also names files:
/// routes/<robot>.yaml, agents/<robot>.pddl), and not a waypoint name wp_<row>_<col> in any case
/// (robots and waypoints are objects of one problem). PDDL is case-insensitive, so a robot's
/// PDDL object is its name in lower case (pddl_name()): that is how it appears in facts and
/// plans, and two names that agree in it are one robot. Everywhere else (messages, reports,
/// file names, the problem text's object list) the name is written as given.

#include <cstddef>
#include <string>
#include <vector>

namespace actmap::actuation {

/// A robot model in pixels: body radius, actuation radius and start pixel (row, col).
struct RobotModel {
    std::string name;          ///< unique name (the rule above), carried in every error about it
    int radius = 0;            ///< body radius in pixels (the structuring element R_i of eq. 1)
    int start_row = 0;         ///< start pixel r_i^0, image row
    int start_col = 0;         ///< start pixel r_i^0, image column
    int actuation_radius = -1; ///< reach in pixels; -1 means "equal to radius" (the paper's case)
    /// Reach only what the robot sees from where it stands (line_of_sight.hpp); false is the
    /// paper's disk, which reaches through walls.
    bool line_of_sight = false;

    /// The actuation radius in effect: `actuation_radius`, or `radius` when it is -1.
    int effective_actuation_radius() const {
        return actuation_radius < 0 ? radius : actuation_radius;
    }
};

/// The longest robot name, in characters.
inline constexpr std::size_t kMaxRobotName = 128;

/// What is wrong with `name` as a robot name (the rule above), or "" when it is one.
std::string robot_name_problem(const std::string& name);

/// The PDDL object of the robot called `name`: its name in ASCII lower case.
std::string pddl_name(const std::string& name);

/// Throws RobotError naming the robot for the first of `names` that breaks the rule or has the
/// pddl_name() of an earlier one: what the native entry points taking robots check.
void check_robot_names(const std::vector<std::string>& names);

} // namespace actmap::actuation
