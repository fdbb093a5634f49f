// Bindings of actmap::execution: the schedule planner. Conversion only; the search runs with
// the GIL released.

#include "bind.hpp"
#include "interruptible.hpp"
#include "type_hints.hpp"

#include "actmap/actuation/waypoint_grid.hpp"
#include "actmap/errors.hpp"
#include "actmap/execution/json_indent.hpp"
#include "actmap/execution/route_stands.hpp"
#include "actmap/execution/schedule_planner.hpp"

#include <pybind11/stl.h>
#include <pybind11/typing.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace actmap::bindings {

namespace {

using IntArray = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>;
using FloatArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

} // namespace

void bind_execution(py::module_& m) {
    m.def(
        "write_indented_json",
        [](const std::string& path, const py::str& compact, int indent) {
            // The str's own UTF-8 bytes (the compact text is ASCII: no copy), read without
            // the GIL while the caller holds the str.
            Py_ssize_t size = 0;
            const char* data = PyUnicode_AsUTF8AndSize(compact.ptr(), &size);
            if (data == nullptr)
                throw py::error_already_set();
            const std::string_view text(data, static_cast<std::size_t>(size));
            py::gil_scoped_release release;
            execution::write_indented_json(path, text, indent);
        },
        py::arg("path"), py::arg("compact"), py::arg("indent"),
        "Writes json.dumps(value, indent=indent) + newline to `path` from `compact`, "
        "json.dumps(value, separators=(',', ':')) (json_indent.hpp).");
    m.def(
        "route_stands",
        [](const actuation::WaypointGrid& grid, const PyBoolArray& navigable, int radius,
           std::pair<int, int> start, const IntArray& kinds, const IntArray& a, const IntArray& b,
           py::handle occupied) {
            const BoolGrid nav = checked_bool_grid(navigable, "route_stands: navigable");
            if (nav.view.rows != grid.rows() || nav.view.cols != grid.cols())
                throw InputError("route_stands: navigable mask of another shape than the grid");
            std::optional<BoolGrid> sight;
            if (!occupied.is_none()) {
                sight = checked_bool_grid(occupied, "route_stands: occupied");
                if (sight->view.rows != grid.rows() || sight->view.cols != grid.cols())
                    throw InputError("route_stands: occupied grid of another shape than the grid");
            }
            const std::vector<std::int32_t> k(kinds.data(), kinds.data() + kinds.size()),
                from(a.data(), a.data() + a.size()), to(b.data(), b.data() + b.size());
            std::vector<execution::Stand> stands;
            {
                py::gil_scoped_release release;
                stands =
                    execution::route_stands(grid, nav.view.data, sight ? &sight->view : nullptr,
                                            radius, start.first, start.second, k, from, to);
            }
            IntArray pixels({static_cast<py::ssize_t>(stands.size()), py::ssize_t{2}});
            IntArray offsets(static_cast<py::ssize_t>(stands.size() + 1));
            std::size_t total = 0;
            for (const auto& s : stands)
                total += s.goals.size();
            IntArray goals(static_cast<py::ssize_t>(total));
            auto* p = pixels.mutable_data();
            auto* o = offsets.mutable_data();
            auto* g = goals.mutable_data();
            o[0] = 0;
            std::size_t at = 0;
            for (std::size_t i = 0; i < stands.size(); ++i) {
                p[2 * i] = stands[i].row;
                p[2 * i + 1] = stands[i].col;
                for (const std::int32_t goal : stands[i].goals)
                    g[at++] = goal;
                o[i + 1] = static_cast<std::int32_t>(at);
            }
            return py::make_tuple(pixels, offsets, goals);
        },
        py::arg("grid"), py::arg("navigable"), py::arg("radius"), py::arg("start"),
        py::arg("kinds"), py::arg("a"), py::arg("b"), py::arg("occupied") = py::none(),
        "A route's stands (execution/route_stands.hpp): (pixels (n, 2), goal offsets (n + 1), "
        "goal cells), from one robot's plan arrays (kind 0 navigate, 1 actuate).");

    m.def(
        "plan_schedule",
        [](const std::vector<py::dict>& robots, double time_limit, int max_orders,
           const StopTokenPtr& token, int connectivity, int polish_orders,
           const std::vector<int>& first_order) {
            std::vector<execution::ExecutionRobot> input;
            std::vector<BoolGrid> masks; // keep the numpy buffers alive during the search
            int rows = 0, cols = 0;
            for (std::size_t i = 0; i < robots.size(); ++i) {
                const py::dict& d = robots[i];
                const std::string what = "plan_schedule: robots[" + std::to_string(i) + "]";
                for (const char* key :
                     {"name", "navigable", "start", "stands", "dwell", "radius", "speed"}) {
                    if (!d.contains(key)) {
                        throw InputError(what + ": missing key '" + key + "'");
                    }
                }
                masks.push_back(checked_bool_grid(d["navigable"], what + ".navigable"));
                const auto& view = masks.back().view;
                if (i == 0) {
                    rows = view.rows;
                    cols = view.cols;
                } else if (view.rows != rows || view.cols != cols) {
                    throw InputError(what + ": navigable mask of another shape");
                }
                execution::ExecutionRobot r;
                r.name = py::str(d["name"]);
                r.navigable = view.data;
                r.start = d["start"].cast<std::int32_t>();
                const auto stands = d["stands"].cast<IntArray>();
                const auto dwell = d["dwell"].cast<FloatArray>();
                if (stands.ndim() != 1 || dwell.ndim() != 1) {
                    throw InputError(what + ": stands and dwell must be 1-D arrays");
                }
                r.stands.assign(stands.data(), stands.data() + stands.size());
                r.dwell.assign(dwell.data(), dwell.data() + dwell.size());
                r.radius = d["radius"].cast<double>();
                r.speed = d["speed"].cast<double>();
                if (d.contains("finish") && !d["finish"].is_none()) {
                    r.finish = d["finish"].cast<std::int32_t>();
                }
                if (d.contains("fixed") && !d["fixed"].is_none()) {
                    const auto fixed = d["fixed"].cast<py::tuple>();
                    if (fixed.size() != 3) {
                        throw InputError(what + ".fixed: expected (pixels, times, arrivals)");
                    }
                    const auto px = fixed[0].cast<IntArray>();
                    const auto tm = fixed[1].cast<FloatArray>();
                    const auto ar = fixed[2].cast<IntArray>();
                    if (px.ndim() != 1 || tm.ndim() != 1 || ar.ndim() != 1 ||
                        px.size() != tm.size()) {
                        throw InputError(what + ".fixed: 1-D pixels and times of one length, "
                                                "1-D arrivals expected");
                    }
                    execution::Timeline tl;
                    for (py::ssize_t k = 0; k < px.size(); ++k) {
                        tl.knots.push_back({px.data()[k], tm.data()[k]});
                    }
                    tl.arrivals.assign(ar.data(), ar.data() + ar.size());
                    r.fixed = std::move(tl);
                }
                input.push_back(std::move(r));
            }
            execution::ScheduleOptions options;
            options.time_limit = time_limit;
            options.max_orders = max_orders;
            options.stop = token ? &token->stopped : nullptr; // `token` outlives the call
            options.connectivity = connectivity;
            options.polish_orders = polish_orders;
            options.first_order = first_order;
            execution::ScheduleResult result;
            if (!input.empty()) {
                py::gil_scoped_release release;
                result = execution::plan_schedule(rows, cols, input, options);
            } else {
                result.ok = true;
            }
            py::list timelines;
            for (auto& tl : result.timelines) {
                std::vector<std::int32_t> pixels;
                std::vector<double> times;
                for (const auto& k : tl.knots) {
                    pixels.push_back(k.pixel);
                    times.push_back(k.time);
                }
                const auto n = static_cast<ssize_t>(pixels.size());
                const auto a = static_cast<ssize_t>(tl.arrivals.size());
                timelines.append(py::make_tuple(to_numpy(std::move(pixels), {n}),
                                                to_numpy(std::move(times), {n}),
                                                to_numpy(std::move(tl.arrivals), {a})));
            }
            py::dict out;
            out["ok"] = result.ok;
            out["reason"] = result.reason;
            out["timelines"] = timelines;
            out["priority"] = result.priority;
            py::list kept;
            for (const char k : result.kept) {
                kept.append(py::bool_(k != 0));
            }
            out["kept"] = kept;
            out["orders_tried"] = result.orders_tried;
            out["expansions"] = result.expansions;
            out["seconds"] = result.seconds;
            return out;
        },
        py::arg("robots"), py::arg("time_limit") = 60.0, py::arg("max_orders") = 8,
        py::arg("stop") = nullptr, py::arg("connectivity") = 8, py::arg("polish_orders") = 4,
        py::arg("first_order") = std::vector<int>{},
        "Times a team collision-free (prioritised SIPP, see schedule_planner.hpp); a StopToken "
        "`stop` ends it from another thread (ok False, reason 'stopped on request'). Each robot "
        "is a dict: name, navigable (2-D bool), start (pixel id row * cols + col), stands "
        "(int32 pixel ids), dwell (seconds per stand, >= 0), radius (px), speed (px/s), optionally "
        "finish (pixel id where it must end, or None) and fixed ((pixels, times, arrivals): a "
        "timed path kept as a reservation when it stands, ExecutionRobot::fixed); connectivity 8 "
        "or 4 (its motion); "
        "polish_orders: how many more priority orders to try after the first schedule found "
        "(the earliest-ending is kept); first_order: a priority order (robot indices) tried "
        "before the planner's own. Returns a "
        "dict: ok, reason, timelines [(pixels, times, arrivals)] in robot order, priority, "
        "kept (per robot: its fixed path kept), orders_tried, expansions, seconds.");
}

} // namespace actmap::bindings
