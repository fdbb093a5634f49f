#pragma once
/// \file
/// A robot as the actuation code sees it: a disk-shaped body and a disk-shaped reach, optionally
/// cut by line of sight (line_of_sight.hpp).

#include <string>

namespace actmap::actuation {

/// A robot model in pixels: body radius, actuation radius and start pixel (row, col).
struct RobotModel {
    std::string name;          ///< unique name, carried in every error about this robot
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

} // namespace actmap::actuation
