#include "actmap/planning/heuristics/goal_count_heuristic.hpp"

namespace actmap::planning {

int GoalCountHeuristic::compute(StateView state) {
    int h = 0;
    for (int g : task_.goal())
        h += !state.has(g);
    for (int g : task_.negative_goal())
        h += state.has(g);
    return h;
}

} // namespace actmap::planning
