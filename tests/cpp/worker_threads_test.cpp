#include "actmap/worker_threads.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

#if defined(__linux__)
#include <sched.h>
#endif

namespace {

// Sets ACTMAP_THREADS for one test and restores the variable as it was.
class ThreadsVariable {
  public:
    explicit ThreadsVariable(const char* value) {
        if (const char* old = std::getenv("ACTMAP_THREADS")) {
            had_ = true;
            old_ = old;
        }
        if (value != nullptr) {
            setenv("ACTMAP_THREADS", value, 1);
        } else {
            unsetenv("ACTMAP_THREADS");
        }
    }
    ~ThreadsVariable() {
        if (had_) {
            setenv("ACTMAP_THREADS", old_.c_str(), 1);
        } else {
            unsetenv("ACTMAP_THREADS");
        }
    }
    ThreadsVariable(const ThreadsVariable&) = delete;
    ThreadsVariable& operator=(const ThreadsVariable&) = delete;

  private:
    bool had_ = false;
    std::string old_;
};

std::size_t hardware() { return std::max(1u, std::thread::hardware_concurrency()); }

} // namespace

TEST(WorkerThreads, AtLeastOneAndAtMostTheHardware) {
    ThreadsVariable unset(nullptr);
    EXPECT_GE(actmap::worker_threads(), 1u);
    EXPECT_LE(actmap::worker_threads(), hardware());
}

TEST(WorkerThreads, TheVariableLowersButNeverRaises) {
    ThreadsVariable one("1");
    EXPECT_EQ(actmap::worker_threads(), 1u);
    ThreadsVariable many("100000");
    EXPECT_LE(actmap::worker_threads(), hardware());
}

TEST(WorkerThreads, AValueThatIsNotAPositiveIntegerIsIgnored) {
    std::size_t plain = 0;
    {
        ThreadsVariable unset(nullptr);
        plain = actmap::worker_threads();
    }
    for (const char* bad : {"", "0", "-3", "2x", "abc", "1.5", "99999999999999999999999"}) {
        ThreadsVariable value(bad);
        EXPECT_EQ(actmap::worker_threads(), plain) << "ACTMAP_THREADS=" << bad;
    }
}

#if defined(__linux__)
TEST(WorkerThreads, FollowsTheAffinityMask) {
    ThreadsVariable unset(nullptr);
    cpu_set_t saved;
    ASSERT_EQ(sched_getaffinity(0, sizeof(saved), &saved), 0);
    int first = -1;
    for (int cpu = 0; cpu < CPU_SETSIZE && first < 0; ++cpu) {
        if (CPU_ISSET(cpu, &saved)) {
            first = cpu;
        }
    }
    ASSERT_GE(first, 0);
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(first, &one);
    ASSERT_EQ(sched_setaffinity(0, sizeof(one), &one), 0);
    const std::size_t pinned = actmap::worker_threads();
    ASSERT_EQ(sched_setaffinity(0, sizeof(saved), &saved), 0);
    EXPECT_EQ(pinned, 1u);
}
#endif
