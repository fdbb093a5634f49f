// Bindings of actmap::execution: the schedule planner. Conversion only; the search runs with
// the GIL released.

#include "bind.hpp"

#include "actmap/errors.hpp"
#include "actmap/execution/schedule_planner.hpp"

#include <pybind11/stl.h>

#include <cstdint>
#include <string>
#include <vector>

namespace actmap::bindings {

namespace {

using IntArray = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>;
using FloatArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

} // namespace

void bind_execution(py::module_& m) {
    m.def(
        "plan_schedule",
        [](const std::vector<py::dict>& robots, double time_limit, int max_orders) {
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
                input.push_back(std::move(r));
            }
            execution::ScheduleOptions options;
            options.time_limit = time_limit;
            options.max_orders = max_orders;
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
            out["orders_tried"] = result.orders_tried;
            out["expansions"] = result.expansions;
            out["seconds"] = result.seconds;
            return out;
        },
        py::arg("robots"), py::arg("time_limit") = 60.0, py::arg("max_orders") = 8,
        "Times a team collision-free (prioritised SIPP, see schedule_planner.hpp). Each robot "
        "is a dict: name, navigable (2-D bool), start (pixel id row * cols + col), stands "
        "(int32 pixel ids), dwell (seconds per stand), radius (px), speed (px/s). Returns a "
        "dict: ok, reason, timelines [(pixels, times, arrivals)] in robot order, priority, "
        "orders_tried, expansions, seconds.");
}

} // namespace actmap::bindings
