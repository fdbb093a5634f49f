#pragma once
// Private to the library: what compute_actuation_maps and the waypoint grid built straight
// from robots (waypoint_grid.hpp) share, so that both compute the same maps the same way.

#include "actmap/actuation/actuation_map.hpp"
#include "actmap/actuation/waypoint_grid.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace actmap::actuation::detail {

/// The robots' names, checked against the rule and for unique PDDL names (RobotError): what
/// every batch checks before any of its threads starts.
std::vector<std::string> checked_team_names(const std::vector<RobotModel>& robots);

/// The squared distance transform that every robot's map on `map` reads, computed once for
/// `robots` robots; empty when there is one robot or the map is one the per-robot checks
/// refuse (their errors then stay per robot).
std::vector<std::int32_t> shared_squared_distance(const grid::OccupancyView& map,
                                                  std::size_t robots,
                                                  const std::atomic<bool>* stop = nullptr);

/// compute_actuation_map with that transform (empty: computed for this robot alone) and the
/// keepout mask (empty: none); `stop` may be null (stop_flag.hpp).
ActuationMap compute_actuation_map(const grid::OccupancyView& map, const RobotModel& robot,
                                   int connectivity,
                                   const std::vector<std::int32_t>& squared_distance,
                                   const grid::OccupancyView& keepout,
                                   const std::atomic<bool>* stop = nullptr);

/// The map of a robot whose L and A are `given` (a run's persisted masks, holding the start:
/// masks_hold_start): eq. 5 by a BFS inside L from the start, and eq. 8's cost at the goal
/// centres `goal_pixels` (flattened (row, col)) only, the one place robot_cells reads it
/// (eq. 9), over the same disk as disk_min_filter's, or with line of sight the same
/// visibility sweep as robot_cells' reach; -1 elsewhere. C_free is not kept by a run: L
/// stands for it (robot_cells does not read it). So the cells are those of the map computed
/// afresh, without the squared EDT, the erosion or the whole-image min-filter.
ActuationMap map_from_masks(const grid::OccupancyView& map, const RobotModel& robot,
                            int connectivity, const ActuationMasks& given,
                            const std::vector<std::int32_t>& goal_pixels,
                            const std::atomic<bool>* stop = nullptr);

/// Whether a robot's given masks can stand for its map: both of the map's size, the start on
/// the map and in L (then L, the component of the start, is the same set).
bool masks_hold_start(const ActuationMasks* given, const RobotModel& robot,
                      const grid::OccupancyView& map);

} // namespace actmap::actuation::detail
