// Bindings of actmap::grid: OccupancyMap and map loading. Conversion only.

#include "bind.hpp"
#include "checked_args.hpp"
#include "type_hints.hpp"

#include "actmap/errors.hpp"
#include "actmap/grid/map_loader.hpp"
#include "actmap/grid/occupancy_map.hpp"

#include <pybind11/stl.h>

#include <cstring>
#include <optional>

namespace actmap::bindings {

BoolGrid checked_bool_grid(py::handle occupied, const std::string& what) {
    if (!py::isinstance<py::array>(occupied)) {
        throw MapError(what + ": expected a numpy bool array, got " +
                       std::string(py::str(py::type::of(occupied).attr("__name__"))));
    }
    auto array = py::reinterpret_borrow<py::array>(occupied);
    // By kind and size, not identity: a bool array from pickle has an equal but distinct dtype.
    if (array.dtype().kind() != 'b' || array.dtype().itemsize() != 1) {
        throw MapError(what + ": expected dtype bool, got " + std::string(py::str(array.dtype())));
    }
    if (array.ndim() != 2) {
        throw MapError(what + ": expected a 2-D array, got " + std::to_string(array.ndim()) +
                       " dimension(s)");
    }
    if (array.shape(0) == 0 || array.shape(1) == 0) {
        throw MapError(what + ": empty array of shape (" + std::to_string(array.shape(0)) + ", " +
                       std::to_string(array.shape(1)) + ")");
    }
    if (array.shape(0) > (1 << 30) || array.shape(1) > (1 << 30) ||
        array.shape(0) * array.shape(1) > (1LL << 31)) {
        throw MapError(what + ": array too large (more than 2^31 pixels)");
    }
    if (!(array.flags() & py::array::c_style)) {
        array = py::array::ensure(array, py::array::c_style);
    }
    BoolGrid out{array, {}};
    out.view.data = static_cast<const std::uint8_t*>(out.array.data());
    out.view.rows = static_cast<int>(out.array.shape(0));
    out.view.cols = static_cast<int>(out.array.shape(1));
    return out;
}

void bind_grid(py::module_& m) {
    using grid::OccupancyMap;
    py::class_<OccupancyMap>(m, "OccupancyMap",
                             "A boolean obstacle grid with resolution (m/px) and origin (x, y of "
                             "the lower-left corner); rows are image rows.")
        .def_static(
            "from_array",
            [](const PyBoolArray& occupied, const PyFloat& resolution, const PyPair& origin,
               const PyFloat& yaw) {
                const std::string what = "OccupancyMap.from_array";
                const BoolGrid g = checked_bool_grid(occupied, what);
                const double res = checked_double<MapError>(resolution, what + ": resolution");
                if (!py::isinstance<py::sequence>(origin) || py::isinstance<py::str>(origin) ||
                    py::len(origin) != 2) {
                    throw MapError(what + ": origin must be an (x, y) pair, got " +
                                   short_repr(origin));
                }
                const auto xy = py::reinterpret_borrow<py::sequence>(origin);
                const double ox = checked_double<MapError>(xy[0], what + ": origin x");
                const double oy = checked_double<MapError>(xy[1], what + ": origin y");
                const double angle = checked_double<MapError>(yaw, what + ": yaw");
                std::vector<std::uint8_t> cells(g.view.size());
                std::memcpy(cells.data(), g.view.data, cells.size());
                return OccupancyMap(g.view.rows, g.view.cols, std::move(cells), res, ox, oy,
                                    "array", angle);
            },
            py::arg("occupied"), py::arg("resolution") = 1.0,
            py::arg("origin") = py::make_tuple(0.0, 0.0), py::arg("yaw") = 0.0,
            "An occupancy map holding a copy of a 2-D numpy bool array (True = obstacle); yaw "
            "(radians) rotates the image about its lower-left corner, as a ROS origin's yaw.")
        .def_property_readonly(
            "occupied",
            [](py::object self) {
                const auto& map = self.cast<const OccupancyMap&>();
                return readonly_view(py::dtype::of<bool>(), {map.rows(), map.cols()},
                                     map.occupied().data(), self);
            },
            "2-D bool array, True = obstacle (a read-only view, no copy).")
        .def_property_readonly("resolution", &OccupancyMap::resolution, "Metres per pixel.")
        .def_property_readonly(
            "origin",
            [](const OccupancyMap& map) { return py::make_tuple(map.origin_x(), map.origin_y()); },
            "World (x, y) of the lower-left corner of the lower-left pixel.")
        .def_property_readonly("yaw", &OccupancyMap::yaw,
                               "Rotation of the image about its lower-left corner, radians.")
        .def_property_readonly("warnings", &OccupancyMap::warnings,
                               "What loading noticed without failing (e.g. unknown ROS keys).")
        .def_property_readonly(
            "shape", [](const OccupancyMap& map) { return py::make_tuple(map.rows(), map.cols()); },
            "(rows, cols).")
        .def(
            "pixels_to_world",
            [](const OccupancyMap& map,
               py::array_t<double, py::array::c_style | py::array::forcecast> pixels) {
                if (pixels.ndim() != 2 || pixels.shape(1) != 2) {
                    throw InputError("pixels_to_world: expected an (N, 2) array of (row, col)");
                }
                const auto n = static_cast<std::size_t>(pixels.shape(0));
                std::vector<double> out(2 * n);
                const double* in = pixels.data();
                for (std::size_t i = 0; i < n; ++i) {
                    const auto [x, y] = map.image_point_to_world(in[2 * i], in[2 * i + 1]);
                    out[2 * i] = x;
                    out[2 * i + 1] = y;
                }
                return to_numpy(std::move(out), {static_cast<ssize_t>(n), 2});
            },
            py::arg("pixels"),
            "World (x, y) of many (row, col) points at once: an (N, 2) float array in, (N, 2) "
            "out; integers are pixel centres (as pixel_to_world), fractions lie between them.")
        .def(
            "world_to_pixels",
            [](const OccupancyMap& map,
               py::array_t<double, py::array::c_style | py::array::forcecast> points) {
                if (points.ndim() != 2 || points.shape(1) != 2) {
                    throw InputError("world_to_pixels: expected an (N, 2) array of (x, y)");
                }
                const auto n = static_cast<std::size_t>(points.shape(0));
                std::vector<std::int64_t> out(2 * n);
                const double* in = points.data();
                for (std::size_t i = 0; i < n; ++i) {
                    const auto [row, col] = map.world_to_pixel(in[2 * i], in[2 * i + 1]);
                    out[2 * i] = row;
                    out[2 * i + 1] = col;
                }
                return to_numpy(std::move(out), {static_cast<ssize_t>(n), 2});
            },
            py::arg("points"),
            "(row, col) pixels of many world points at once ((N, 2) int64), as world_to_pixel.")
        .def_property_readonly("source", &OccupancyMap::source, "File path, or 'array'.")
        .def(
            "world_to_pixel",
            [](const OccupancyMap& map, const PyFloat& x, const PyFloat& y) {
                // Non-finite values pass here; the map refuses them naming its source.
                const auto [row, col] =
                    map.world_to_pixel(checked_double<MapError>(x, "world_to_pixel: x", true),
                                       checked_double<MapError>(y, "world_to_pixel: y", true));
                return py::make_tuple(row, col);
            },
            py::arg("x"), py::arg("y"),
            "(row, col) of the pixel holding world point (x, y): col = floor((x - ox) / res), "
            "row = H - 1 - floor((y - oy) / res). May lie outside the map.")
        .def(
            "pixel_to_world",
            [](const OccupancyMap& map, const PyInt& row, const PyInt& col) {
                constexpr long long limit = 1LL << 62;
                const auto [x, y] = map.pixel_to_world(
                    checked_integer<MapError>(row, "pixel_to_world: row", -limit, limit),
                    checked_integer<MapError>(col, "pixel_to_world: col", -limit, limit));
                return py::make_tuple(x, y);
            },
            py::arg("row"), py::arg("col"), "World (x, y) of the centre of pixel (row, col).")
        .def("__repr__", [](const OccupancyMap& map) {
            return "OccupancyMap(shape=(" + std::to_string(map.rows()) + ", " +
                   std::to_string(map.cols()) +
                   "), resolution=" + std::string(py::str(py::float_(map.resolution()))) +
                   ", origin=(" + std::string(py::str(py::float_(map.origin_x()))) + ", " +
                   std::string(py::str(py::float_(map.origin_y()))) +
                   "), yaw=" + std::string(py::str(py::float_(map.yaw()))) + ", source='" +
                   map.source() + "')";
        });

    m.def(
        "load_map",
        [](const PyPath& path, const PyOptionalFloat& resolution, const PyOptionalFloat& threshold,
           bool filter_mask, const py::object& max_pixels) {
            if (!py::isinstance<py::str>(path) && !py::hasattr(path, "__fspath__")) {
                throw MapError("load_map: path must be a file path (str or os.PathLike), got " +
                               short_repr(path));
            }
            const py::object text = py::module_::import("os").attr("fspath")(path);
            if (!py::isinstance<py::str>(text)) {
                throw MapError("load_map: path must be a str path, got " + short_repr(text));
            }
            const std::string file = text.cast<std::string>();
            grid::LoadOptions options;
            // Out-of-range values pass to the loader, which refuses them naming the file.
            if (!resolution.is_none()) {
                options.resolution =
                    checked_double<MapError>(resolution, file + ": resolution", true);
            }
            if (!threshold.is_none()) {
                options.threshold = checked_double<MapError>(threshold, file + ": threshold", true);
            }
            options.filter_mask = filter_mask;
            if (!max_pixels.is_none()) {
                if (py::isinstance<py::bool_>(max_pixels) ||
                    !py::isinstance<py::int_>(max_pixels)) {
                    throw MapError(file + ": max_pixels must be an integer >= 0, got " +
                                   short_repr(max_pixels));
                }
                const long long limit = max_pixels.cast<long long>();
                if (limit < 0) {
                    throw MapError(file +
                                   ": max_pixels must be an integer >= 0 (0: no limit), got " +
                                   std::to_string(limit));
                }
                options.max_pixels = limit;
            }
            py::gil_scoped_release release;
            return grid::load_occupancy_map(file, options);
        },
        py::arg("path"), py::arg("resolution") = py::none(), py::arg("threshold") = py::none(),
        py::arg("filter_mask") = false, py::arg("max_pixels") = py::none(),
        "Loads an image, ROS map_server yaml or Moving AI .map file; with filter_mask, as a "
        "costmap-filter mask (set where occupancy > occupied_thresh, unknown not set). An image "
        "of more than max_pixels pixels (default 25 Mpx, 0: no limit) is refused by its header.");

    m.def(
        "map_format",
        [](const std::string& path) {
            switch (grid::map_format(path)) {
            case grid::MapFormat::ros_yaml:
                return "ros_yaml";
            case grid::MapFormat::moving_ai:
                return "moving_ai";
            case grid::MapFormat::image:
                break;
            }
            return "image";
        },
        py::arg("path"),
        "The kind of map file load_map reads at `path`, by its extension: 'image', 'ros_yaml' "
        "or 'moving_ai'; MapError for an extension it does not read.");
}

} // namespace actmap::bindings
