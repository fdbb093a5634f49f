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
///     actuations. Of the candidates the best plan is kept: the shorter one, or under
///     `TourObjective::makespan` the one with the fewest parallel steps (navigations + stops).
///
/// A caller may hand in a third candidate, stops in a chosen order (the min-makespan routing of
/// makespan_routing.hpp does): it goes through the same steps 2-4, its order as the start of the
/// local search, so the robot's plan is never worse than that candidate either.
///
/// Every navigation uses an edge of the graph and every actuation a reach pair, so the result
/// is a plan of the same task that achieves the same goals; it is returned only when it is no
/// longer than the input. The pass knows nothing of PDDL: cells and goals are integer ids.

#include <atomic>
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

/// A stop: a cell the robot stands on and the goals it actuates there.
struct CoverageStop {
    std::int32_t cell;
    std::vector<std::int32_t> goals;
};

/// What "better" means when candidates are compared.
enum class TourObjective : std::uint8_t {
    length,   ///< fewest actions, then fewest stops
    makespan, ///< fewest parallel steps (navigations + stops: the actuations at one stop share a
              ///< step), then fewest actions
};

/// Limits of the improvement (it always returns a valid plan; these only bound its effort).
struct TourOptions {
    double time_limit = 5.0; ///< wall seconds for the local search, per call
    int max_passes = 50;     ///< improvement passes over the whole tour
    TourObjective objective = TourObjective::length; ///< how candidates and the input compare
    /// Raised (set to true) by another thread to end the pass early, e.g. Ctrl-C or a stop of
    /// the run: looked at as often as the time limit (each O(stops) row of 2-opt/Or-opt moves,
    /// every 64 neighbour-list looks, distance searches and route legs), so the pass returns
    /// within milliseconds, with the best complete plan so far (the input when none; still a
    /// plan of the task) and TourStats::stopped set. May be null.
    const std::atomic<bool>* stop = nullptr;
    /// Return the caller's candidate as it is: its stops, their goals and their order, routed
    /// along shortest paths (the input plan only checked). For a candidate made under a cost
    /// model this pass does not know (the min-makespan routing's seconds, its stands), which
    /// the steps compared here would misjudge. Without a usable candidate: as if false.
    bool keep_candidate = false;
};

/// Statistics of one improvement.
struct TourStats {
    int stops_before = 0;
    int stops_after = 0;
    int length_before = 0;
    int length_after = 0;
    double seconds = 0.0;
    bool stopped = false; ///< the pass ended because TourOptions::stop was raised
};

/// The improved plan (or `plan` itself when no better one was found). `candidate`, when given,
/// is one more stop sequence to try; it is used only when its stops actuate every goal the plan
/// actuates (its other goals are dropped). Throws std::invalid_argument when `plan` is not a
/// plan of `graph` (an unknown edge or reach pair, a navigation from where the robot is not) or
/// `candidate` names a cell outside the graph, a stop the robot cannot reach or a goal out of
/// reach of its stop.
std::vector<CoverageStep>
improve_coverage_plan(const CellGraph& graph, const std::vector<CoverageStep>& plan,
                      const TourOptions& options = {}, TourStats* stats = nullptr,
                      const std::vector<CoverageStop>* candidate = nullptr);

} // namespace actmap::coverage
