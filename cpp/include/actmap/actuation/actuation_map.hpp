#pragma once
/// \file
/// The actuation space and actuation map of one robot (eq. 1-8 of the paper).
///
/// For a robot with body radius r, actuation radius a and start s on an occupancy grid:
/// - free (eq. 2): C_free, pixels whose r-disk holds no obstacle (outside counts as obstacle);
/// - navigable (eq. 3): L, the 4- or 8-connected component of C_free holding s (of C_free minus
///   the keepout pixels when a keepout mask is given: area_masks.hpp);
/// - distance (eq. 5): BFS steps from s inside L, unit cost per step (diagonals too with 8);
///   -1 outside L;
/// - actuation (eq. 4/7): A = L dilated by the a-disk;
/// - cost (eq. 8): 1 + min{distance(p) : p in L, |p - g| <= a}, -1 outside A.
/// All five are row-major arrays of the map's shape, computed in O(pixels * a) time and
/// O(pixels) memory (exact EDT, one BFS, one disk min-filter).
///
/// With RobotModel::line_of_sight (and a > r; otherwise nothing changes) A and cost count only
/// the p that see g (line_of_sight.hpp): the disk min-filter carries the pixel attaining each
/// minimum, most pixels are settled by one O(1) or O(a) test of that pixel, the rest by an
/// exact visibility sweep of their disk, O(a^2) each at worst.

#include "actmap/actuation/robot_model.hpp"
#include "actmap/grid/occupancy_view.hpp"

#include "actmap/errors.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace actmap::actuation {

/// Thrown by the geometry (one actuation map, several, the waypoint grid built from robots)
/// when its stop flag was raised while it ran: Ctrl-C, or the run's deadline. The flag is
/// polled once per image row of each pass (and every 64 Ki pixels of the BFS), so a raised
/// flag ends even one large map within milliseconds.
class GeometryStopped : public actmap::PlanningError {
  public:
    using actmap::PlanningError::PlanningError;
};

/// The result of eq. 1-8 for one robot, owning its flat row-major arrays.
class ActuationMap {
  public:
    /// Assembles a result; compute_actuation_map() is the way to make a correct one.
    ActuationMap(RobotModel robot, int connectivity, int rows, int cols,
                 std::vector<std::uint8_t> free, std::vector<std::uint8_t> navigable,
                 std::vector<std::uint8_t> actuation, std::vector<std::int32_t> distance,
                 std::vector<std::int32_t> cost);

    /// The robot this map belongs to.
    const RobotModel& robot() const { return robot_; }
    /// Pixel connectivity used for L and the BFS (4 or 8).
    int connectivity() const { return connectivity_; }
    /// Image rows.
    int rows() const { return rows_; }
    /// Image columns.
    int cols() const { return cols_; }
    /// C_free (eq. 2), 0/1.
    const std::vector<std::uint8_t>& free() const { return free_; }
    /// L (eq. 3), 0/1.
    const std::vector<std::uint8_t>& navigable() const { return navigable_; }
    /// A (eq. 4), 0/1.
    const std::vector<std::uint8_t>& actuation() const { return actuation_; }
    /// BFS steps from the start inside L (eq. 5), -1 outside L.
    const std::vector<std::int32_t>& distance() const { return distance_; }
    /// AM (eq. 8): 1 + the fewest steps to a place that actuates the pixel, -1 outside A.
    const std::vector<std::int32_t>& cost() const { return cost_; }
    /// Number of navigable pixels |L|.
    std::size_t navigable_count() const;
    /// Number of actuated pixels |A|.
    std::size_t actuation_count() const;

  private:
    RobotModel robot_;
    int connectivity_;
    int rows_;
    int cols_;
    std::vector<std::uint8_t> free_;
    std::vector<std::uint8_t> navigable_;
    std::vector<std::uint8_t> actuation_;
    std::vector<std::int32_t> distance_;
    std::vector<std::int32_t> cost_;
};

/// Computes eq. 1-8 for one robot. Throws RobotError naming the robot when its name breaks the
/// rule of robot_model.hpp, the radius is
/// negative or does not fit the map (2r + 1 > min(H, W)), the actuation radius is negative
/// (other than -1), connectivity is not 4 or 8, or the start lies outside the image, on an
/// obstacle or outside C_free; MapError when the map is empty. `keepout` (area_masks.hpp; empty:
/// none) removes pixels from L: a start on keepout is a RobotError, a mask of another shape a
/// MapError. `stop` (may be null), raised from another thread, ends the computation with
/// GeometryStopped.
ActuationMap compute_actuation_map(const grid::OccupancyView& map, const RobotModel& robot,
                                   int connectivity = 8, const grid::OccupancyView& keepout = {},
                                   const std::atomic<bool>* stop = nullptr);

/// Computes several robots' maps in parallel threads (one per robot, at most
/// actmap::worker_threads() at a time), in robot order. Names that break the rule
/// or repeat a PDDL name (robot_model.hpp) are a RobotError; the first failing robot's exception
/// (in robot order) is rethrown after all threads have joined. `stop` as for one map: robots
/// not yet started are skipped, running ones end within milliseconds (GeometryStopped).
std::vector<ActuationMap> compute_actuation_maps(const grid::OccupancyView& map,
                                                 const std::vector<RobotModel>& robots,
                                                 int connectivity = 8,
                                                 const grid::OccupancyView& keepout = {},
                                                 const std::atomic<bool>* stop = nullptr);

} // namespace actmap::actuation
