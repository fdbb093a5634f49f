#pragma once
/// \file
/// The downsampled waypoint grid G' (Sec. II-D), the estimated costs EC (eq. 9) and each
/// robot's cell graph, from which the coverage task is generated.
///
/// Cells. With spacing s (the paper's s_r; 10 for "H", 15 for "L"), cell (i, j) covers pixel
/// rows [i*s, min((i+1)*s, H)) and columns [j*s, min((j+1)*s, W)); there are ceil(H/s) x
/// ceil(W/s) cells, cell id = i * cell_cols + j, the centre pixel is
/// ((r0 + r1 - 1) / 2, (c0 + c1 - 1) / 2) (integer division). Goal waypoints are the cells whose
/// centre pixel is free in the occupancy map (and, given a goal area, inside it:
/// area_masks.hpp), in ascending id order.
///
/// Per robot (navigable set L, actuation radius a, connectivity k of its ActuationMap):
/// - it can stand on a cell holding any pixel of L;
/// - two k-neighbouring cells are connected when a pixel of L in one is a k-neighbour of a
///   pixel of L in the other;
/// - from a cell it reaches (can actuate) every goal whose centre pixel lies within a of one of
///   that cell's pixels of L; with RobotModel::line_of_sight, within a of one of that cell's
///   pixels of L that also sees the centre (line_of_sight.hpp);
/// - its start cell holds its start pixel;
/// - estimated_cost[g] = ceil(AM(centre(g)) / s) (eq. 9), -1 when the centre lies outside A;
/// - task_cost[g] = 1 + the fewest cell-graph steps from the start cell to a cell that reaches
///   g: the exact optimum of the generated task for g alone, -1 when no cell reaches g.
///
/// Equivalence (the design): estimated_cost[g] >= 0 <=> task_cost[g] >= 0. Indeed the centre
/// is in A iff some pixel of L lies within a of it iff the cell holding that pixel reaches g;
/// and every cell holding a pixel of L is connected to the start cell, because L is
/// k-connected and k-neighbouring pixels lie in equal or k-neighbouring cells. So EC never
/// calls a goal feasible that the generated task cannot achieve, nor the other way round.
///
/// Line of sight keeps the equivalence, with "within a" read as "within a and seen" on both
/// sides. The actuation map gives the centre a cost iff some pixel p of L within a sees it
/// (line_of_sight_min_filter: the certificate and the sweep both only ever accept a seeing p,
/// and the sweep visits every seen pixel unless it stops at the disk lower bound, which is then
/// attained); the reach relation holds (cell of p, g) for exactly those p, computed from the
/// goal centre by the same visibility sweep (symmetric: the segment is the same). The
/// connectivity half of the argument does not involve the reach and is unchanged. When
/// a <= r both rules are the disk's (Body lemma), and the disk code runs.

#include "actmap/actuation/actuation_map.hpp"
#include "actmap/actuation/area_masks.hpp"
#include "actmap/actuation/robot_cells.hpp"
#include "actmap/grid/occupancy_view.hpp"

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace actmap::actuation {

/// Waypoint cells, goal waypoints and per-robot cell graphs over one occupancy map.
class WaypointGrid {
  public:
    /// Assembles a grid; build_waypoint_grid() is the way to make a correct one.
    WaypointGrid(int spacing, int rows, int cols, std::vector<std::int32_t> goals,
                 std::vector<std::int32_t> goal_pixels, std::vector<std::uint8_t> unfeasible,
                 std::vector<RobotCells> robots);

    /// Spacing s_r in pixels.
    int spacing() const { return spacing_; }
    /// Pixel rows of the map.
    int rows() const { return rows_; }
    /// Pixel columns of the map.
    int cols() const { return cols_; }
    /// ceil(rows / spacing).
    int cell_rows() const { return cell_rows_; }
    /// ceil(cols / spacing).
    int cell_cols() const { return cell_cols_; }
    /// Goal cell ids, ascending.
    const std::vector<std::int32_t>& goals() const { return goals_; }
    /// Flattened (row, col) centre pixels of the goals, goal order.
    const std::vector<std::int32_t>& goal_pixels() const { return goal_pixels_; }
    /// Per goal: feasible for no robot.
    const std::vector<std::uint8_t>& unfeasible() const { return unfeasible_; }
    /// Per-robot facts, in the order of the maps given.
    const std::vector<RobotCells>& robots() const { return robots_; }

    /// Pixel bounds {r0, r1, c0, c1} (half-open) of a cell.
    std::array<int, 4> cell_bounds(std::int32_t cell) const;
    /// Centre pixel {row, col} of a cell.
    std::array<int, 2> centre_pixel(std::int32_t cell) const;
    /// The cell holding pixel (row, col), which must lie in the map.
    std::int32_t cell_of_pixel(int row, int col) const;
    /// "wp_<cell row>_<cell col>"; throws GridError for an id outside the grid.
    std::string waypoint_name(std::int32_t cell) const;
    /// The cell named `name` (waypoint_name's inverse; PDDL lower-cases names, and "WP_1_2" is
    /// the same waypoint); throws GridError for anything else, or a cell outside the grid.
    std::int32_t cell_of_name(const std::string& name) const;

  private:
    int spacing_;
    int rows_;
    int cols_;
    int cell_rows_;
    int cell_cols_;
    std::vector<std::int32_t> goals_;
    std::vector<std::int32_t> goal_pixels_;
    std::vector<std::uint8_t> unfeasible_;
    std::vector<RobotCells> robots_;
};

/// Builds the grid for robots' actuation maps over `map` (all of the map's shape), one thread
/// per robot. `names`, when not empty, renames the robots (one name per map). Throws GridError
/// when spacing < 1, H * W + spacing >= 2^31 (the cell arithmetic would overflow) or the name
/// count is wrong, MapError on a shape mismatch, RobotError on a name that breaks the
/// rule of robot_model.hpp or repeats another's PDDL name.
WaypointGrid build_waypoint_grid(const grid::OccupancyView& map,
                                 const std::vector<const ActuationMap*>& maps, int spacing,
                                 const std::vector<std::string>& names = {});

/// Of a robot's actuation map, what a run needs once its waypoint grid is built: L and A,
/// 0/1 per pixel, row-major (2 of the map's 11 bytes per pixel).
struct ActuationMasks {
    std::vector<std::uint8_t> navigable;
    std::vector<std::uint8_t> actuation;
};

/// Where the time of the build from robots went, summed over the robots (so over threads):
/// computing their actuation maps, and their cells from those.
struct WaypointGridTimes {
    double map_seconds = 0.0;
    double cell_seconds = 0.0;
};

/// build_waypoint_grid(map, compute_actuation_maps(map, robots, connectivity), spacing), the
/// same grid, without every robot's map alive at once: each thread computes one robot's map
/// and keeps of it only its cells, and its masks in `masks` (robot order) when not null. So
/// the maps held at once are one per thread, not one per robot. Errors as the two calls', but
/// the grid's own checks (spacing, size) come before any map is computed. `stop`, when set and
/// raised (from another thread), leaves the robots not yet started undone, ends the running
/// ones' maps within milliseconds (each pass polls it once per row) and throws GeometryStopped
/// (a PlanningError, actuation_map.hpp). `areas` (area_masks.hpp) leave keepout out of every
/// robot's L and limit the goals to the goal area; masks of another shape are a MapError.
/// The equivalence above holds unchanged: it only involves L and the goals, whatever they are.
///
/// `known` (empty, or one entry per robot, null for none) gives robots' masks from an earlier
/// computation on the same map, robot geometry (radius, reach, line of sight), connectivity
/// and keepout: the caller's to guarantee (a run's persisted geometry, keyed by a hash of
/// those). A robot whose known masks are of the map's size and hold its start in L skips its
/// map (L is the component of its start: the same set from any start inside it; A depends
/// on L alone): its distances come from a BFS inside L and eq. 8 is evaluated at the goal
/// centres only, so its cells are those of the map computed afresh. Any other robot's map is
/// computed. A wrong count of entries is a GridError.
WaypointGrid build_waypoint_grid_of_robots(
    const grid::OccupancyView& map, const std::vector<RobotModel>& robots, int spacing,
    int connectivity = 8, std::vector<ActuationMasks>* masks = nullptr,
    WaypointGridTimes* times = nullptr, const std::atomic<bool>* stop = nullptr,
    const AreaMasks& areas = {}, const std::vector<const ActuationMasks*>& known = {});

} // namespace actmap::actuation
