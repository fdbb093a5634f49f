#include "actmap/planning/pddl/read_task.hpp"

#include "planning/pddl/grounder.hpp"
#include "planning/pddl/lifted_task.hpp"

#include <chrono>
#include <optional>

namespace actmap::planning {

StripsTask read_task(const PddlSource& domain, const PddlSource& problem, double time_limit) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    pddl::LiftedTask lifted = pddl::parse_lifted_task(domain, problem);
    const auto t1 = clock::now();
    std::optional<clock::time_point> deadline;
    if (time_limit > 0.0)
        deadline = t0 + std::chrono::duration_cast<clock::duration>(
                            std::chrono::duration<double>(time_limit));
    StripsTask task = pddl::ground(lifted, deadline);
    const auto t2 = clock::now();
    task.set_times(std::chrono::duration<double>(t1 - t0).count(),
                   std::chrono::duration<double>(t2 - t1).count());
    return task;
}

} // namespace actmap::planning
