// Bindings of the planner: StripsTask (read-only), TaskBuilder-based construction, solve,
// solve_many and relaxed costs. Arguments are checked with the GIL held; every long call runs
// under gil_scoped_release and touches no Python object.
//
// Ctrl-C and StopToken: interruptible.hpp.

#include "bind.hpp"
#include "interruptible.hpp"

#include "actmap/errors.hpp"
#include "actmap/planning/heuristics/relaxed_costs.hpp"
#include "actmap/planning/pddl/read_task.hpp"
#include "actmap/planning/search/solve.hpp"
#include "actmap/planning/task/task_builder.hpp"

#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <tuple>
#include <type_traits>

namespace actmap::bindings {

using namespace actmap::planning;

namespace {

// Held non-const (pybind11 holders cannot be shared_ptr<const T>); only const methods bound.
using TaskPtr = std::shared_ptr<StripsTask>;
using OperatorSpec = std::tuple<std::string, std::vector<int>, std::vector<int>, std::vector<int>>;

/// The UTF-8 text of a str in one copy (PyUnicode_AsUTF8AndSize: no encoding for ASCII).
std::string utf8(const py::str& s) {
    Py_ssize_t size = 0;
    const char* data = PyUnicode_AsUTF8AndSize(s.ptr(), &size);
    if (data == nullptr)
        throw py::error_already_set();
    return std::string(data, static_cast<std::size_t>(size));
}

std::vector<int> ids(IdRange r) { return std::vector<int>(r.begin(), r.end()); }

/// IndexError unless 0 <= i < n (pybind11 maps py::index_error to IndexError).
int checked_index(long long i, int n, const char* what) {
    if (i < 0 || i >= n)
        throw py::index_error(std::string(what) + " id " + std::to_string(i) +
                              " out of range [0, " + std::to_string(n) + ")");
    return static_cast<int>(i);
}

std::vector<int> checked_facts(const StripsTask& t, const std::vector<long long>& facts) {
    std::vector<int> out;
    out.reserve(facts.size());
    for (long long f : facts)
        out.push_back(checked_index(f, t.num_facts(), "fact"));
    return out;
}

} // namespace

void bind_stop_token(py::module_& m) {
    g_main_thread =
        py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
    py::class_<StopToken, StopTokenPtr>(m, "StopToken",
                                        "A stop switch for native calls in any thread.")
        .def(py::init<>())
        .def(
            "stop", [](StopToken& t) { t.stopped = true; },
            "Stops every native call that was given this token (grounding, search, geometry, "
            "the stop re-ordering; within ~20 ms).")
        .def_property_readonly("stopped", [](const StopToken& t) { return t.stopped.load(); });
}

void bind_planning(py::module_& m) {
    py::class_<StripsTask, TaskPtr>(m, "StripsTask", "A grounded STRIPS task (immutable).")
        .def_property_readonly("num_facts", &StripsTask::num_facts)
        .def_property_readonly("num_operators", &StripsTask::num_operators)
        .def(
            "fact_name",
            [](const StripsTask& t, long long f) {
                return t.fact_name(checked_index(f, t.num_facts(), "fact"));
            },
            py::arg("fact"))
        .def(
            "operator_name",
            [](const StripsTask& t, long long op) {
                return t.operator_name(checked_index(op, t.num_operators(), "operator"));
            },
            py::arg("op"))
        .def("fact_index", &StripsTask::fact_index, py::arg("name"))
        .def_property_readonly("fact_names", &StripsTask::fact_names)
        .def_property_readonly("operator_names", &StripsTask::operator_names)
        .def_property_readonly("init", &StripsTask::init)
        .def_property_readonly("goal", &StripsTask::goal)
        .def_property_readonly("negative_goal", &StripsTask::negative_goal)
        .def(
            "preconditions",
            [](const StripsTask& t, long long op) {
                return ids(t.preconditions(checked_index(op, t.num_operators(), "operator")));
            },
            py::arg("op"))
        .def(
            "negative_preconditions",
            [](const StripsTask& t, long long op) {
                return ids(
                    t.negative_preconditions(checked_index(op, t.num_operators(), "operator")));
            },
            py::arg("op"))
        .def(
            "add_effects",
            [](const StripsTask& t, long long op) {
                return ids(t.add_effects(checked_index(op, t.num_operators(), "operator")));
            },
            py::arg("op"))
        .def(
            "delete_effects",
            [](const StripsTask& t, long long op) {
                return ids(t.delete_effects(checked_index(op, t.num_operators(), "operator")));
            },
            py::arg("op"))
        .def_property_readonly("warnings", &StripsTask::warnings)
        .def_property_readonly("parse_time", &StripsTask::parse_time)
        .def_property_readonly("grounding_time", &StripsTask::grounding_time);

    m.def(
        "read_task",
        [](const py::str& domain, const std::string& domain_name, const py::str& problem,
           const std::string& problem_name, double time_limit, const StopTokenPtr& token) {
            // The limit counts from here, the copy of the texts included: a 329 MB problem's
            // conversion to std::string (encoded, then copied twice) took 1 s outside it. The
            // texts are copied once, from the str's own UTF-8 form.
            const auto t0 = std::chrono::steady_clock::now();
            PddlSource d = PddlSource::from_text(utf8(domain), domain_name);
            PddlSource p = PddlSource::from_text(utf8(problem), problem_name);
            return run_interruptible(token, [d = std::move(d), p = std::move(p), time_limit,
                                             t0](const std::atomic<bool>* stop) {
                ReadLimits limits;
                limits.time_limit = time_limit;
                if (time_limit > 0.0 && time_limit < 1e9) // read_task refuses NaN and inf
                    limits.deadline =
                        t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(time_limit));
                limits.stop = stop;
                return std::make_shared<StripsTask>(read_task(d, p, limits));
            });
        },
        py::arg("domain"), py::arg("domain_name"), py::arg("problem"), py::arg("problem_name"),
        py::arg("time_limit") = 0.0, py::arg("stop") = nullptr,
        "Parses and grounds PDDL texts (names are used in error messages); time_limit <= 0: "
        "none. Ctrl-C and the stop token end grounding.");

    m.def(
        "build_task",
        [](const std::vector<std::string>& facts, const std::vector<int>& init,
           const std::vector<int>& goal, const std::vector<OperatorSpec>& operators,
           const std::vector<std::vector<int>>& negative_pre,
           const std::vector<int>& negative_goal) {
            if (!negative_pre.empty() && negative_pre.size() != operators.size())
                throw InputError("build_task: one negative-precondition list per operator");
            py::gil_scoped_release release;
            TaskBuilder b;
            for (const std::string& f : facts)
                b.add_fact(f);
            for (std::size_t i = 0; i < operators.size(); ++i) {
                const auto& [name, pre, add, del] = operators[i];
                b.add_operator(name, pre, add, del,
                               negative_pre.empty() ? std::vector<int>{} : negative_pre[i]);
            }
            b.set_init(init);
            b.set_goal(goal, negative_goal);
            return std::make_shared<StripsTask>(b.build());
        },
        py::arg("facts"), py::arg("init"), py::arg("goal"), py::arg("operators"),
        py::arg("negative_preconditions") = std::vector<std::vector<int>>{},
        py::arg("negative_goal") = std::vector<int>{});

    py::class_<SearchStats>(m, "SearchStats")
        .def_readonly("expansions", &SearchStats::expansions)
        .def_readonly("evaluations", &SearchStats::evaluations)
        .def_readonly("generated", &SearchStats::generated)
        .def_readonly("search_time", &SearchStats::search_time)
        .def_readonly("parse_time", &SearchStats::parse_time)
        .def_readonly("grounding_time", &SearchStats::grounding_time)
        .def_readonly("peak_memory_kb", &SearchStats::peak_memory_kb)
        .def_readonly("plan_length", &SearchStats::plan_length)
        .def_readonly("limit", &SearchStats::limit)
        .def_readonly("warnings", &SearchStats::warnings);
    py::class_<SearchResult>(m, "SearchResult")
        .def_property_readonly(
            "status", [](const SearchResult& r) { return std::string(to_string(r.status)); })
        .def_readonly("plan", &SearchResult::plan)
        .def_readonly("stats", &SearchResult::stats);

    m.def(
        "solve",
        [](const TaskPtr& task, double time_limit, long long max_expansions, std::size_t memory_mb,
           bool preferred, const std::string& landmarks, const StopTokenPtr& token) {
            SolveOptions o =
                make_options(time_limit, max_expansions, memory_mb, preferred, landmarks);
            validate_limits(o.limits);
            return run_interruptible(token, [task, o](const std::atomic<bool>* stop) mutable {
                o.limits.stop = stop;
                return solve(*task, o);
            });
        },
        py::arg("task"), py::arg("time_limit"), py::arg("max_expansions"),
        py::arg("memory_limit_mb"), py::arg("preferred"), py::arg("landmarks"),
        py::arg("stop") = nullptr);
    m.def(
        "solve_many",
        [](const std::vector<TaskPtr>& tasks, double time_limit, long long max_expansions,
           std::size_t memory_mb, bool preferred, const std::string& landmarks,
           const StopTokenPtr& token) {
            SolveOptions o =
                make_options(time_limit, max_expansions, memory_mb, preferred, landmarks);
            validate_limits(o.limits);
            share_deadline(o, time_limit); // tasks waiting for a free thread share it
            return run_interruptible(token, [tasks, o](const std::atomic<bool>* stop) mutable {
                std::vector<const StripsTask*> raw;
                for (const TaskPtr& t : tasks)
                    raw.push_back(t.get());
                o.limits.stop = stop;
                return solve_many(raw, o);
            });
        },
        py::arg("tasks"), py::arg("time_limit"), py::arg("max_expansions"),
        py::arg("memory_limit_mb"), py::arg("preferred"), py::arg("landmarks"),
        py::arg("stop") = nullptr);

    m.def(
        "relaxed_plan_costs",
        [](const TaskPtr& task, const std::vector<long long>& fact_ids) {
            const std::vector<int> facts = checked_facts(*task, fact_ids);
            std::vector<int> out;
            {
                py::gil_scoped_release release;
                out = relaxed_plan_costs(*task, facts);
            }
            const ssize_t n = static_cast<ssize_t>(out.size());
            return to_numpy(std::move(out), {n});
        },
        py::arg("task"), py::arg("facts"));
    m.def(
        "relaxed_costs",
        [](const TaskPtr& task, const std::string& kind, const std::vector<long long>& fact_ids) {
            const std::vector<int> facts = checked_facts(*task, fact_ids);
            RelaxedCostKind k;
            if (kind == "hadd")
                k = RelaxedCostKind::add;
            else if (kind == "hmax")
                k = RelaxedCostKind::max;
            else
                throw InputError("relaxed_costs: kind must be 'hadd' or 'hmax', got '" + kind +
                                 "'");
            std::vector<int> out;
            {
                py::gil_scoped_release release;
                out = relaxed_costs(*task, k, facts);
            }
            const ssize_t n = static_cast<ssize_t>(out.size());
            return to_numpy(std::move(out), {n});
        },
        py::arg("task"), py::arg("kind"), py::arg("facts"));
}

} // namespace actmap::bindings
