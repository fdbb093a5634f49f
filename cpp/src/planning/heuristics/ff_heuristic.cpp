#include "actmap/planning/heuristics/ff_heuristic.hpp"

#include <algorithm>

namespace actmap::planning {

FFHeuristic::FFHeuristic(const StripsTask& task) : task_(task), exploration_(task) {}

int FFHeuristic::compute(StateView state) {
    preferred_.clear();
    open_goals_.clear();
    for (int g : task_.goal())
        if (!state.has(g))
            open_goals_.push_back(g);
    if (open_goals_.empty())
        return 0;
    exploration_.explore(state, RelaxedCostKind::add, &open_goals_);
    for (int g : open_goals_)
        if (exploration_.cost(g) == RelaxedExploration::unreachable)
            return dead_end;
    plan_.clear();
    const int h =
        exploration_.relaxed_plan(open_goals_.data(), static_cast<int>(open_goals_.size()), &plan_);
    // Preferred: relaxed-plan operators whose preconditions all hold in the state.
    for (int op : plan_) {
        bool applicable = true;
        for (int p : task_.preconditions(op))
            if (!state.has(p)) {
                applicable = false;
                break;
            }
        if (applicable)
            preferred_.push_back(op);
    }
    std::sort(preferred_.begin(), preferred_.end());
    return h;
}

} // namespace actmap::planning
