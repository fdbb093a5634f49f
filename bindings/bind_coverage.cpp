// Bindings of actmap::coverage: conversion only.

#include "bind.hpp"

#include "actmap/coverage/tour_improvement.hpp"
#include "actmap/errors.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <stdexcept>

namespace actmap::bindings {

namespace {

using IntArray = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>;

std::vector<std::int32_t> flat_pairs(const IntArray& pairs, const char* what) {
    if (pairs.size() != 0 && (pairs.ndim() != 2 || pairs.shape(1) != 2))
        throw std::invalid_argument(std::string(what) + " must be an (N, 2) integer array");
    return {pairs.data(), pairs.data() + pairs.size()};
}

} // namespace

void bind_coverage(py::module_& m) {
    m.def(
        "improve_coverage_plan",
        [](int num_cells, const IntArray& edges, const IntArray& reach, std::int32_t start,
           const IntArray& kinds, const IntArray& a, const IntArray& b, double time_limit) {
            // NaN compares false with everything: as a budget it would mean "no limit".
            if (!std::isfinite(time_limit) || time_limit < 0)
                throw InputError("improve_coverage_plan: time_limit must be a finite number of "
                                 "seconds >= 0, got " + std::to_string(time_limit));
            coverage::CellGraph graph{num_cells, flat_pairs(edges, "edges"),
                                      flat_pairs(reach, "reach"), start};
            if (kinds.ndim() != 1 || a.ndim() != 1 || b.ndim() != 1 || kinds.size() != a.size() ||
                a.size() != b.size())
                throw std::invalid_argument("plan arrays must be 1-D and of equal length");
            std::vector<coverage::CoverageStep> plan(static_cast<std::size_t>(kinds.size()));
            for (std::size_t i = 0; i < plan.size(); ++i)
                plan[i] = {kinds.data()[i] == 0 ? coverage::CoverageStep::Kind::navigate
                                                : coverage::CoverageStep::Kind::actuate,
                           a.data()[i], b.data()[i]};
            coverage::TourOptions options;
            options.time_limit = time_limit;
            coverage::TourStats stats;
            std::vector<coverage::CoverageStep> out;
            {
                py::gil_scoped_release release;
                out = coverage::improve_coverage_plan(graph, plan, options, &stats);
            }
            std::vector<std::int32_t> ok(out.size()), oa(out.size()), ob(out.size());
            for (std::size_t i = 0; i < out.size(); ++i) {
                ok[i] = out[i].kind == coverage::CoverageStep::Kind::navigate ? 0 : 1;
                oa[i] = out[i].a;
                ob[i] = out[i].b;
            }
            const auto n = static_cast<ssize_t>(out.size());
            py::dict info;
            info["stops_before"] = stats.stops_before;
            info["stops_after"] = stats.stops_after;
            info["length_before"] = stats.length_before;
            info["length_after"] = stats.length_after;
            info["seconds"] = stats.seconds;
            return py::make_tuple(to_numpy(std::move(ok), {n}), to_numpy(std::move(oa), {n}),
                                  to_numpy(std::move(ob), {n}), info);
        },
        py::arg("num_cells"), py::arg("edges"), py::arg("reach"), py::arg("start"),
        py::arg("kinds"), py::arg("a"), py::arg("b"), py::arg("time_limit") = 5.0,
        "Improves one robot's coverage plan on its cell graph (see tour_improvement.hpp): "
        "kinds 0 = navigate a->b, 1 = actuate goal b standing on a.");
}

} // namespace actmap::bindings
