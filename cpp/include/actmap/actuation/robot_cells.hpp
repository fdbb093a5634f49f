#pragma once
/// \file
/// One robot's view of the waypoint grid: where it can stand, move and actuate.

#include <cstdint>
#include <string>
#include <vector>

namespace actmap::actuation {

/// Per-robot facts of a WaypointGrid (see waypoint_grid.hpp for the rules).
struct RobotCells {
    std::string name;                         ///< robot name
    std::int32_t start = -1;                  ///< cell id holding the start pixel
    std::vector<std::int32_t> cells;          ///< cell ids holding a navigable pixel, ascending
    std::vector<std::int32_t> edges;          ///< flattened (a, b) pairs, a < b, ascending
    std::vector<std::int32_t> reach;          ///< flattened (from cell, goal cell id), ascending
    std::vector<std::int32_t> estimated_cost; ///< per goal: ceil(AM(centre) / s_r) (eq. 9), -1
    std::vector<std::int32_t> task_cost;      ///< per goal: optimal actions in the task, -1
    std::vector<std::uint8_t> feasible;       ///< per goal: estimated_cost >= 0
};

} // namespace actmap::actuation
