#include "actmap/actuation/actuation_map.hpp"

#include "actmap/actuation/line_of_sight.hpp"
#include "actmap/actuation/morphology.hpp"
#include "actmap/errors.hpp"
#include "actuation_map_batch.hpp"
#include "huge_pages.hpp"
#include "padded_bfs.hpp"
#include "parallel_for.hpp"
#include "stop_flag.hpp"

#include <algorithm>
#include <memory>

namespace actmap::actuation {

ActuationMap::ActuationMap(RobotModel robot, int connectivity, int rows, int cols,
                           std::vector<std::uint8_t> free, std::vector<std::uint8_t> navigable,
                           std::vector<std::uint8_t> actuation, std::vector<std::int32_t> distance,
                           std::vector<std::int32_t> cost)
    : robot_(std::move(robot)), connectivity_(connectivity), rows_(rows), cols_(cols),
      free_(std::move(free)), navigable_(std::move(navigable)), actuation_(std::move(actuation)),
      distance_(std::move(distance)), cost_(std::move(cost)) {
    const std::size_t size = static_cast<std::size_t>(rows_) * cols_;
    if (free_.size() != size || navigable_.size() != size || actuation_.size() != size ||
        distance_.size() != size || cost_.size() != size) {
        throw MapError("robot '" + robot_.name + "': actuation map arrays do not match the " +
                       std::to_string(rows_) + " x " + std::to_string(cols_) + " map");
    }
}

std::size_t ActuationMap::navigable_count() const {
    return static_cast<std::size_t>(std::count(navigable_.begin(), navigable_.end(), 1));
}

std::size_t ActuationMap::actuation_count() const {
    return static_cast<std::size_t>(std::count(actuation_.begin(), actuation_.end(), 1));
}

namespace {

std::string who(const RobotModel& robot) { return "robot '" + robot.name + "'"; }

void validate(const grid::OccupancyView& map, const RobotModel& robot, int connectivity) {
    check_robot_names({robot.name}); // the name rule (robot_model.hpp) at the native entry
    if (map.data == nullptr || map.rows <= 0 || map.cols <= 0) {
        throw MapError(who(robot) + ": the occupancy grid is empty");
    }
    // The BFS addresses the padded grid with 32-bit indices.
    if ((static_cast<long long>(map.rows) + 2) * (static_cast<long long>(map.cols) + 2) >=
        (1LL << 32)) {
        throw MapError(who(robot) + ": the occupancy grid is too large (2^32 pixels or more)");
    }
    if (connectivity != 4 && connectivity != 8) {
        throw RobotError(who(robot) + ": connectivity must be 4 or 8, got " +
                         std::to_string(connectivity));
    }
    if (robot.radius < 0) {
        throw RobotError(who(robot) + ": radius must be >= 0 px, got " +
                         std::to_string(robot.radius));
    }
    if (robot.actuation_radius < -1) {
        throw RobotError(who(robot) + ": actuation radius must be >= 0 px, got " +
                         std::to_string(robot.actuation_radius));
    }
    // A free pixel needs radius + 1 pixels to every image edge, so a disk of 2r + 1 pixels must
    // fit in the smaller side; this is exactly "C_free of an empty map is not empty".
    if (2LL * robot.radius + 1 > std::min(map.rows, map.cols)) {
        throw RobotError(who(robot) + ": radius " + std::to_string(robot.radius) +
                         " px is larger than the " + std::to_string(map.rows) + " x " +
                         std::to_string(map.cols) + " map (2r + 1 must be <= min(H, W))");
    }
    const std::string start =
        "start (" + std::to_string(robot.start_row) + ", " + std::to_string(robot.start_col) + ")";
    if (!map.contains(robot.start_row, robot.start_col)) {
        throw RobotError(who(robot) + ": " + start + " lies outside the " +
                         std::to_string(map.rows) + " x " + std::to_string(map.cols) + " image");
    }
    if (map.occupied(robot.start_row, robot.start_col)) {
        throw RobotError(who(robot) + ": " + start + " is an obstacle pixel");
    }
}

void validate_keepout(const grid::OccupancyView& map, const grid::OccupancyView& keepout,
                      const RobotModel& robot) {
    if (keepout.data == nullptr) {
        return;
    }
    if (keepout.rows != map.rows || keepout.cols != map.cols) {
        throw MapError(who(robot) + ": the keepout mask is " + std::to_string(keepout.rows) +
                       " x " + std::to_string(keepout.cols) + " px but the occupancy grid is " +
                       std::to_string(map.rows) + " x " + std::to_string(map.cols));
    }
    if (keepout.occupied(robot.start_row, robot.start_col)) {
        throw RobotError(who(robot) + ": start (" + std::to_string(robot.start_row) + ", " +
                         std::to_string(robot.start_col) + ") lies in a keepout area");
    }
}

// One robot's map; `squared_distance` is the map's squared EDT when the caller computed it
// once for several robots (it does not depend on the robot), else null. Keepout pixels (an
// empty view: none) are left out of L (area_masks.hpp). `stop` (may be null) is polled by
// every pass, once per row (stop_flag.hpp).
ActuationMap compute_one(const grid::OccupancyView& map, const RobotModel& robot, int connectivity,
                         const std::vector<std::int32_t>* squared_distance,
                         const grid::OccupancyView& keepout, const std::atomic<bool>* stop) {
    validate(map, robot, connectivity);
    detail::check_stop(stop);
    const int rows = map.rows;
    const int cols = map.cols;
    const std::size_t size = map.size();

    // Eq. 1-2: C_free by the exact squared EDT.
    std::vector<std::uint8_t> free =
        squared_distance
            ? free_configuration_space(*squared_distance, robot.radius)
            : free_configuration_space(squared_distance_to_obstacles(map, stop), robot.radius);
    const std::size_t start = static_cast<std::size_t>(robot.start_row) * cols + robot.start_col;
    if (free[start] == 0) {
        throw RobotError(who(robot) + ": start (" + std::to_string(robot.start_row) + ", " +
                         std::to_string(robot.start_col) + ") is outside C_free (an obstacle " +
                         "or the image edge lies within radius " + std::to_string(robot.radius) +
                         " px)");
    }

    validate_keepout(map, keepout, robot);

    // Eq. 3 and 5 in one BFS. The state lives on a grid padded by one blocked pixel on each
    // side, so neighbour lookups need no bounds checks: -2 blocked, -1 free and unvisited,
    // >= 0 the BFS distance.
    const int pcols = cols + 2;
    std::vector<std::int32_t> state =
        actmap::detail::pixel_buffer<std::int32_t>(static_cast<std::size_t>(rows + 2) * pcols, -2);
    std::size_t n_free = 0;
    for (int r = 0; r < rows; ++r) {
        detail::check_stop(stop);
        const std::uint8_t* f = free.data() + static_cast<std::size_t>(r) * cols;
        std::int32_t* s = state.data() + static_cast<std::size_t>(r + 1) * pcols + 1;
        // C_free minus keepout: the set whose component holding the start is L. The row
        // pointer stays null without keepout, so the paper's case runs the loop it always ran.
        const std::uint8_t* k =
            keepout.data ? keepout.data + static_cast<std::size_t>(r) * cols : nullptr;
        for (int c = 0; c < cols; ++c) {
            const bool open = f[c] != 0 && (k == nullptr || k[c] == 0);
            s[c] = open ? -1 : -2;
            n_free += open;
        }
    }
    detail::padded_bfs(
        state, pcols, connectivity,
        static_cast<std::uint32_t>((robot.start_row + 1) * pcols + robot.start_col + 1), n_free,
        stop);

    std::vector<std::int32_t> distance = actmap::detail::pixel_buffer<std::int32_t>(size);
    std::vector<std::uint8_t> navigable = actmap::detail::pixel_buffer<std::uint8_t>(size);
    for (int r = 0; r < rows; ++r) {
        const std::int32_t* s = state.data() + static_cast<std::size_t>(r + 1) * pcols + 1;
        std::int32_t* d = distance.data() + static_cast<std::size_t>(r) * cols;
        std::uint8_t* n = navigable.data() + static_cast<std::size_t>(r) * cols;
        for (int c = 0; c < cols; ++c) {
            d[c] = s[c] >= 0 ? s[c] : -1;
            n[c] = s[c] >= 0 ? 1 : 0;
        }
    }
    std::vector<std::int32_t>().swap(state);

    // Eq. 4, 7, 8: the actuation space is where the disk min-filter of distance is defined.
    const int reach = robot.effective_actuation_radius();
    // Line of sight changes nothing when the reach stays within the body (Body lemma in
    // line_of_sight.hpp), so only a longer reach pays for it.
    std::vector<std::int32_t> cost =
        robot.line_of_sight && reach > robot.radius
            ? line_of_sight_min_filter(map, distance, reach, false, stop)
            : disk_min_filter(distance.data(), rows, cols, reach, stop);
    detail::check_stop(stop);
    std::vector<std::uint8_t> actuation = actmap::detail::pixel_buffer<std::uint8_t>(size);
    for (std::size_t i = 0; i < size; ++i) {
        actuation[i] = cost[i] >= 0 ? 1 : 0;
        cost[i] = cost[i] >= 0 ? cost[i] + 1 : -1;
    }
    return ActuationMap(robot, connectivity, rows, cols, std::move(free), std::move(navigable),
                        std::move(actuation), std::move(distance), std::move(cost));
}

} // namespace

ActuationMap compute_actuation_map(const grid::OccupancyView& map, const RobotModel& robot,
                                   int connectivity, const grid::OccupancyView& keepout,
                                   const std::atomic<bool>* stop) {
    return compute_one(map, robot, connectivity, nullptr, keepout, stop);
}

namespace detail {

std::vector<std::string> checked_team_names(const std::vector<RobotModel>& robots) {
    std::vector<std::string> names;
    names.reserve(robots.size());
    for (const auto& robot : robots) {
        names.push_back(robot.name);
    }
    check_robot_names(names);
    return names;
}

std::vector<std::int32_t> shared_squared_distance(const grid::OccupancyView& map,
                                                  std::size_t robots,
                                                  const std::atomic<bool>* stop) {
    // The squared EDT is the same for every robot: computed once (a quarter of a robot's time
    // on a building map), unless the map is one validate() refuses, whose errors stay per robot.
    const bool share =
        robots > 1 && map.data != nullptr && map.rows > 0 && map.cols > 0 &&
        (static_cast<long long>(map.rows) + 2) * (static_cast<long long>(map.cols) + 2) <
            (1LL << 32);
    return share ? squared_distance_to_obstacles(map, stop) : std::vector<std::int32_t>{};
}

ActuationMap compute_actuation_map(const grid::OccupancyView& map, const RobotModel& robot,
                                   int connectivity,
                                   const std::vector<std::int32_t>& squared_distance,
                                   const grid::OccupancyView& keepout,
                                   const std::atomic<bool>* stop) {
    return compute_one(map, robot, connectivity,
                       squared_distance.empty() ? nullptr : &squared_distance, keepout, stop);
}

} // namespace detail

std::vector<ActuationMap> compute_actuation_maps(const grid::OccupancyView& map,
                                                 const std::vector<RobotModel>& robots,
                                                 int connectivity,
                                                 const grid::OccupancyView& keepout,
                                                 const std::atomic<bool>* stop) {
    detail::checked_team_names(robots);
    const std::size_t n = robots.size();
    const std::vector<std::int32_t> squared_distance =
        detail::shared_squared_distance(map, n, stop);
    std::vector<std::unique_ptr<ActuationMap>> results(n);
    actmap::detail::parallel_for(n, [&](std::size_t i) {
        detail::check_stop(stop); // robots not yet started are skipped
        results[i] = std::make_unique<ActuationMap>(detail::compute_actuation_map(
            map, robots[i], connectivity, squared_distance, keepout, stop));
    });
    std::vector<ActuationMap> out;
    out.reserve(n);
    for (auto& r : results) {
        out.push_back(std::move(*r));
    }
    return out;
}

} // namespace actmap::actuation
