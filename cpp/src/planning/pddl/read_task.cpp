#include "actmap/planning/pddl/read_task.hpp"

#include "planning/pddl/grounder.hpp"
#include "planning/pddl/lifted_task.hpp"

#include <cmath>
#include <string>

namespace actmap::planning {

StripsTask read_task(const PddlSource& domain, const PddlSource& problem,
                     const ReadLimits& limits) {
    using clock = std::chrono::steady_clock;
    if (!std::isfinite(limits.time_limit))
        throw InputError("read_task: time_limit must be a finite number of seconds, got " +
                         std::to_string(limits.time_limit));
    const auto t0 = clock::now();
    pddl::GroundingLimits grounding{limits.deadline, limits.stop};
    if (limits.time_limit > 0.0) {
        // Past ~292 years the duration would overflow clock ticks; such a limit is no limit.
        if (limits.time_limit < 1e9) {
            const auto own = t0 + std::chrono::duration_cast<clock::duration>(
                                      std::chrono::duration<double>(limits.time_limit));
            if (!grounding.deadline || own < *grounding.deadline)
                grounding.deadline = own;
        }
    }
    // Parsing is inside the limits too: a 131 MB problem takes seconds to read.
    const auto poll = [&grounding] {
        if (grounding.stop && grounding.stop->load(std::memory_order_relaxed))
            throw GroundingStopped("parsing stopped on request");
        if (grounding.deadline && clock::now() > *grounding.deadline)
            throw GroundingTimeout("parsing stopped: time limit reached");
    };
    pddl::LiftedTask lifted = pddl::parse_lifted_task(domain, problem, poll);
    const auto t1 = clock::now();
    StripsTask task = pddl::ground(lifted, grounding);
    const auto t2 = clock::now();
    task.set_times(std::chrono::duration<double>(t1 - t0).count(),
                   std::chrono::duration<double>(t2 - t1).count());
    return task;
}

StripsTask read_task(const PddlSource& domain, const PddlSource& problem, double time_limit) {
    ReadLimits limits;
    limits.time_limit = time_limit;
    return read_task(domain, problem, limits);
}

} // namespace actmap::planning
