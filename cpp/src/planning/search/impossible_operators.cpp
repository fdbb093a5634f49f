#include "actmap/planning/search/impossible_operators.hpp"

#include "actmap/planning/task/task_builder.hpp"

#include <string>

namespace actmap::planning {

std::vector<int> impossible_operators(const StripsTask& task, const Mutexes& mutexes) {
    std::vector<int> out;
    if (!mutexes.computed() || mutexes.num_pairs() == 0)
        return out;
    for (int op = 0; op < task.num_operators(); ++op) {
        const IdRange pre = task.preconditions(op);
        if (pre.size() < 2) // most operators of a coverage task (a robot's position only)
            continue;
        bool conflict = false;
        for (const int* a = pre.begin(); a != pre.end() && !conflict; ++a)
            for (const int* b = a + 1; b != pre.end(); ++b)
                if (mutexes.are_mutex(*a, *b)) {
                    conflict = true;
                    break;
                }
        if (conflict)
            out.push_back(op);
    }
    return out;
}

StripsTask without_operators(const StripsTask& task, const std::vector<int>& drop,
                             std::vector<int>& kept) {
    TaskBuilder builder;
    for (int f = 0; f < task.num_facts(); ++f)
        builder.add_fact(task.fact_name(f));
    builder.set_init(task.init());
    builder.set_goal(task.goal(), task.negative_goal());
    kept.clear();
    std::size_t next = 0;
    for (int op = 0; op < task.num_operators(); ++op) {
        if (next < drop.size() && drop[next] == op) {
            ++next;
            continue;
        }
        const IdRange pre = task.preconditions(op), add = task.add_effects(op),
                      del = task.delete_effects(op), neg = task.negative_preconditions(op);
        builder.add_operator(task.operator_name(op), {pre.begin(), pre.end()},
                             {add.begin(), add.end()}, {del.begin(), del.end()},
                             {neg.begin(), neg.end()});
        kept.push_back(op);
    }
    return builder.build_like(task);
}

} // namespace actmap::planning
