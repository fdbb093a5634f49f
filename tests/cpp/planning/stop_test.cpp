// Stopping: a stop flag raised from another thread and a shared deadline end grounding and
// search promptly; unusable limits are InputErrors, not "no limit".

#include "planning_fixtures.hpp"

#include "actmap/errors.hpp"
#include "actmap/planning/search/solve.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

using namespace actmap::planning;
using namespace actmap::planning::testing;

namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t) {
    return std::chrono::duration<double>(clock_type::now() - t).count();
}

/// Raises `flag` after `ms` milliseconds, from another thread.
std::thread raise_later(std::atomic<bool>& flag, int ms) {
    return std::thread([&flag, ms] {
        std::this_thread::sleep_for(std::chrono::milliseconds(ms));
        flag = true;
    });
}

} // namespace

TEST(Stop, StopFlagEndsGrounding) {
    std::atomic<bool> stop{false};
    ReadLimits limits;
    limits.stop = &stop;
    std::thread raiser = raise_later(stop, 100);
    const auto t0 = clock_type::now();
    try {
        read_task(PddlSource::from_text(blowup_domain, "<domain>"),
                  PddlSource::from_text(blowup_problem(), "<problem>"), limits);
        ADD_FAILURE() << "grounding 4 billion actions finished";
    } catch (const GroundingTimeout&) {
        ADD_FAILURE() << "a stop is not a timeout";
    } catch (const GroundingStopped& e) {
        EXPECT_NE(std::string(e.what()).find("stopped on request"), std::string::npos);
    }
    raiser.join();
    EXPECT_LT(seconds_since(t0), 5.0); // bounded, not a speed test
}

TEST(Stop, DeadlineEndsGrounding) {
    ReadLimits limits;
    limits.deadline = clock_type::now() + std::chrono::milliseconds(50);
    EXPECT_THROW(read_task(PddlSource::from_text(blowup_domain, "<domain>"),
                           PddlSource::from_text(blowup_problem(), "<problem>"), limits),
                 GroundingTimeout);
}

TEST(Stop, NonFiniteGroundingTimeLimitIsAnInputError) {
    ReadLimits limits;
    limits.time_limit = std::nan("");
    EXPECT_THROW(read_task(PddlSource::from_text(gripper_domain, "<domain>"),
                           PddlSource::from_text(gripper2_problem, "<problem>"), limits),
                 actmap::InputError);
}

TEST(Stop, StopFlagEndsASearch) {
    StripsTask task = read_texts(toggles_domain, toggles_problem(40));
    std::atomic<bool> stop{false};
    SolveOptions o;
    o.limits.stop = &stop;
    std::thread raiser = raise_later(stop, 100);
    const auto t0 = clock_type::now();
    SearchResult r = solve(task, o);
    raiser.join();
    EXPECT_EQ(r.status, SearchStatus::limit_reached);
    EXPECT_EQ(r.stats.limit, "stopped");
    EXPECT_GT(r.stats.expansions, 0);
    EXPECT_LT(seconds_since(t0), 5.0);
}

TEST(Stop, SharedDeadlineBoundsSolveMany) {
    // Five endless searches on (at most) hardware_concurrency threads: a per-task time limit
    // would let queued tasks run past it; the shared deadline ends them all by then.
    StripsTask task = read_texts(toggles_domain, toggles_problem(40));
    std::vector<const StripsTask*> tasks(5, &task);
    SolveOptions o;
    o.limits.deadline = clock_type::now() + std::chrono::milliseconds(200);
    const auto t0 = clock_type::now();
    std::vector<SearchResult> results = solve_many(tasks, o);
    for (const SearchResult& r : results) {
        EXPECT_EQ(r.status, SearchStatus::limit_reached);
        EXPECT_EQ(r.stats.limit, "time");
    }
    EXPECT_LT(seconds_since(t0), 5.0);
}

TEST(Stop, RaisedFlagEndsASearchBeforeItStarts) {
    StripsTask task = read_texts(gripper_domain, gripper2_problem);
    std::atomic<bool> stop{true};
    SolveOptions o;
    o.limits.stop = &stop;
    SearchResult r = solve(task, o);
    EXPECT_EQ(r.status, SearchStatus::limit_reached);
    EXPECT_EQ(r.stats.limit, "stopped");
    EXPECT_EQ(r.stats.expansions, 0);
}

TEST(Stop, UnusableLimitsAreInputErrors) {
    StripsTask task = read_texts(gripper_domain, gripper2_problem);
    SolveOptions nan_time;
    nan_time.limits.time_limit = std::nan("");
    EXPECT_THROW(solve(task, nan_time), actmap::InputError);
    SolveOptions inf_time;
    inf_time.limits.time_limit = INFINITY;
    EXPECT_THROW(solve(task, inf_time), actmap::InputError);
    SolveOptions huge_memory;
    huge_memory.limits.memory_limit_mb = max_memory_limit_mb + 1;
    EXPECT_THROW(solve(task, huge_memory), actmap::InputError);
    EXPECT_THROW(solve_many({&task}, nan_time), actmap::InputError);
}
