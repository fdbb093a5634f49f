#pragma once
// Private to the library: what compute_actuation_maps and the waypoint grid built straight
// from robots (waypoint_grid.hpp) share, so that both compute the same maps the same way.

#include "actmap/actuation/actuation_map.hpp"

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

} // namespace actmap::actuation::detail
