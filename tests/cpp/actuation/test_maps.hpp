#pragma once
// Tiny hand-drawn maps shared by the actuation tests: '#' obstacle, '.' free.

#include "actmap/actuation/robot_model.hpp"
#include "actmap/grid/occupancy_view.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace actmap::test {

struct TextMap {
    int rows = 0;
    int cols = 0;
    std::vector<std::uint8_t> cells;
    grid::OccupancyView view() const { return {cells.data(), rows, cols}; }
};

inline TextMap text_map(const std::vector<std::string>& lines) {
    TextMap m;
    m.rows = static_cast<int>(lines.size());
    m.cols = static_cast<int>(lines.front().size());
    for (const auto& line : lines) {
        for (const char ch : line) {
            m.cells.push_back(ch == '#' ? 1 : 0);
        }
    }
    return m;
}

// A 9 x 9 room: a one-pixel wall around a 7 x 7 free interior.
inline TextMap room9() {
    return text_map({"#########", "#.......#", "#.......#", "#.......#", "#.......#", "#.......#",
                     "#.......#", "#.......#", "#########"});
}

// Two 7 x 6 rooms joined by a one-pixel doorway at (4, 7).
inline TextMap doorway() {
    return text_map({"###############", "#......#......#", "#......#......#", "#......#......#",
                     "#.............#", "#......#......#", "#......#......#", "#......#......#",
                     "###############"});
}

/// A robot model in pixels (actuation radius -1: equal to the body radius).
inline actuation::RobotModel robot(const std::string& name, int radius, int row, int col,
                                   int act = -1) {
    actuation::RobotModel r;
    r.name = name;
    r.radius = radius;
    r.start_row = row;
    r.start_col = col;
    r.actuation_radius = act;
    return r;
}

} // namespace actmap::test
