#pragma once
// Internal to actmap::coverage: the spanning-tree construction of the min-makespan routing
// (makespan_routing.cpp), a candidate beside its greedy construction. Not installed.

#include "routing_distances.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <vector>

namespace actmap::coverage::routing {

/// Stop cells per robot, in visiting order, from cutting the tour of a spanning tree into
/// contiguous segments balanced by each robot's cost (the MCPP literature's tree cover, MSTC-
/// style): the stop cells (those that reach a goal of some robot) are linked by the union of
/// the robots' graphs, a depth-first spanning tree is taken of them (Warnsdorff's rule: the
/// next cell is the one with the fewest unvisited neighbours, so that on a grid the tree sweeps
/// the floor in long paths), and its preorder, read as a cyclic tour, is cut into one segment
/// per robot (robots in the tour's order of their starts) so that the largest robot's
/// estimated cost is least: a binary search on that cost, each try an exact sweep (a
/// segment's cost is a part of its first cell plus a part of its last), over a few rotations
/// of the cut. A robot's estimated cost is its travel (the walk through its segment, each step
/// the shorter of the tree's way and a bounded breadth-first search, and the way from its
/// start to the segment and from the segment to its finish, at its mean edge cost) plus its
/// stop and goal costs; a stop cell a robot cannot serve (no goal it reaches there) costs it
/// travel only and is not its stop. Costs O(robots x cells) per try (about 40 tries, fewer
/// rotations on large instances) plus one breadth-first search per robot with a finish.
/// The segments may leave goals uncovered (a robot's segment holding cells only another robot
/// serves): the caller completes the cover.
/// Beside that tour cut, the rooted forest of rooted_forest.hpp (territories grown from the
/// starts: on a maze a tree's tour puts robots' segments far from their starts); the one of
/// the two with the smaller largest estimated cost (estimated_costs) is returned, the forest
/// on a tie. Returns empty routes when `stop` is raised. Past `deadline` (the routing's time
/// limit) no further rotation of the cut nor round of the forest is begun, and the forest is
/// not built once the cut has ended past it: the first complete cover is the answer.
std::vector<std::vector<std::int32_t>> tree_cover(
    const std::vector<Robot>& robots, int n, int goals, const std::atomic<bool>* stop,
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

} // namespace actmap::coverage::routing
