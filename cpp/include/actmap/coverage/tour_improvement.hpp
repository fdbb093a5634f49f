#pragma once
/// \file
/// Post-optimisation of one robot's coverage plan on its waypoint graph.
///
/// A plan of the coverage domain is a walk over the robot's cell graph with actuations at some
/// of the cells it stands on ("stops"). Greedy best-first search finds such a walk quickly but
/// not a short one: it revisits cells and keeps stops whose goals other stops reach too. This
/// pass keeps the search's choice of what to actuate and improves how:
///
///  1. stops: the cells where the plan actuates, each with the goals actuated there; a second
///     candidate set is a greedy set cover of the same goals over every reachable cell;
///  2. redundant stops are dropped when every goal of theirs can be actuated at another kept
///     stop (the robot reaches it from there), smallest stops first;
///  3. the visiting order of the remaining stops, an open path from the start cell, is improved
///     by 2-opt and Or-opt moves on breadth-first distances in the cell graph;
///  4. the plan is rebuilt: shortest paths between consecutive stops, then the stop's
///     actuations. Of the two candidates the shorter plan is kept.
///
/// Every navigation uses an edge of the graph and every actuation a reach pair, so the result
/// is a plan of the same task that achieves the same goals; it is returned only when it is no
/// longer than the input. The pass knows nothing of PDDL: cells and goals are integer ids.

#include <cstdint>
#include <vector>

namespace actmap::coverage {

/// One robot's waypoint graph: `num_cells` cell ids, undirected `edges` and `reach` pairs
/// (standing cell, goal cell) as flat (a, b) pairs, and the start cell.
struct CellGraph {
    int num_cells = 0;
    std::vector<std::int32_t> edges;
    std::vector<std::int32_t> reach;
    std::int32_t start = 0;
};

/// One action of a coverage plan: `navigate` moves from `a` to `b`; `actuate` actuates goal
/// `b` while standing on `a`.
struct CoverageStep {
    enum class Kind : std::uint8_t { navigate, actuate };
    Kind kind;
    std::int32_t a;
    std::int32_t b;
};

/// Limits of the improvement (it always returns a valid plan; these only bound its effort).
struct TourOptions {
    double time_limit = 5.0; ///< wall seconds for the local search, per call
    int max_passes = 50;     ///< improvement passes over the whole tour
};

/// Statistics of one improvement.
struct TourStats {
    int stops_before = 0;
    int stops_after = 0;
    int length_before = 0;
    int length_after = 0;
    double seconds = 0.0;
};

/// The improved plan (or `plan` itself when no shorter one was found). Throws
/// std::invalid_argument when `plan` is not a plan of `graph` (an unknown edge or reach pair,
/// a navigation from where the robot is not).
std::vector<CoverageStep> improve_coverage_plan(const CellGraph& graph,
                                                const std::vector<CoverageStep>& plan,
                                                const TourOptions& options = {},
                                                TourStats* stats = nullptr);

} // namespace actmap::coverage
