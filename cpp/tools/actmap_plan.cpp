// actmap-plan DOMAIN PROBLEM [--plan-file F] [--time-limit S] [--max-expansions N]
//             [--memory-limit-mb M] [--no-preferred] [--landmarks L] [--landmark-preferred]
//
// The native planner's command line: parse, ground, lazy GBFS with FF (lama-first, unit cost).
// The plan goes to F in IPC format if --plan-file is given, else to stdout; statistics go to
// stderr, one "key: value" per line. Exit codes: 0 solved, 10 proven unsolvable, 11 a limit
// stopped the run, 2 bad input (the message on stderr).

#include "actmap/errors.hpp"
#include "actmap/planning/pddl/read_task.hpp"
#include "actmap/planning/search/solve.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {

constexpr int exit_solved = 0;
constexpr int exit_bad_input = 2;
constexpr int exit_unsolvable = 10;
constexpr int exit_limit = 11;

const char* usage =
    "usage: actmap-plan DOMAIN PROBLEM [--plan-file F] [--time-limit S] [--max-expansions N]\n"
    "                   [--memory-limit-mb M] [--no-preferred] [--landmarks L]\n"
    "                   [--landmark-preferred]\n"
    "\n"
    "Native lama-first planner (lazy greedy best-first search, FF heuristic, preferred\n"
    "operators, unit cost) for STRIPS PDDL with typing, negative preconditions and equality.\n"
    "\n"
    "  --plan-file F        write the plan to F (IPC format); default: print it to stdout\n"
    "  --time-limit S       wall-clock seconds for the whole run (parsing and grounding included)\n"
    "  --max-expansions N   stop after N expanded states\n"
    "  --memory-limit-mb M  stop when the search's own data exceed M MiB\n"
    "  --no-preferred       do not use preferred operators\n"
    "  --landmarks L        second heuristic: full (landmark count, default, as\n"
    "                       lama-first), goals (goal count), none (FF alone)\n"
    "  --landmark-preferred also prefer operators that achieve a future landmark\n"
    "                       (lama-first does not)\n"
    "  --help               show this text\n"
    "\n"
    "Statistics go to stderr. Exit codes: 0 solved, 10 unsolvable, 11 limit reached,\n"
    "2 bad input or usage.\n";

double parse_number(const std::string& flag, const std::string& value) {
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || v < 0)
        throw std::invalid_argument(flag + ": expected a non-negative number, got '" + value + "'");
    return v;
}

} // namespace

int main(int argc, char** argv) {
    using namespace actmap::planning;
    const auto t0 = std::chrono::steady_clock::now();
    std::string domain, problem, plan_file;
    double time_limit = 0.0;
    SolveOptions options;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= argc)
                    throw std::invalid_argument(arg + ": missing value");
                return argv[++i];
            };
            if (arg == "--help" || arg == "-h") {
                std::cout << usage;
                return exit_solved;
            } else if (arg == "--plan-file") {
                plan_file = value();
            } else if (arg == "--time-limit") {
                time_limit = parse_number(arg, value());
            } else if (arg == "--max-expansions") {
                options.limits.max_expansions = static_cast<long long>(parse_number(arg, value()));
            } else if (arg == "--memory-limit-mb") {
                options.limits.memory_limit_mb =
                    static_cast<std::size_t>(parse_number(arg, value()));
            } else if (arg == "--landmarks") {
                const std::string v = value();
                if (v == "none")
                    options.landmarks = Landmarks::none;
                else if (v == "goals")
                    options.landmarks = Landmarks::goals;
                else if (v == "full")
                    options.landmarks = Landmarks::full;
                else
                    throw std::invalid_argument("--landmarks: expected none, goals or full");
            } else if (arg == "--landmark-preferred") {
                options.landmark_preferred = true;
            } else if (arg == "--no-preferred") {
                options.search.use_preferred = false;
            } else if (!arg.empty() && arg[0] == '-') {
                throw std::invalid_argument("unknown option '" + arg + "'");
            } else if (domain.empty()) {
                domain = arg;
            } else if (problem.empty()) {
                problem = arg;
            } else {
                throw std::invalid_argument("unexpected argument '" + arg + "'");
            }
        }
        if (problem.empty())
            throw std::invalid_argument("expected DOMAIN and PROBLEM");
    } catch (const std::invalid_argument& e) {
        std::cerr << "actmap-plan: " << e.what() << "\n\n" << usage;
        return exit_bad_input;
    }

    StripsTask task;
    try {
        task = read_task(PddlSource::from_file(domain), PddlSource::from_file(problem), time_limit);
    } catch (const actmap::PddlError& e) {
        std::cerr << "actmap-plan: error: " << e.what() << "\n";
        return exit_bad_input;
    } catch (const GroundingTimeout& e) {
        std::cerr << "actmap-plan: " << e.what() << "\nstatus: limit_reached\nlimit: time\n";
        return exit_limit;
    }
    for (const std::string& w : task.warnings())
        std::cerr << "actmap-plan: warning: " << w << "\n";

    if (time_limit > 0.0) {
        const double used =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        // The limit covers the whole run: the search gets what parsing and grounding left.
        options.limits.time_limit = std::max(time_limit - used, 1e-9);
    }
    const SearchResult result = solve(task, options);
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    if (result.status == SearchStatus::solved) {
        std::ostringstream plan;
        for (int op : result.plan)
            plan << task.operator_name(op) << "\n";
        plan << "; cost = " << result.plan.size() << " (unit cost)\n";
        if (plan_file.empty()) {
            std::cout << plan.str();
        } else {
            std::ofstream out(plan_file);
            if (!out || !(out << plan.str())) {
                std::cerr << "actmap-plan: error: cannot write plan file '" << plan_file << "'\n";
                return exit_bad_input;
            }
        }
    }
    const SearchStats& s = result.stats;
    std::cerr << "status: " << to_string(result.status) << "\n";
    if (!s.limit.empty())
        std::cerr << "limit: " << s.limit << "\n";
    std::cerr << "facts: " << task.num_facts() << "\n"
              << "operators: " << task.num_operators() << "\n"
              << "plan_length: " << s.plan_length << "\n"
              << "expansions: " << s.expansions << "\n"
              << "evaluations: " << s.evaluations << "\n"
              << "generated: " << s.generated << "\n"
              << "dead_ends: " << s.dead_ends << "\n"
              << "parse_time: " << s.parse_time << "\n"
              << "grounding_time: " << s.grounding_time << "\n"
              << "search_time: " << s.search_time << "\n"
              << "total_time: " << total << "\n"
              << "peak_memory_kb: " << s.peak_memory_kb << "\n";
    switch (result.status) {
    case SearchStatus::solved:
        return exit_solved;
    case SearchStatus::unsolvable:
        return exit_unsolvable;
    case SearchStatus::limit_reached:
        return exit_limit;
    }
    return exit_limit;
}
