// The goal agenda of one coverage robot: parts of nearby goals, planned one after the other
// (why, and why it is exact: goal_agenda.hpp).

#include "actmap/coverage/goal_agenda.hpp"

#include "actmap/coverage/coverage_task.hpp"
#include "actmap/errors.hpp"

#include "parallel_for.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

namespace actmap::coverage {

namespace {

using Clock = std::chrono::steady_clock;

// Position of (x, y) along the Hilbert curve filling a side x side square (side a power of
// two): the classic rotate-and-flip walk down the quadrants.
std::uint64_t hilbert_index(std::uint32_t side, std::uint32_t x, std::uint32_t y) {
    std::uint64_t d = 0;
    for (std::uint32_t s = side / 2; s > 0; s /= 2) {
        const std::uint32_t rx = (x & s) ? 1 : 0;
        const std::uint32_t ry = (y & s) ? 1 : 0;
        d += std::uint64_t(s) * s * ((3 * rx) ^ ry);
        if (ry == 0) {
            if (rx == 1) {
                x = side - 1 - x;
                y = side - 1 - y;
            }
            std::swap(x, y);
        }
    }
    return d;
}

struct Point {
    double row, col;
};

double distance(const Point& a, const Point& b) { return std::hypot(a.row - b.row, a.col - b.col); }

// The parts in the order of a short open path from `start` through their centroids: nearest
// neighbour, then 2-opt moves (segment reversals; the start stays first) while one shortens the
// path, at most 50 sweeps. O(parts^2) per sweep: parts are a few hundred goals each, so a
// robot has few of them; past 2,000 parts the nearest-neighbour order is kept as it is.
std::vector<int> path_order(const Point& start, const std::vector<Point>& centroids) {
    const int m = static_cast<int>(centroids.size());
    std::vector<Point> p{start};
    std::vector<int> order;
    std::vector<char> used(static_cast<std::size_t>(m), 0);
    Point at = start;
    for (int k = 0; k < m; ++k) {
        int best = -1;
        for (int i = 0; i < m; ++i)
            if (!used[i] &&
                (best < 0 || distance(at, centroids[i]) < distance(at, centroids[best])))
                best = i;
        used[best] = 1;
        order.push_back(best);
        at = centroids[best];
        p.push_back(at);
    }
    if (m > 2000)
        return order;
    // p[0] is the start, p[1..m] the parts in order; reversing p[i..j] changes the edges
    // (i-1, i) and (j, j+1) (the latter absent when j == m: the path is open).
    for (int sweep = 0; sweep < 50; ++sweep) {
        bool improved = false;
        for (int i = 1; i < m; ++i)
            for (int j = i + 1; j <= m; ++j) {
                double before = distance(p[i - 1], p[i]);
                double after = distance(p[i - 1], p[j]);
                if (j < m) {
                    before += distance(p[j], p[j + 1]);
                    after += distance(p[i], p[j + 1]);
                }
                if (after < before - 1e-9) {
                    std::reverse(p.begin() + i, p.begin() + j + 1);
                    std::reverse(order.begin() + (i - 1), order.begin() + j);
                    improved = true;
                }
            }
        if (!improved)
            break;
    }
    return order;
}

void add_counters(planning::SearchStats& sum, const planning::SearchStats& part) {
    sum.expansions += part.expansions;
    sum.evaluations += part.evaluations;
    sum.generated += part.generated;
    sum.dead_ends += part.dead_ends;
    sum.search_time += part.search_time;
    sum.parse_time += part.parse_time;
    sum.peak_memory_kb = std::max(sum.peak_memory_kb, part.peak_memory_kb);
    sum.plan_length += part.plan_length;
    if (sum.second_search_at == 0)
        sum.second_search_at = part.second_search_at;
    sum.solved_by_second = sum.solved_by_second || part.solved_by_second;
    for (const std::string& w : part.warnings)
        if (std::find(sum.warnings.begin(), sum.warnings.end(), w) == sum.warnings.end())
            sum.warnings.push_back(w);
}

} // namespace

GoalAgenda goal_agenda(const actuation::WaypointGrid& grid, int robot,
                       const std::vector<std::int32_t>& goals, int part_goals, int margin) {
    const int n_robots = static_cast<int>(grid.robots().size());
    if (robot < 0 || robot >= n_robots)
        throw GridError("robot index " + std::to_string(robot) + " outside 0.." +
                        std::to_string(n_robots - 1));
    if (part_goals < 1)
        throw InputError("goal agenda: part_goals must be >= 1, got " + std::to_string(part_goals));
    if (margin < -1)
        throw InputError("goal agenda: margin must be >= 0, or -1 for the whole cell graph, got " +
                         std::to_string(margin));
    const int cells = grid.cell_rows() * grid.cell_cols();
    for (std::int32_t g : goals)
        if (g < 0 || g >= cells)
            throw GridError("goal: cell id " + std::to_string(g) + " outside the " +
                            std::to_string(grid.cell_rows()) + " x " +
                            std::to_string(grid.cell_cols()) + " waypoint grid");
    GoalAgenda agenda{robot, {}, margin};
    const std::size_t n = goals.size();
    if (n <= static_cast<std::size_t>(part_goals)) {
        agenda.parts.push_back(goals);
        return agenda;
    }
    const int cols = grid.cell_cols();
    std::uint32_t side = 1;
    while (side < static_cast<std::uint32_t>(std::max(grid.cell_rows(), cols)))
        side *= 2;
    std::vector<std::pair<std::uint64_t, std::int32_t>> along(n);
    for (std::size_t i = 0; i < n; ++i)
        along[i] = {hilbert_index(side, static_cast<std::uint32_t>(goals[i] % cols),
                                  static_cast<std::uint32_t>(goals[i] / cols)),
                    goals[i]};
    std::sort(along.begin(), along.end());
    // As many parts as needed, of sizes differing by at most one.
    const std::size_t m = (n + part_goals - 1) / part_goals;
    std::vector<std::vector<std::int32_t>> parts(m);
    std::vector<Point> centroids(m);
    for (std::size_t k = 0; k < m; ++k) {
        const std::size_t begin = k * n / m, end = (k + 1) * n / m;
        double rows = 0.0, cs = 0.0;
        for (std::size_t i = begin; i < end; ++i) {
            parts[k].push_back(along[i].second);
            rows += along[i].second / cols;
            cs += along[i].second % cols;
        }
        std::sort(parts[k].begin(), parts[k].end());
        const double size = static_cast<double>(end - begin);
        centroids[k] = {rows / size, cs / size};
    }
    const std::int32_t start = grid.robots()[static_cast<std::size_t>(robot)].start;
    for (int k : path_order({double(start / cols), double(start % cols)}, centroids))
        agenda.parts.push_back(std::move(parts[static_cast<std::size_t>(k)]));
    return agenda;
}

AgendaPlan solve_agenda(const actuation::WaypointGrid& grid, const GoalAgenda& agenda,
                        const planning::SolveOptions& options) {
    planning::validate_limits(options.limits);
    const int n_robots = static_cast<int>(grid.robots().size());
    if (agenda.robot < 0 || agenda.robot >= n_robots)
        throw GridError("agenda: robot index " + std::to_string(agenda.robot) + " outside 0.." +
                        std::to_string(n_robots - 1));
    const actuation::RobotCells& robot = grid.robots()[static_cast<std::size_t>(agenda.robot)];
    planning::SolveOptions o = options;
    // One time budget for all parts: the time limit becomes a deadline.
    if (o.limits.time_limit > 0.0) {
        const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(o.limits.time_limit));
        o.limits.deadline = o.limits.deadline ? std::min(*o.limits.deadline, until) : until;
        o.limits.time_limit = 0.0;
    }
    const long long max_expansions = options.limits.max_expansions;
    AgendaPlan out;
    out.search.status = planning::SearchStatus::solved;
    planning::SearchStats& stats = out.search.stats;
    std::int32_t at = robot.start;
    const auto t_index = Clock::now();
    std::optional<RelevantFacts> relevant;
    if (agenda.margin >= 0)
        relevant.emplace(grid, robot);
    stats.grounding_time += std::chrono::duration<double>(Clock::now() - t_index).count();
    for (const std::vector<std::int32_t>& part : agenda.parts) {
        if (max_expansions > 0) {
            o.limits.max_expansions = max_expansions - stats.expansions;
            if (o.limits.max_expansions <= 0) {
                out.search.status = planning::SearchStatus::limit_reached;
                stats.limit = "expansions";
                break;
            }
        }
        const auto t0 = Clock::now();
        RobotFacts facts;
        if (agenda.margin < 0) {
            facts = robot_facts(robot);
            facts.start = at;
        } else {
            facts = (*relevant)(part, agenda.margin, at);
        }
        std::vector<CoverageStep> ops;
        const planning::StripsTask task = build_coverage_task(grid, facts, part, &ops);
        stats.grounding_time += std::chrono::duration<double>(Clock::now() - t0).count();
        const planning::SearchResult r = planning::solve(task, o);
        add_counters(stats, r.stats);
        if (r.status != planning::SearchStatus::solved) {
            out.search.status = r.status;
            stats.limit = r.stats.limit;
            break;
        }
        for (int op : r.plan) {
            out.steps.push_back(ops[static_cast<std::size_t>(op)]);
            if (ops[static_cast<std::size_t>(op)].kind == CoverageStep::Kind::navigate)
                at = ops[static_cast<std::size_t>(op)].b;
        }
        ++out.parts_planned;
    }
    if (out.search.status != planning::SearchStatus::solved)
        out.steps.clear();
    return out;
}

std::vector<AgendaPlan> solve_agendas(const actuation::WaypointGrid& grid,
                                      const std::vector<GoalAgenda>& agendas,
                                      const planning::SolveOptions& options) {
    planning::validate_limits(options.limits);
    std::vector<AgendaPlan> out(agendas.size());
    actmap::detail::parallel_for(
        agendas.size(), [&](std::size_t i) { out[i] = solve_agenda(grid, agendas[i], options); });
    return out;
}

} // namespace actmap::coverage
