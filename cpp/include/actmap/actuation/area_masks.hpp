#pragma once
/// \file
/// Areas of the map beyond its obstacles: where robots may not drive (keepout) and where goals
/// are asked for (the goal area of cover and skip zones).
///
/// Both are row-major masks of the occupancy map's shape (non-zero = in the area); an empty
/// view (data == nullptr) means "no such area": no keepout, goals everywhere.
/// - keepout: no robot's centre may lie on a keepout pixel. The navigable set L of a robot is
///   then the connected component of C_free minus keepout holding its start (eq. 3 on that
///   set), and distance, actuation and cost (eq. 4-8) follow from L as before. The body disk
///   may overlap keepout: Nav2's keepout filter marks the robot centre's costmap cells, without
///   inflation unless one is configured. Keepout is not an obstacle: it blocks neither the
///   reach nor the line of sight, so goals inside stay coverable from outside.
/// - goal_area: a cell is a goal waypoint when its centre pixel is free and, with a goal area,
///   inside it (waypoint_grid.hpp).

#include "actmap/grid/occupancy_view.hpp"

namespace actmap::actuation {

/// The keepout and goal-area masks of one map (each may be empty: see the file overview).
struct AreaMasks {
    grid::OccupancyView keepout;   ///< non-zero: robots' centres may not be there
    grid::OccupancyView goal_area; ///< non-zero: goals may be there; empty: everywhere
};

} // namespace actmap::actuation
