// Bindings of actmap::actuation: actuation maps (eq. 1-8) and the waypoint grid (eq. 9).
// Conversion only: arguments are checked under the GIL, the work runs without it, and results
// are returned as read-only numpy views of the C++ objects' own buffers (no copies).

#include "bind.hpp"
#include "checked_args.hpp"
#include "interruptible.hpp"
#include "robot_model_caster.hpp"
#include "type_hints.hpp"

#include "actmap/actuation/actuation_map.hpp"
#include "actmap/actuation/area_masks.hpp"
#include "actmap/actuation/line_of_sight.hpp"
#include "actmap/actuation/waypoint_grid.hpp"
#include "actmap/errors.hpp"

#include <pybind11/stl.h>
#include <pybind11/typing.h>

#include <atomic>
#include <cstdint>
#include <optional>
#include <tuple>
#include <vector>

namespace actmap::bindings {

namespace {

using actuation::ActuationMap;
using actuation::RobotCells;
using actuation::RobotModel;
using actuation::WaypointGrid;

int checked_connectivity(py::handle connectivity) {
    return checked_int<RobotError>(connectivity, "connectivity");
}

/// An optional mask of `map`'s shape (area_masks.hpp): None gives an empty view (no mask);
/// else a numpy bool matrix of the same shape, MapError naming `what` otherwise.
BoolGrid optional_mask(py::handle mask, const std::string& what, const BoolGrid& map) {
    if (mask.is_none()) {
        return BoolGrid{};
    }
    BoolGrid out = checked_bool_grid(mask, what);
    if (out.view.rows != map.view.rows || out.view.cols != map.view.cols) {
        throw MapError(what + ": shape (" + std::to_string(out.view.rows) + ", " +
                       std::to_string(out.view.cols) + ") differs from the map's (" +
                       std::to_string(map.view.rows) + ", " + std::to_string(map.view.cols) + ")");
    }
    return out;
}

/// A worker's own copy of a map or mask (empty: no mask): after a stop, run_interruptible may
/// let the worker outlive the call and the numpy arrays it was given.
struct OwnedGrid {
    std::vector<std::uint8_t> cells;
    int rows = 0;
    int cols = 0;
    grid::OccupancyView view() const {
        return cells.empty() ? grid::OccupancyView{}
                             : grid::OccupancyView{cells.data(), rows, cols};
    }
};

OwnedGrid owned(const BoolGrid& g) {
    if (g.view.data == nullptr) {
        return {};
    }
    return {std::vector<std::uint8_t>(g.view.data, g.view.data + g.view.size()), g.view.rows,
            g.view.cols};
}

/// The robots of a call named `what`: a sequence of actmap.RobotModel, else RobotError.
std::vector<RobotModel> robot_models(py::handle robots, const std::string& what) {
    if (!py::isinstance<py::sequence>(robots) || py::isinstance<py::str>(robots)) {
        throw RobotError(what + ": robots must be a sequence of actmap.RobotModel, got " +
                         short_repr(robots));
    }
    std::vector<RobotModel> models;
    for (const py::handle entry : robots) {
        models.push_back(entry.cast<RobotModel>());
    }
    return models;
}

template <typename T>
py::array grid_view(py::object self, const std::vector<T>& values, int rows, int cols,
                    const py::dtype& dtype) {
    return readonly_view(dtype, {rows, cols}, values.data(), self);
}

py::array pairs_view(py::object self, const std::vector<std::int32_t>& flat) {
    return readonly_view(py::dtype::of<std::int32_t>(),
                         {static_cast<ssize_t>(flat.size() / 2), ssize_t{2}}, flat.data(), self);
}

py::array vector_view(py::object self, const std::vector<std::int32_t>& values) {
    return readonly_view(py::dtype::of<std::int32_t>(), {static_cast<ssize_t>(values.size())},
                         values.data(), self);
}

py::array bool_vector_view(py::object self, const std::vector<std::uint8_t>& values) {
    return readonly_view(py::dtype::of<bool>(), {static_cast<ssize_t>(values.size())},
                         values.data(), self);
}

} // namespace

void bind_actuation(py::module_& m) {
    const auto b = py::dtype::of<bool>();
    const auto i32 = py::dtype::of<std::int32_t>();

    py::class_<ActuationMap>(m, "ActuationMap",
                             "Eq. 1-8 for one robot: free (C_free), navigable (L), actuation (A) "
                             "as bool arrays; distance (BFS steps in L) and cost (AM, eq. 8) as "
                             "int32 arrays, -1 where undefined. Arrays are read-only views.")
        .def_property_readonly(
            "free",
            [b](py::object self) {
                const auto& a = self.cast<const ActuationMap&>();
                return grid_view(self, a.free(), a.rows(), a.cols(), b);
            },
            "C_free (eq. 2): pixels whose body disk holds no obstacle.")
        .def_property_readonly(
            "navigable",
            [b](py::object self) {
                const auto& a = self.cast<const ActuationMap&>();
                return grid_view(self, a.navigable(), a.rows(), a.cols(), b);
            },
            "L (eq. 3): the component of C_free holding the start.")
        .def_property_readonly(
            "actuation",
            [b](py::object self) {
                const auto& a = self.cast<const ActuationMap&>();
                return grid_view(self, a.actuation(), a.rows(), a.cols(), b);
            },
            "A (eq. 4): L dilated by the actuation disk.")
        .def_property_readonly(
            "distance",
            [i32](py::object self) {
                const auto& a = self.cast<const ActuationMap&>();
                return grid_view(self, a.distance(), a.rows(), a.cols(), i32);
            },
            "BFS steps from the start inside L (eq. 5), -1 outside L.")
        .def_property_readonly(
            "cost",
            [i32](py::object self) {
                const auto& a = self.cast<const ActuationMap&>();
                return grid_view(self, a.cost(), a.rows(), a.cols(), i32);
            },
            "AM (eq. 8): 1 + min distance over L within the actuation radius, -1 outside A.")
        .def_property_readonly("name", [](const ActuationMap& a) { return a.robot().name; })
        .def_property_readonly("radius", [](const ActuationMap& a) { return a.robot().radius; })
        .def_property_readonly(
            "actuation_radius",
            [](const ActuationMap& a) { return a.robot().effective_actuation_radius(); })
        .def_property_readonly(
            "line_of_sight", [](const ActuationMap& a) { return a.robot().line_of_sight; },
            "True when the reach is cut by line of sight (walls block it).")
        .def_property_readonly("start",
                               [](const ActuationMap& a) {
                                   return py::make_tuple(a.robot().start_row, a.robot().start_col);
                               })
        .def_property_readonly("connectivity", &ActuationMap::connectivity)
        .def_property_readonly(
            "shape", [](const ActuationMap& a) { return py::make_tuple(a.rows(), a.cols()); })
        .def_property_readonly("navigable_count", &ActuationMap::navigable_count)
        .def_property_readonly("actuation_count", &ActuationMap::actuation_count)
        .def("__repr__", [](const ActuationMap& a) {
            return "ActuationMap(name='" + a.robot().name +
                   "', radius=" + std::to_string(a.robot().radius) +
                   ", actuation_radius=" + std::to_string(a.robot().effective_actuation_radius()) +
                   ", navigable=" + std::to_string(a.navigable_count()) +
                   ", actuation=" + std::to_string(a.actuation_count()) + ")";
        });

    // Robots arrive as actmap.RobotModel records, converted once (robot_model_caster.hpp).
    m.def(
        "actuation_map",
        [](const PyBoolArray& occupied, const RobotModel& robot, const PyInt& connectivity,
           const PyOptionalBoolArray& keepout, const StopTokenPtr& token) {
            const BoolGrid g = checked_bool_grid(occupied, "robot '" + robot.name + "': occupied");
            const int k = checked_connectivity(connectivity);
            const BoolGrid out = optional_mask(keepout, "robot '" + robot.name + "': keepout", g);
            // Off the calling thread, so that Ctrl-C and `stop` end even one large map within
            // milliseconds (its passes poll the flag per row: actuation_map.hpp).
            return run_interruptible(token, [map = owned(g), kept = owned(out), robot,
                                             k](const std::atomic<bool>* stop) {
                return actuation::compute_actuation_map(map.view(), robot, k, kept.view(), stop);
            });
        },
        py::arg("occupied"), py::arg("robot"), py::arg("connectivity") = 8,
        py::arg("keepout") = py::none(), py::arg("stop") = nullptr);

    m.def(
        "actuation_maps",
        [](const PyBoolArray& occupied, const PyRobots& robots, const PyInt& connectivity,
           const PyOptionalBoolArray& keepout, const StopTokenPtr& token) {
            const BoolGrid g = checked_bool_grid(occupied, "actuation_maps: occupied");
            const std::vector<RobotModel> models = robot_models(robots, "actuation_maps");
            const int k = checked_connectivity(connectivity);
            const BoolGrid out = optional_mask(keepout, "actuation_maps: keepout", g);
            return run_interruptible(token, [map = owned(g), kept = owned(out), models,
                                             k](const std::atomic<bool>* stop) {
                return actuation::compute_actuation_maps(map.view(), models, k, kept.view(), stop);
            });
        },
        py::arg("occupied"), py::arg("robots"), py::arg("connectivity") = 8,
        py::arg("keepout") = py::none(), py::arg("stop") = nullptr);

    py::class_<RobotCells>(m, "RobotCells",
                           "One robot's facts on a WaypointGrid: cells it stands on, edges of "
                           "its cell graph, reach pairs (from cell id, goal cell id), and per-goal "
                           "estimated_cost (eq. 9), task_cost and feasible.")
        .def_readonly("name", &RobotCells::name)
        .def_property_readonly(
            "pddl_name", [](const RobotCells& r) { return actuation::pddl_name(r.name); },
            "The robot's PDDL object: its name in lower case, as facts and plans spell it.")
        .def_readonly("start", &RobotCells::start, "Start cell id.")
        .def_property_readonly(
            "cells",
            [](py::object self) { return vector_view(self, self.cast<const RobotCells&>().cells); })
        .def_property_readonly(
            "edges",
            [](py::object self) { return pairs_view(self, self.cast<const RobotCells&>().edges); })
        .def_property_readonly(
            "reach",
            [](py::object self) { return pairs_view(self, self.cast<const RobotCells&>().reach); })
        .def_property_readonly("estimated_cost",
                               [](py::object self) {
                                   return vector_view(
                                       self, self.cast<const RobotCells&>().estimated_cost);
                               })
        .def_property_readonly("task_cost",
                               [](py::object self) {
                                   return vector_view(self,
                                                      self.cast<const RobotCells&>().task_cost);
                               })
        .def_property_readonly("feasible",
                               [](py::object self) {
                                   return bool_vector_view(self,
                                                           self.cast<const RobotCells&>().feasible);
                               })
        .def("__repr__", [](const RobotCells& r) {
            return "RobotCells(name='" + r.name + "', start=" + std::to_string(r.start) +
                   ", cells=" + std::to_string(r.cells.size()) +
                   ", edges=" + std::to_string(r.edges.size() / 2) +
                   ", reach=" + std::to_string(r.reach.size() / 2) + ")";
        });

    py::class_<WaypointGrid>(m, "WaypointGrid",
                             "The downsampled waypoint grid (Sec. II-D): cells, goal waypoints "
                             "and per-robot cell graphs; see actmap.waypoint_grid.")
        .def_property_readonly("spacing", &WaypointGrid::spacing)
        .def_property_readonly("cell_rows", &WaypointGrid::cell_rows)
        .def_property_readonly("cell_cols", &WaypointGrid::cell_cols)
        .def_property_readonly(
            "shape", [](const WaypointGrid& w) { return py::make_tuple(w.rows(), w.cols()); })
        .def_property_readonly("goals",
                               [](py::object self) {
                                   return vector_view(self,
                                                      self.cast<const WaypointGrid&>().goals());
                               })
        .def_property_readonly("goal_pixels",
                               [](py::object self) {
                                   return pairs_view(
                                       self, self.cast<const WaypointGrid&>().goal_pixels());
                               })
        .def_property_readonly("unfeasible",
                               [](py::object self) {
                                   return bool_vector_view(
                                       self, self.cast<const WaypointGrid&>().unfeasible());
                               })
        .def_property_readonly(
            "robots",
            [](py::object self) {
                const auto& w = self.cast<const WaypointGrid&>();
                py::typing::List<RobotCells> out;
                for (const auto& r : w.robots()) {
                    out.append(py::cast(&r, py::return_value_policy::reference_internal, self));
                }
                return out;
            })
        .def(
            "waypoint_name",
            [](const WaypointGrid& w, const PyInt& cell) {
                return w.waypoint_name(checked_int<GridError>(cell, "cell id"));
            },
            py::arg("cell"), "'wp_<cell row>_<cell col>'.")
        .def("cell_of_name", &WaypointGrid::cell_of_name, py::arg("name"),
             "The cell id of waypoint_name's 'wp_<row>_<col>' (any case); GridError otherwise.")
        .def(
            "cell_bounds",
            [](const WaypointGrid& w, const PyInt& cell_id) {
                const int cell = checked_int<GridError>(cell_id, "cell id");
                if (cell < 0 || cell >= w.cell_rows() * w.cell_cols()) {
                    throw GridError("cell id " + std::to_string(cell) + " outside the grid");
                }
                const auto b = w.cell_bounds(cell);
                return py::make_tuple(b[0], b[1], b[2], b[3]);
            },
            py::arg("cell"), "(r0, r1, c0, c1), half-open pixel bounds of a cell.")
        .def(
            "centre_pixel",
            [](const WaypointGrid& w, const PyInt& cell_id) {
                const int cell = checked_int<GridError>(cell_id, "cell id");
                if (cell < 0 || cell >= w.cell_rows() * w.cell_cols()) {
                    throw GridError("cell id " + std::to_string(cell) + " outside the grid");
                }
                const auto c = w.centre_pixel(cell);
                return py::make_tuple(c[0], c[1]);
            },
            py::arg("cell"))
        .def(
            "cell_of_pixel",
            [](const WaypointGrid& w, const PyInt& row_value, const PyInt& col_value) {
                const int row = checked_int<GridError>(row_value, "pixel row");
                const int col = checked_int<GridError>(col_value, "pixel column");
                if (row < 0 || row >= w.rows() || col < 0 || col >= w.cols()) {
                    throw GridError("pixel (" + std::to_string(row) + ", " + std::to_string(col) +
                                    ") outside the map");
                }
                return w.cell_of_pixel(row, col);
            },
            py::arg("row"), py::arg("col"))
        .def("__repr__", [](const WaypointGrid& w) {
            return "WaypointGrid(spacing=" + std::to_string(w.spacing()) +
                   ", cells=" + std::to_string(w.cell_rows()) + "x" +
                   std::to_string(w.cell_cols()) + ", goals=" + std::to_string(w.goals().size()) +
                   ", robots=" + std::to_string(w.robots().size()) + ")";
        });

    // The line-of-sight rule for given pixel pairs (routes choose stands that see their goals).
    m.def(
        "segments_clear",
        [](const PyBoolArray& occupied,
           const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& from,
           const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& to) {
            const BoolGrid g = checked_bool_grid(occupied, "segments_clear: occupied");
            if (from.ndim() != 2 || from.shape(1) != 2 || to.ndim() != 2 || to.shape(1) != 2 ||
                from.shape(0) != to.shape(0)) {
                throw InputError("segments_clear: from and to must be (n, 2) arrays of "
                                 "(row, col) pixels of equal length");
            }
            const auto n = static_cast<std::size_t>(from.shape(0));
            const std::int64_t* a = from.data();
            const std::int64_t* b = to.data();
            auto inside = [&](std::int64_t r, std::int64_t c) {
                return r >= 0 && c >= 0 && r < g.view.rows && c < g.view.cols;
            };
            py::array_t<bool> out(static_cast<py::ssize_t>(n));
            bool* o = out.mutable_data();
            {
                py::gil_scoped_release release;
                for (std::size_t i = 0; i < n; ++i) {
                    const std::int64_t r0 = a[2 * i], c0 = a[2 * i + 1];
                    const std::int64_t r1 = b[2 * i], c1 = b[2 * i + 1];
                    o[i] =
                        inside(r0, c0) && inside(r1, c1) &&
                        actuation::segment_clear(g.view, static_cast<int>(r0), static_cast<int>(c0),
                                                 static_cast<int>(r1), static_cast<int>(c1));
                }
            }
            return out;
        },
        py::arg("occupied"), py::arg("from_pixels"), py::arg("to_pixels"),
        "Per pair i: whether pixel from_pixels[i] sees to_pixels[i] (actmap line of sight: no "
        "obstacle pixel's closed square meets the segment between the centres); pixels outside "
        "the image see nothing.");

    m.def(
        "waypoint_grid",
        [](const PyBoolArray& occupied, const PyMaps& map_list, const PyInt& spacing_value,
           const PyNames& name_list) {
            const BoolGrid g = checked_bool_grid(occupied, "waypoint_grid: occupied");
            if (!py::isinstance<py::sequence>(map_list) || py::isinstance<py::str>(map_list)) {
                throw GridError("waypoint_grid: maps must be a sequence of ActuationMap objects, "
                                "got " +
                                short_repr(map_list));
            }
            std::vector<const ActuationMap*> maps;
            for (const py::handle map : map_list) {
                if (!py::isinstance<ActuationMap>(map)) {
                    throw GridError("waypoint_grid: maps must be ActuationMap objects, got " +
                                    short_repr(map));
                }
                maps.push_back(map.cast<const ActuationMap*>());
            }
            const int spacing = checked_int<GridError>(spacing_value, "waypoint spacing");
            std::vector<std::string> renamed;
            if (!name_list.is_none()) {
                if (!py::isinstance<py::sequence>(name_list) ||
                    py::isinstance<py::str>(name_list)) {
                    throw GridError("waypoint_grid: names must be a sequence of strings, got " +
                                    short_repr(name_list));
                }
                for (const py::handle name : name_list) {
                    if (!py::isinstance<py::str>(name)) {
                        throw GridError("waypoint_grid: names must be strings, got " +
                                        short_repr(name));
                    }
                    renamed.push_back(name.cast<std::string>());
                }
                if (renamed.size() != maps.size()) {
                    throw GridError("waypoint_grid: " + std::to_string(renamed.size()) +
                                    " names for " + std::to_string(maps.size()) + " maps");
                }
            }
            py::gil_scoped_release release;
            return actuation::build_waypoint_grid(g.view, maps, spacing, renamed);
        },
        py::arg("occupied"), py::arg("maps"), py::arg("spacing"), py::arg("names") = py::none());

    m.def(
        "waypoint_grid_of_robots",
        [](const PyBoolArray& occupied, const PyRobots& robots, const PyInt& spacing_value,
           const PyInt& connectivity, const PyOptionalBoolArray& keepout,
           const PyOptionalBoolArray& goal_area, const StopTokenPtr& token,
           const PyKnownMasks& known_list) {
            const BoolGrid g = checked_bool_grid(occupied, "waypoint_grid_of_robots: occupied");
            const std::vector<RobotModel> models = robot_models(robots, "waypoint_grid_of_robots");
            const int spacing = checked_int<GridError>(spacing_value, "waypoint spacing");
            const int k = checked_connectivity(connectivity);
            const BoolGrid kept = optional_mask(keepout, "waypoint_grid_of_robots: keepout", g);
            const BoolGrid area = optional_mask(goal_area, "waypoint_grid_of_robots: goal_area", g);
            // The worker's own copies, as of the map (below): an empty copy stands for no mask.
            std::vector<std::uint8_t> keepout_cells(kept.view.data,
                                                    kept.view.data + kept.view.size());
            std::vector<std::uint8_t> goal_cells(area.view.data, area.view.data + area.view.size());
            const bool has_keepout = kept.view.data != nullptr;
            const bool has_goal_area = area.view.data != nullptr;
            // Known masks (None, or per robot None or (navigable, actuation)): copied, as the
            // map is; an entry of another shape is a MapError, a wrong count a GridError.
            std::vector<std::optional<actuation::ActuationMasks>> known;
            if (!known_list.is_none()) {
                if (!py::isinstance<py::sequence>(known_list) ||
                    py::len(known_list) != models.size()) {
                    throw GridError("waypoint_grid_of_robots: known must be one entry per "
                                    "robot (None or a (navigable, actuation) pair), got " +
                                    short_repr(known_list));
                }
                for (const py::handle entry : known_list) {
                    if (entry.is_none()) {
                        known.emplace_back();
                        continue;
                    }
                    if (!py::isinstance<py::tuple>(entry) || py::len(entry) != 2) {
                        throw GridError("waypoint_grid_of_robots: a known entry must be a "
                                        "(navigable, actuation) pair, got " +
                                        short_repr(entry));
                    }
                    const auto pair = entry.cast<py::tuple>();
                    const BoolGrid nav =
                        optional_mask(pair[0], "waypoint_grid_of_robots: known navigable", g);
                    const BoolGrid act =
                        optional_mask(pair[1], "waypoint_grid_of_robots: known actuation", g);
                    if (nav.view.data == nullptr || act.view.data == nullptr) {
                        throw GridError("waypoint_grid_of_robots: a known pair holds None");
                    }
                    known.push_back(actuation::ActuationMasks{
                        std::vector<std::uint8_t>(nav.view.data, nav.view.data + nav.view.size()),
                        std::vector<std::uint8_t>(act.view.data, act.view.data + act.view.size())});
                }
            }
            // Off the calling thread, so that Ctrl-C stops it between robots; the worker owns
            // a copy of the map and the robots, since after a stop it may outlive this call
            // (run_interruptible detaches it past a grace period).
            std::vector<std::uint8_t> cells(g.view.data, g.view.data + g.view.size());
            const int rows = g.view.rows, cols = g.view.cols;
            struct Built {
                actuation::WaypointGrid grid;
                std::vector<actuation::ActuationMasks> masks;
                actuation::WaypointGridTimes times;
            };
            Built built = run_interruptible(
                token, [cells = std::move(cells), rows, cols, models, spacing, k,
                        keepout_cells = std::move(keepout_cells),
                        goal_cells = std::move(goal_cells), has_keepout, has_goal_area,
                        known = std::move(known)](const std::atomic<bool>* stop) {
                    std::vector<actuation::ActuationMasks> masks;
                    actuation::WaypointGridTimes times;
                    actuation::AreaMasks areas;
                    if (has_keepout) {
                        areas.keepout = grid::OccupancyView{keepout_cells.data(), rows, cols};
                    }
                    if (has_goal_area) {
                        areas.goal_area = grid::OccupancyView{goal_cells.data(), rows, cols};
                    }
                    std::vector<const actuation::ActuationMasks*> given;
                    for (const auto& entry : known) {
                        given.push_back(entry ? &*entry : nullptr);
                    }
                    actuation::WaypointGrid grid = actuation::build_waypoint_grid_of_robots(
                        grid::OccupancyView{cells.data(), rows, cols}, models, spacing, k, &masks,
                        &times, stop, areas, given);
                    return Built{std::move(grid), std::move(masks), times};
                });
            std::vector<actuation::ActuationMasks>& masks = built.masks;
            const actuation::WaypointGridTimes& times = built.times;
            std::optional<actuation::WaypointGrid> grid(std::move(built.grid));
            const std::vector<ssize_t> shape{g.view.rows, g.view.cols};
            py::typing::List<py::typing::Tuple<py::array, py::array>> out;
            for (auto& mask : masks) {
                out.append(py::make_tuple(
                    to_numpy(std::move(mask.navigable), shape).attr("view")("bool"),
                    to_numpy(std::move(mask.actuation), shape).attr("view")("bool")));
            }
            py::typing::Dict<py::str, py::float_> seconds;
            seconds["maps"] = times.map_seconds;
            seconds["cells"] = times.cell_seconds;
            return py::typing::Tuple<WaypointGrid,
                                     py::typing::List<py::typing::Tuple<py::array, py::array>>,
                                     py::typing::Dict<py::str, py::float_>>(
                py::make_tuple(std::move(*grid), out, seconds));
        },
        py::arg("occupied"), py::arg("robots"), py::arg("spacing"), py::arg("connectivity") = 8,
        py::arg("keepout") = py::none(), py::arg("goal_area") = py::none(),
        py::arg("stop") = nullptr, py::arg("known") = py::none(),
        "waypoint_grid(occupied, actuation_maps(occupied, robots, connectivity, keepout), "
        "spacing) with goals only inside goal_area (when given), without "
        "every robot's map alive at once (waypoint_grid.hpp): the grid, per robot a tuple "
        "(navigable, actuation) of bool images (all the run keeps of its map), and the "
        "seconds spent on maps and on cells, summed over the robots. Ctrl-C and the StopToken "
        "`stop` end it within milliseconds, even inside one large map (PlanningError for the "
        "token). `known`: per robot None or its (navigable, actuation) masks from an earlier "
        "build on the same map, robot geometry, connectivity and keepout (the caller's to "
        "guarantee); masks holding the robot's start skip its map (waypoint_grid.hpp).");
}

} // namespace actmap::bindings
