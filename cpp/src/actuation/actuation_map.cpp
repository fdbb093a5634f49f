#include "actmap/actuation/actuation_map.hpp"

#include "actmap/actuation/morphology.hpp"
#include "actmap/errors.hpp"
#include "visibility_sweep.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <memory>
#include <set>
#include <thread>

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

// Eq. 8 under line of sight: out(q) = min{distance(p) : p in L, |p - q| <= a, p sees q}, -1
// when none. `disk` is the disk min-filter of `distance` (the same minimum without the
// visibility condition), a lower bound, so a viewer stops as soon as it reaches it. Viewers
// that provably need no sweep (each proof inline) are settled from `disk` directly:
// - disk(q) < 0: nothing of L lies within a, so nothing is seen either;
// - q an obstacle: q's own square meets every segment from q, nothing sees it;
// - no obstacle in the (2a + 1)-box around q: by (Box) q sees every pixel of its disk;
// - q in L with distance(q) = disk(q): q sees itself and attains the lower bound.
// The others are swept (visibility_sweep.hpp), the bound ending most sweeps early.
std::vector<std::int32_t> line_of_sight_min_filter(const grid::OccupancyView& map,
                                                   const std::vector<std::int32_t>& distance,
                                                   const std::vector<std::int32_t>& disk,
                                                   int radius) {
    const int rows = map.rows;
    const int cols = map.cols;
    constexpr std::int32_t inf = std::numeric_limits<std::int32_t>::max();
    // Summed-area table of obstacles: "any obstacle in a box" in O(1).
    const std::size_t pc = static_cast<std::size_t>(cols) + 1;
    std::vector<std::int32_t> sat((static_cast<std::size_t>(rows) + 1) * pc, 0);
    for (int r = 0; r < rows; ++r) {
        std::int32_t run = 0;
        for (int c = 0; c < cols; ++c) {
            run += map.occupied(r, c) ? 1 : 0;
            sat[(r + 1) * pc + c + 1] = sat[r * pc + c + 1] + run;
        }
    }
    const int R = std::min(radius, rows + cols);
    std::vector<int> half(R + 1);
    for (int d = 0; d <= R; ++d) {
        half[d] = disk_half_width(R, d);
    }
    // The values a visitor scans, row-major and transposed (octant lines are rows or columns).
    const std::size_t size = map.size();
    std::vector<std::int32_t> val(size), val_t(size);
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
            const std::int32_t d = distance[static_cast<std::size_t>(r) * cols + c];
            const std::int32_t v = d >= 0 ? d : inf;
            val[static_cast<std::size_t>(r) * cols + c] = v;
            val_t[static_cast<std::size_t>(c) * rows + r] = v;
        }
    }
    detail::VisibilitySweep sweep(map.data, rows, cols);
    std::vector<std::int32_t> out(size, -1);
    for (int r = 0; r < rows; ++r) {
        const int r0 = std::max(0, r - R);
        const int r1 = std::min(rows, r + R + 1);
        for (int c = 0; c < cols; ++c) {
            const std::size_t q = static_cast<std::size_t>(r) * cols + c;
            const std::int32_t bound = disk[q];
            if (bound < 0 || map.occupied(r, c)) {
                continue;
            }
            const int c0 = std::max(0, c - R);
            const int c1 = std::min(cols, c + R + 1);
            if (sat[r1 * pc + c1] - sat[r0 * pc + c1] - sat[r1 * pc + c0] + sat[r0 * pc + c0] ==
                    0 ||
                distance[q] == bound) {
                out[q] = bound;
                continue;
            }
            std::int32_t best = inf;
            sweep.sweep(r, c, R, half, [&](const detail::Span& s) {
                const std::int32_t* line =
                    s.along_row ? val.data() + static_cast<std::size_t>(s.fixed) * cols
                                : val_t.data() + static_cast<std::size_t>(s.fixed) * rows;
                for (int i = s.lo; i <= s.hi; ++i) {
                    best = std::min(best, line[i]);
                }
                return best == bound;
            });
            out[q] = best == inf ? -1 : best;
        }
    }
    return out;
}

} // namespace

ActuationMap compute_actuation_map(const grid::OccupancyView& map, const RobotModel& robot,
                                   int connectivity) {
    validate(map, robot, connectivity);
    const int rows = map.rows;
    const int cols = map.cols;
    const std::size_t size = map.size();

    // Eq. 1-2: C_free by the exact squared EDT.
    std::vector<std::uint8_t> free = free_configuration_space(map, robot.radius);
    const std::size_t start = static_cast<std::size_t>(robot.start_row) * cols + robot.start_col;
    if (free[start] == 0) {
        throw RobotError(who(robot) + ": start (" + std::to_string(robot.start_row) + ", " +
                         std::to_string(robot.start_col) + ") is outside C_free (an obstacle " +
                         "or the image edge lies within radius " + std::to_string(robot.radius) +
                         " px)");
    }

    // Eq. 3 and 5 in one BFS. The state lives on a grid padded by one blocked pixel on each
    // side, so neighbour lookups need no bounds checks: -2 blocked, -1 free and unvisited,
    // >= 0 the BFS distance.
    const int pcols = cols + 2;
    std::vector<std::int32_t> state(static_cast<std::size_t>(rows + 2) * pcols, -2);
    for (int r = 0; r < rows; ++r) {
        const std::uint8_t* f = free.data() + static_cast<std::size_t>(r) * cols;
        std::int32_t* s = state.data() + static_cast<std::size_t>(r + 1) * pcols + 1;
        for (int c = 0; c < cols; ++c) {
            s[c] = f[c] != 0 ? -1 : -2;
        }
    }
    const std::ptrdiff_t p = pcols;
    const std::ptrdiff_t offsets8[] = {-p - 1, -p, -p + 1, -1, 1, p - 1, p, p + 1};
    const std::ptrdiff_t offsets4[] = {-p, -1, 1, p};
    const std::ptrdiff_t* offsets = connectivity == 8 ? offsets8 : offsets4;
    const int n_offsets = connectivity;
    std::vector<std::uint32_t> queue;
    const auto pstart = static_cast<std::uint32_t>((robot.start_row + 1) * p + robot.start_col + 1);
    state[pstart] = 0;
    queue.push_back(pstart);
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::uint32_t u = queue[head];
        const std::int32_t next = state[u] + 1;
        for (int k = 0; k < n_offsets; ++k) {
            const auto v = static_cast<std::uint32_t>(u + offsets[k]);
            if (state[v] == -1) {
                state[v] = next;
                queue.push_back(v);
            }
        }
    }
    std::vector<std::uint32_t>().swap(queue);

    std::vector<std::int32_t> distance(size);
    std::vector<std::uint8_t> navigable(size);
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
    std::vector<std::int32_t> cost = disk_min_filter(distance.data(), rows, cols, reach);
    // Line of sight changes nothing when the reach stays within the body (Body lemma in
    // line_of_sight.hpp), so only a longer reach pays for the sweeps.
    if (robot.line_of_sight && reach > robot.radius) {
        cost = line_of_sight_min_filter(map, distance, cost, reach);
    }
    std::vector<std::uint8_t> actuation(size);
    for (std::size_t i = 0; i < size; ++i) {
        actuation[i] = cost[i] >= 0 ? 1 : 0;
        cost[i] = cost[i] >= 0 ? cost[i] + 1 : -1;
    }
    return ActuationMap(robot, connectivity, rows, cols, std::move(free), std::move(navigable),
                        std::move(actuation), std::move(distance), std::move(cost));
}

std::vector<ActuationMap> compute_actuation_maps(const grid::OccupancyView& map,
                                                 const std::vector<RobotModel>& robots,
                                                 int connectivity) {
    std::set<std::string> names;
    for (const auto& robot : robots) {
        if (!names.insert(robot.name).second) {
            throw RobotError(who(robot) + ": duplicate robot name");
        }
    }
    const std::size_t n = robots.size();
    std::vector<std::unique_ptr<ActuationMap>> results(n);
    std::vector<std::exception_ptr> errors(n);
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
        for (std::size_t i = next++; i < n; i = next++) {
            try {
                results[i] = std::make_unique<ActuationMap>(
                    compute_actuation_map(map, robots[i], connectivity));
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    const std::size_t hw = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t n_threads = std::min(n, hw);
    std::vector<std::thread> threads;
    for (std::size_t t = 1; t < n_threads; ++t) {
        threads.emplace_back(worker);
    }
    worker(); // the calling thread works too
    for (auto& t : threads) {
        t.join();
    }
    for (const auto& e : errors) {
        if (e) {
            std::rethrow_exception(e);
        }
    }
    std::vector<ActuationMap> out;
    out.reserve(n);
    for (auto& r : results) {
        out.push_back(std::move(*r));
    }
    return out;
}

} // namespace actmap::actuation
