#pragma once
/// \file
/// A goal agenda for one coverage robot: its goals cut into parts of nearby goals, planned one
/// part after the other, each from the cell where the last one's plan ended (FF's goal agenda,
/// Koehler & Hoffmann, JAIR 12, 2000, there ordered by goal orderings; here, where no goal
/// ever undoes another, by where the goals lie).
///
/// Why: one search over all of a robot's goals evaluates every state against every open goal
/// (the FF heuristic's relaxed plan reaches all of them), so its time grows with goals x plan
/// steps, i.e. with the square of the robot's share of the building. A part's task holds only
/// the cells that matter to that part's goals (relevant_facts from the part's start), so each
/// evaluation sees at most `part_goals` goals, and the whole robot costs about its goals x
/// part_goals. The stop re-ordering (tour_improvement.hpp) then orders the stops over the
/// robot's whole cell graph, as it does after one search.
///
/// Exact: every part's plan is a plan of the robot's task from the state the parts before it
/// left (the coverage domain never deletes (actuated ..), and relevant_facts' argument holds
/// from any start on the robot's graph), so their concatenation is a plan of the robot's task,
/// and it is found whenever the robot's task is solvable (every goal it was given is reached
/// from some cell connected to wherever it stands). With no more goals than `part_goals`
/// there is one part, the goals in the order given: the task and plan of one search.

#include "actmap/actuation/waypoint_grid.hpp"
#include "actmap/coverage/tour_improvement.hpp"
#include "actmap/planning/search/solve.hpp"

#include <cstdint>
#include <vector>

namespace actmap::coverage {

/// One robot's goals in agenda order.
struct GoalAgenda {
    int robot = -1;                               ///< index in grid.robots()
    std::vector<std::vector<std::int32_t>> parts; ///< goal cell ids, planned in this order
    int margin = 0; ///< relevant_facts' margin for each part; -1: the robot's whole cell graph
};

/// What planning an agenda gave: the counters of its parts' searches summed (their peak
/// memory the largest; the times include building each part's task, as grounding_time; the
/// status and limit those of the first part that found no plan, else solved) and, when
/// solved, the robot's plan as steps (cells), the parts' plans one after the other.
struct AgendaPlan {
    planning::SearchResult search; ///< status, stats; plan left empty (operator ids differ
                                   ///< between the parts' tasks: `steps` is the plan)
    std::vector<CoverageStep> steps;
    int parts_planned = 0; ///< parts whose search found a plan
};

/// The agenda of `goals` (cell ids of goals of robot `robot`, no repeats): one part, the goals
/// as given, when there are at most `part_goals` (>= 1) of them; otherwise ceil(n /
/// part_goals) parts of consecutive goals along a Hilbert curve over the waypoint grid (cells
/// close on the curve are close on the map), each part's goals ascending, the parts ordered as
/// an open path from the robot's start through their centroids (nearest neighbour, then
/// 2-opt). Throws GridError for a robot index or cell id outside the grid.
GoalAgenda goal_agenda(const actuation::WaypointGrid& grid, int robot,
                       const std::vector<std::int32_t>& goals, int part_goals, int margin = 0);

/// Plans `agenda` (see the file comment). The limits of `options` hold for the whole agenda:
/// its time limit and deadline for all parts together, its expansion limit for the parts'
/// expansions summed, its memory limit for each part's search. Throws GridError for an agenda
/// that does not fit the grid, InputError for unusable limits.
AgendaPlan solve_agenda(const actuation::WaypointGrid& grid, const GoalAgenda& agenda,
                        const planning::SolveOptions& options = {});

/// solve_agenda() for every agenda in parallel threads (as planning::solve_many: at most
/// worker_threads() at once, the deadline and stop flag shared); results in order.
std::vector<AgendaPlan> solve_agendas(const actuation::WaypointGrid& grid,
                                      const std::vector<GoalAgenda>& agendas,
                                      const planning::SolveOptions& options = {});

} // namespace actmap::coverage
