// A tiny embedded user of actmap: loads a map, computes one robot's actuation map (eq. 1-8) and
// its waypoint grid (eq. 9), and prints a summary. Usage:
//   actmap_consumer MAP [RESOLUTION_M_PER_PX=0.1] [RADIUS_PX=6] [SPACING_PX=10]
#include "actmap/actuation/actuation_map.hpp"
#include "actmap/actuation/morphology.hpp"
#include "actmap/actuation/waypoint_grid.hpp"
#include "actmap/errors.hpp"
#include "actmap/grid/map_loader.hpp"
#include "actmap/version.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: " << argv[0] << " MAP [RESOLUTION] [RADIUS_PX] [SPACING_PX]\n";
        return 2;
    }
    try {
        actmap::grid::LoadOptions options;
        options.resolution = argc > 2 ? std::atof(argv[2]) : 0.1;
        const int radius = argc > 3 ? std::atoi(argv[3]) : 6;
        const int spacing = argc > 4 ? std::atoi(argv[4]) : 10;
        const auto map = actmap::grid::load_occupancy_map(argv[1], options);

        // Start at the first pixel (row-major) where the robot fits.
        const auto free = actmap::actuation::free_configuration_space(map.view(), radius);
        const auto first = std::find(free.begin(), free.end(), 1);
        if (first == free.end()) {
            std::cerr << argv[1] << ": a robot of radius " << radius << " px fits nowhere\n";
            return 1;
        }
        const auto index = static_cast<int>(first - free.begin());
        actmap::actuation::RobotModel robot;
        robot.name = "robot0";
        robot.radius = radius;
        robot.start_row = index / map.cols();
        robot.start_col = index % map.cols();
        const auto am = actmap::actuation::compute_actuation_map(map.view(), robot);
        const auto grid = actmap::actuation::build_waypoint_grid(map.view(), {&am}, spacing);
        const auto& cells = grid.robots().front();
        const auto max_cost = *std::max_element(am.cost().begin(), am.cost().end());
        const auto feasible = std::count(cells.feasible.begin(), cells.feasible.end(), 1);

        const auto [x, y] = map.pixel_to_world(robot.start_row, robot.start_col);
        std::cout << "actmap " << actmap::version() << "\n"
                  << "map " << map.source() << ": " << map.rows() << " x " << map.cols()
                  << " px at " << map.resolution() << " m/px\n"
                  << "robot " << robot.name << ": radius " << radius << " px, start ("
                  << robot.start_row << ", " << robot.start_col << ") = (" << x << ", " << y
                  << ") m\n"
                  << "  free " << std::count(am.free().begin(), am.free().end(), 1)
                  << " px, navigable " << am.navigable_count() << " px, actuation "
                  << am.actuation_count() << " px, max cost " << max_cost << "\n"
                  << "  waypoints every " << spacing << " px: " << grid.goals().size() << " goals, "
                  << feasible << " feasible, " << cells.cells.size() << " cells, "
                  << cells.edges.size() / 2 << " edges, " << cells.reach.size() / 2
                  << " reach pairs\n";
        return 0;
    } catch (const actmap::InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
