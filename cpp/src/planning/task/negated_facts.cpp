#include "actmap/planning/task/negated_facts.hpp"

#include "actmap/planning/task/task_builder.hpp"

#include <string>
#include <utility>
#include <vector>

namespace actmap::planning {

bool has_negative_conditions(const StripsTask& task) {
    return task.has_negative_preconditions() || !task.negative_goal().empty();
}

StripsTask compile_negative_conditions(const StripsTask& task) {
    const int n = task.num_facts();
    // complement[f]: the id of "(not f)", or -1 for facts no condition needs false (most of
    // them: only those get a complement, so the task grows by what it uses).
    std::vector<int> complement(n, -1);
    int next = n;
    auto need = [&](int f) {
        if (complement[f] < 0)
            complement[f] = next++;
    };
    for (int op = 0; op < task.num_operators(); ++op)
        for (int f : task.negative_preconditions(op))
            need(f);
    for (int f : task.negative_goal())
        need(f);
    // Ids were given in first-use order; name them in that order too.
    std::vector<int> of_complement(next - n, -1);
    for (int f = 0; f < n; ++f)
        if (complement[f] >= 0)
            of_complement[complement[f] - n] = f;

    TaskBuilder builder;
    for (int f = 0; f < n; ++f)
        builder.add_fact(task.fact_name(f));
    for (int f : of_complement) {
        // A built task may name its facts anything, "(not (p))" included: keep names unique.
        std::string name = "(not " + task.fact_name(f) + ")";
        while (task.fact_index(name) >= 0)
            name += "'";
        builder.add_fact(std::move(name));
    }

    std::vector<char> in_init(n, 0);
    for (int f : task.init())
        in_init[f] = 1;
    std::vector<int> init = task.init();
    for (int f = 0; f < n; ++f)
        if (complement[f] >= 0 && !in_init[f])
            init.push_back(complement[f]);
    builder.set_init(std::move(init));

    std::vector<int> pre, add, del;
    for (int op = 0; op < task.num_operators(); ++op) {
        pre.assign(task.preconditions(op).begin(), task.preconditions(op).end());
        for (int f : task.negative_preconditions(op))
            pre.push_back(complement[f]);
        add.assign(task.add_effects(op).begin(), task.add_effects(op).end());
        del.assign(task.delete_effects(op).begin(), task.delete_effects(op).end());
        // Adds and deletes never overlap (a fact both added and deleted is an add), so the
        // complement stays exact: f true <=> "(not f)" false, in every reachable state.
        for (int f : task.delete_effects(op))
            if (complement[f] >= 0)
                add.push_back(complement[f]);
        for (int f : task.add_effects(op))
            if (complement[f] >= 0)
                del.push_back(complement[f]);
        builder.add_operator(task.operator_name(op), pre, add, del);
    }
    std::vector<int> goal = task.goal();
    for (int f : task.negative_goal())
        goal.push_back(complement[f]);
    builder.set_goal(std::move(goal));
    return builder.build_like(task);
}

} // namespace actmap::planning
