#include "actmap/planning/task/task_builder.hpp"

#include "actmap/errors.hpp"

#include <algorithm>
#include <unordered_set>
#include <utility>

namespace actmap::planning {

namespace {

void sort_unique(std::vector<int>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

void check_ids(const std::vector<int>& v, int num_facts, const std::string& where) {
    for (int f : v)
        if (f < 0 || f >= num_facts)
            throw InputError(where + ": fact id " + std::to_string(f) + " out of range [0, " +
                             std::to_string(num_facts) + ")");
}

void append(std::vector<int>& flat, std::vector<int>& begin, const std::vector<int>& v) {
    flat.insert(flat.end(), v.begin(), v.end());
    begin.push_back(static_cast<int>(flat.size()));
}

} // namespace

int TaskBuilder::add_fact(std::string name) {
    task_.fact_names_.push_back(std::move(name));
    return static_cast<int>(task_.fact_names_.size()) - 1;
}

int TaskBuilder::add_operator(std::string name, std::vector<int> pre, std::vector<int> add,
                              std::vector<int> del, std::vector<int> negative_pre) {
    const std::string where = "operator '" + name + "'";
    const int n = num_facts();
    check_ids(pre, n, where + " precondition");
    check_ids(add, n, where + " add effect");
    check_ids(del, n, where + " delete effect");
    check_ids(negative_pre, n, where + " negative precondition");
    sort_unique(pre);
    sort_unique(add);
    sort_unique(del);
    sort_unique(negative_pre);
    // PDDL semantics: deletes apply before adds, so a fact in both lists ends true.
    std::vector<int> pure_del;
    std::set_difference(del.begin(), del.end(), add.begin(), add.end(),
                        std::back_inserter(pure_del));
    append(task_.pre_, task_.pre_begin_, pre);
    append(task_.neg_, task_.neg_begin_, negative_pre);
    append(task_.add_, task_.add_begin_, add);
    append(task_.del_, task_.del_begin_, pure_del);
    task_.operator_names_.push_back(std::move(name));
    return static_cast<int>(task_.operator_names_.size()) - 1;
}

void TaskBuilder::set_init(std::vector<int> facts) {
    sort_unique(facts);
    task_.init_ = std::move(facts);
}

void TaskBuilder::set_goal(std::vector<int> facts, std::vector<int> negative_facts) {
    sort_unique(facts);
    sort_unique(negative_facts);
    task_.goal_ = std::move(facts);
    task_.negative_goal_ = std::move(negative_facts);
}

void TaskBuilder::add_warning(std::string warning) {
    task_.warnings_.push_back(std::move(warning));
}

StripsTask TaskBuilder::build() {
    const int n = num_facts();
    check_ids(task_.init_, n, "initial state");
    check_ids(task_.goal_, n, "goal");
    check_ids(task_.negative_goal_, n, "negative goal");
    std::unordered_set<std::string> seen;
    seen.reserve(task_.fact_names_.size());
    for (const std::string& name : task_.fact_names_)
        if (!seen.insert(name).second)
            throw InputError("duplicate fact name '" + name + "'");
    task_.finalize();
    StripsTask out = std::move(task_);
    task_ = StripsTask();
    return out;
}

StripsTask TaskBuilder::build_like(const StripsTask& source) {
    for (const std::string& w : source.warnings())
        add_warning(w);
    StripsTask out = build();
    out.set_times(source.parse_time(), source.grounding_time());
    return out;
}

} // namespace actmap::planning
