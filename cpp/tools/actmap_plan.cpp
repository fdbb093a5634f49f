// actmap-plan DOMAIN PROBLEM [--plan-file F] [--time-limit S] [--max-expansions N]
//             [--memory-limit-mb M] [--no-preferred] [--landmarks L] [--landmark-preferred]
//             [--second-search-after N]
//
// The native planner's command line: parse, ground, lazy GBFS with FF (lama-first, unit cost).
// The plan goes to F in IPC format if --plan-file is given, else to stdout; statistics go to
// stderr, one "key: value" per line. Exit codes: 0 solved, 10 proven unsolvable, 11 a limit
// stopped the run, 2 bad input (the message on stderr).
//
// --time-limit and --memory-limit-mb bound the whole process (parsing, grounding, search): a
// watchdog thread polls the clock and the resident memory every 10 ms and raises the stop flag
// that grounding and search observe; should the run not end within half a second after that
// (or memory keep growing past the limit by 5 %), the watchdog prints the verdict and ends the
// process itself. "peak_rss_kb" is this program's peak resident memory (VmHWM).

#include "actmap/errors.hpp"
#include "actmap/planning/pddl/read_task.hpp"
#include "actmap/planning/search/solve.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace {

constexpr int exit_solved = 0;
constexpr int exit_bad_input = 2;
constexpr int exit_unsolvable = 10;
constexpr int exit_limit = 11;

const char* usage =
    "usage: actmap-plan DOMAIN PROBLEM [--plan-file F] [--time-limit S] [--max-expansions N]\n"
    "                   [--memory-limit-mb M] [--no-preferred] [--landmarks L]\n"
    "                   [--landmark-preferred] [--second-search-after N]\n"
    "\n"
    "Native lama-first planner (lazy greedy best-first search, FF heuristic, preferred\n"
    "operators, unit cost) for STRIPS PDDL with typing, negative preconditions and equality.\n"
    "\n"
    "  --plan-file F        write the plan to F (IPC format); default: print it to stdout\n"
    "  --time-limit S       wall-clock seconds for the whole run (parsing, grounding and\n"
    "                       search); 0 = none\n"
    "  --max-expansions N   stop after N expanded states (an integer); 0 = none\n"
    "  --memory-limit-mb M  stop when the process's resident memory exceeds M MiB (parsing,\n"
    "                       grounding and search; an integer); 0 = none\n"
    "  --no-preferred       do not use preferred operators\n"
    "  --landmarks L        second heuristic: full (landmark count, default, as\n"
    "                       lama-first), goals (goal count), none (FF alone)\n"
    "  --landmark-preferred also prefer operators that achieve a future landmark\n"
    "                       (lama-first does not)\n"
    "  --second-search-after N\n"
    "                       once lama-first has gone N expansions (and as many as\n"
    "                       before) without a new best h, run a second search that\n"
    "                       also prefers those operators beside it, taking turns\n"
    "                       (default 1000; 0 = never)\n"
    "  --help               show this text\n"
    "\n"
    "Statistics go to stderr. Exit codes: 0 solved, 10 unsolvable, 11 limit reached,\n"
    "2 bad input or usage.\n";

// A value echoed in a message, cut like the PDDL reader's tokens.
std::string shown(const std::string& text) {
    return text.size() <= 60 ? "'" + text + "'" : "'" + text.substr(0, 60) + "...'";
}

double parse_seconds(const std::string& flag, const std::string& value) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(value.c_str(), &end);
    // strtod reads "nan" and "inf": a NaN limit would compare false with everything and
    // silently mean "no limit".
    if (value.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) || v < 0)
        throw std::invalid_argument(flag + ": expected a finite number of seconds >= 0, got " +
                                    shown(value));
    return v;
}

long long parse_count(const std::string& flag, const std::string& value, long long max) {
    // Digits only: "2.7" is not silently 2, "1e30" not an overflow, "-1" not a huge count.
    if (value.empty() || value.size() > 19 ||
        value.find_first_not_of("0123456789") != std::string::npos)
        throw std::invalid_argument(flag + ": expected an integer from 0 to " +
                                    std::to_string(max) + ", got " + shown(value));
    const long long v = std::stoll(value);
    if (v > max)
        throw std::invalid_argument(flag + ": expected an integer from 0 to " +
                                    std::to_string(max) + ", got " + shown(value));
    return v;
}

/// Resident memory of this process in bytes (0 when unknown).
std::size_t resident_bytes() {
#if defined(__linux__)
    if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
        unsigned long long size = 0, resident = 0;
        const int n = std::fscanf(f, "%llu %llu", &size, &resident);
        std::fclose(f);
        if (n == 2)
            return static_cast<std::size_t>(resident) *
                   static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    }
#endif
#if defined(__unix__) || defined(__APPLE__)
    rusage usage{}; // peak, not current: good enough where /proc is missing
    if (getrusage(RUSAGE_SELF, &usage) == 0)
#if defined(__APPLE__)
        return static_cast<std::size_t>(usage.ru_maxrss);
#else
        return static_cast<std::size_t>(usage.ru_maxrss) * 1024;
#endif
#endif
    return 0;
}

/// Peak resident memory of this program image in KiB (VmHWM; -1 when unknown). Unlike
/// getrusage's ru_maxrss it does not include the parent's memory when started by vfork+exec.
long long peak_resident_kb() {
#if defined(__linux__)
    if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
        char line[256];
        long long kb = -1;
        while (std::fgets(line, sizeof line, f))
            if (std::sscanf(line, "VmHWM: %lld kB", &kb) == 1)
                break;
        std::fclose(f);
        return kb;
    }
#endif
    return -1;
}

/// Holds the whole-process limits: raises `stop` at the deadline or when resident memory
/// passes the limit, and ends the process itself if the run does not wrap up soon after.
class Watchdog {
  public:
    using clock = std::chrono::steady_clock;

    Watchdog(clock::time_point t0, double time_limit, std::size_t memory_mb)
        : t0_(t0), time_limit_(time_limit), memory_bytes_(memory_mb * 1024 * 1024) {
        if (time_limit_ > 0.0 || memory_bytes_ > 0)
            thread_ = std::thread([this] { run(); });
    }
    ~Watchdog() {
        finish();
        if (thread_.joinable())
            thread_.join();
    }
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

    const std::atomic<bool>* flag() const { return &stop_; }
    /// "time" or "memory" once a limit was hit, else empty.
    std::string reason() {
        std::lock_guard<std::mutex> lock(mutex_);
        return reason_;
    }
    /// The run is over: the watchdog will not end the process any more.
    void finish() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            finished_ = true;
        }
        wake_.notify_all();
    }

  private:
    void run() {
        std::unique_lock<std::mutex> lock(mutex_);
        std::optional<clock::time_point> hit_at;
        while (!finished_) {
            // 2 ms: memory can grow by tens of MB in 10 ms (a vector doubling its buffer).
            wake_.wait_for(lock, std::chrono::milliseconds(memory_bytes_ > 0 ? 2 : 10));
            if (finished_)
                return;
            const auto now = clock::now();
            const double elapsed = std::chrono::duration<double>(now - t0_).count();
            const std::size_t rss = memory_bytes_ > 0 ? resident_bytes() : 0;
            if (!hit_at) {
                if (time_limit_ > 0.0 && elapsed >= time_limit_)
                    reason_ = "time";
                else if (memory_bytes_ > 0 && rss > memory_bytes_)
                    reason_ = "memory";
                if (!reason_.empty()) {
                    hit_at = now;
                    stop_ = true;
                }
                continue;
            }
            // Stopped, but still running: past 0.5 s, or with memory still growing past the
            // limit, end the process here (freeing a huge task alone can take seconds).
            const bool late = now - *hit_at > std::chrono::milliseconds(500);
            const bool growing = memory_bytes_ > 0 && rss > memory_bytes_ + memory_bytes_ / 20;
            if (late || growing) {
                std::fprintf(stderr,
                             "actmap-plan: %s limit reached, ending the process\n"
                             "status: limit_reached\nlimit: %s\ntotal_time: %g\n"
                             "peak_rss_kb: %lld\n",
                             reason_.c_str(), reason_.c_str(), elapsed, peak_resident_kb());
                std::fflush(stderr);
                std::_Exit(exit_limit);
            }
        }
    }

    clock::time_point t0_;
    double time_limit_;
    std::size_t memory_bytes_;
    std::atomic<bool> stop_{false};
    std::mutex mutex_;
    std::condition_variable wake_;
    bool finished_ = false;
    std::string reason_;
    std::thread thread_;
};

} // namespace

int main(int argc, char** argv) {
    using namespace actmap::planning;
    const auto t0 = std::chrono::steady_clock::now();
    std::string domain, problem, plan_file;
    double time_limit = 0.0;
    std::size_t memory_limit_mb = 0;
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
                time_limit = parse_seconds(arg, value());
            } else if (arg == "--max-expansions") {
                options.limits.max_expansions =
                    parse_count(arg, value(), std::numeric_limits<long long>::max());
            } else if (arg == "--memory-limit-mb") {
                memory_limit_mb = static_cast<std::size_t>(
                    parse_count(arg, value(), static_cast<long long>(max_memory_limit_mb)));
            } else if (arg == "--landmarks") {
                try {
                    options.landmarks = parse_landmarks(value());
                } catch (const std::invalid_argument& e) {
                    throw std::invalid_argument(std::string("--landmarks: ") + e.what());
                }
            } else if (arg == "--second-search-after") {
                options.second_search_after =
                    parse_count(arg, value(), std::numeric_limits<long long>::max());
            } else if (arg == "--landmark-preferred") {
                options.landmark_preferred = true;
            } else if (arg == "--no-preferred") {
                options.search.use_preferred = false;
            } else if (!arg.empty() && arg[0] == '-') {
                throw std::invalid_argument("unknown option " + shown(arg));
            } else if (domain.empty()) {
                domain = arg;
            } else if (problem.empty()) {
                problem = arg;
            } else {
                throw std::invalid_argument("unexpected argument " + shown(arg));
            }
        }
        if (problem.empty())
            throw std::invalid_argument("expected DOMAIN and PROBLEM");
    } catch (const std::invalid_argument& e) {
        std::cerr << "actmap-plan: " << e.what() << "\n\n" << usage;
        return exit_bad_input;
    }

    Watchdog watchdog(t0, time_limit, memory_limit_mb);
    auto stopped_by_watchdog = [&](const char* what, const char* own_limit = "stopped") {
        watchdog.finish();
        const std::string limit = watchdog.reason().empty() ? own_limit : watchdog.reason();
        // Say which limit stopped it: "stopped on request" alone reads like a user's stop.
        const std::string why = limit == "time"     ? " (the time limit was reached)"
                                : limit == "memory" ? " (the memory limit was reached)"
                                                    : "";
        std::cerr << "actmap-plan: " << what << why << "\nstatus: limit_reached\nlimit: " << limit
                  << "\npeak_rss_kb: " << peak_resident_kb() << "\n";
        return exit_limit;
    };
    StripsTask task;
    try {
        ReadLimits read_limits;
        read_limits.time_limit = time_limit;
        read_limits.stop = watchdog.flag();
        task =
            read_task(PddlSource::from_file(domain), PddlSource::from_file(problem), read_limits);
    } catch (const actmap::InputError& e) {
        watchdog.finish();
        std::cerr << "actmap-plan: error: " << e.what() << "\n";
        return exit_bad_input;
    } catch (const GroundingTimeout& e) {
        return stopped_by_watchdog(e.what(), "time");
    } catch (const GroundingStopped& e) {
        return stopped_by_watchdog(e.what());
    } catch (const std::bad_alloc&) {
        return stopped_by_watchdog("out of memory while grounding");
    }
    for (const std::string& w : task.warnings())
        std::cerr << "actmap-plan: warning: " << w << "\n";

    if (time_limit > 0.0) {
        const double used =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        // The limit covers the whole run: the search gets what parsing and grounding left.
        options.limits.time_limit = std::max(time_limit - used, 1e-9);
    }
    options.limits.stop = watchdog.flag();
    SearchResult result;
    try {
        result = solve(task, options);
    } catch (const std::bad_alloc&) {
        return stopped_by_watchdog("out of memory while searching");
    }
    watchdog.finish();
    if (result.stats.limit == "stopped" && !watchdog.reason().empty())
        result.stats.limit = watchdog.reason();
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    if (result.status == SearchStatus::solved) {
        std::ostringstream plan;
        for (int op : result.plan)
            plan << task.operator_name(op) << "\n";
        plan << "; cost = " << result.plan.size() << " (unit cost)\n";
        // A full disk (ENOSPC) shows only when the buffer is flushed: flushed and checked here,
        // so that a plan that was not written is never reported as found.
        if (plan_file.empty()) {
            std::cout << plan.str();
            std::cout.flush();
            if (!std::cout) {
                const int err = errno;
                std::cerr << "actmap-plan: error: cannot write the plan to stdout"
                          << (err ? std::string(": ") + std::strerror(err) : std::string()) << "\n";
                return exit_bad_input;
            }
        } else {
            std::ofstream out(plan_file);
            if (out)
                out << plan.str();
            if (out)
                out.flush();
            if (out)
                out.close();
            if (!out) {
                const int err = errno;
                std::cerr << "actmap-plan: error: cannot write plan file '" << plan_file << "'"
                          << (err ? std::string(": ") + std::strerror(err) : std::string()) << "\n";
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
              << "second_search_at: " << s.second_search_at << "\n"
              << "solved_by_second: " << (s.solved_by_second ? "yes" : "no") << "\n"
              << "parse_time: " << s.parse_time << "\n"
              << "grounding_time: " << s.grounding_time << "\n"
              << "search_time: " << s.search_time << "\n"
              << "total_time: " << total << "\n"
              << "peak_memory_kb: " << s.peak_memory_kb << "\n"
              << "peak_rss_kb: " << peak_resident_kb() << "\n";
    int code = exit_limit;
    switch (result.status) {
    case SearchStatus::solved:
        code = exit_solved;
        break;
    case SearchStatus::unsolvable:
        code = exit_unsolvable;
        break;
    case SearchStatus::limit_reached:
        code = exit_limit;
        break;
    }
    // Everything is written: end without freeing the task and search data one allocation at
    // a time (seconds for a huge task, and the time limit covers the whole process).
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(code);
}
