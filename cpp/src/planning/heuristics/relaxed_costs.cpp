#include "actmap/planning/heuristics/relaxed_costs.hpp"

#include "actmap/errors.hpp"

namespace actmap::planning {

namespace {
void check(const StripsTask& task, const std::vector<int>& facts) {
    for (int f : facts)
        if (f < 0 || f >= task.num_facts())
            throw InputError("relaxed costs: fact id " + std::to_string(f) + " out of range [0, " +
                             std::to_string(task.num_facts()) + ")");
}
} // namespace

std::vector<int> relaxed_plan_costs(const StripsTask& task, const std::vector<int>& facts) {
    check(task, facts);
    RelaxedExploration exploration(task);
    exploration.explore(task.init(), RelaxedCostKind::add, &facts);
    std::vector<int> out;
    out.reserve(facts.size());
    for (int f : facts)
        out.push_back(exploration.cost(f) == RelaxedExploration::unreachable
                          ? -1
                          : exploration.relaxed_plan(&f, 1, nullptr));
    return out;
}

std::vector<int> relaxed_costs(const StripsTask& task, RelaxedCostKind kind,
                               const std::vector<int>& facts) {
    check(task, facts);
    RelaxedExploration exploration(task);
    exploration.explore(task.init(), kind, &facts);
    std::vector<int> out;
    out.reserve(facts.size());
    for (int f : facts)
        out.push_back(exploration.cost(f));
    return out;
}

} // namespace actmap::planning
