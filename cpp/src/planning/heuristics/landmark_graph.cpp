#include "actmap/planning/heuristics/landmark_graph.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <unordered_map>

namespace actmap::planning {

namespace {

/// The predicate of a fact name "(pred args...)" (the first word for names without parens).
std::string predicate_of(const std::string& name) {
    std::size_t b = name.empty() || name[0] != '(' ? 0 : 1;
    std::size_t e = name.find_first_of(" )", b);
    return name.substr(b, e == std::string::npos ? std::string::npos : e - b);
}

constexpr std::size_t kMaxDisjunction = 4;

} // namespace

LandmarkGraph::LandmarkGraph(const StripsTask& task) {
    const int n = task.num_facts();
    std::vector<char> in_init(n, 0);
    for (int f : task.init())
        in_init[f] = 1;
    // Achievers of each fact (CSR).
    std::vector<int> ach_begin(n + 1, 0), ach;
    for (int op = 0; op < task.num_operators(); ++op)
        for (int f : task.add_effects(op))
            ++ach_begin[f + 1];
    for (int f = 0; f < n; ++f)
        ach_begin[f + 1] += ach_begin[f];
    ach.resize(ach_begin[n]);
    {
        std::vector<int> fill(ach_begin.begin(), ach_begin.end() - 1);
        for (int op = 0; op < task.num_operators(); ++op)
            for (int f : task.add_effects(op))
                ach[fill[f]++] = op;
    }
    std::vector<int> pred_id(n);
    {
        std::unordered_map<std::string, int> ids;
        for (int f = 0; f < n; ++f)
            pred_id[f] = ids.emplace(predicate_of(task.fact_name(f)), static_cast<int>(ids.size()))
                             .first->second;
    }

    std::map<std::vector<int>, int> known; // fact set -> landmark id
    auto add = [&](std::vector<int> set, bool goal) {
        std::sort(set.begin(), set.end());
        auto [it, inserted] = known.emplace(set, size());
        if (inserted) {
            facts_.insert(facts_.end(), set.begin(), set.end());
            facts_begin_.push_back(static_cast<int>(facts_.size()));
            is_goal_.push_back(goal);
            children_.emplace_back();
        } else if (goal) {
            is_goal_[it->second] = 1;
        }
        return std::pair<int, bool>{it->second, inserted};
    };
    auto order = [&](int before, int after) {
        auto& c = children_[before];
        if (before != after && std::find(c.begin(), c.end(), after) == c.end())
            c.push_back(after);
    };
    for (int g : task.goal())
        add({g}, true);

    std::vector<int> count(n, 0), touched, achievers;
    for (int lm = 0; lm < size(); ++lm) { // size() grows as landmarks are found
        bool initially_true = false;
        achievers.clear();
        for (int f : facts(lm)) {
            initially_true |= in_init[f] != 0;
            achievers.insert(achievers.end(), ach.begin() + ach_begin[f],
                             ach.begin() + ach_begin[f + 1]);
        }
        std::sort(achievers.begin(), achievers.end());
        achievers.erase(std::unique(achievers.begin(), achievers.end()), achievers.end());
        if (initially_true || achievers.empty())
            continue;
        // (1) shared preconditions: facts counted in every achiever.
        touched.clear();
        for (int op : achievers)
            for (int p : task.preconditions(op)) {
                if (count[p]++ == 0)
                    touched.push_back(p);
            }
        std::vector<int> shared;
        for (int p : touched)
            if (count[p] == static_cast<int>(achievers.size()))
                shared.push_back(p);
        for (int p : touched)
            count[p] = 0;
        std::vector<int> lm_facts(facts(lm).begin(), facts(lm).end());
        for (int p : shared) {
            if (std::find(lm_facts.begin(), lm_facts.end(), p) != lm_facts.end())
                continue;
            const int id = add({p}, false).first;
            order(id, lm);
        }
        // (2) disjunctions by predicate: every achiever needs one fact of the set.
        std::map<int, std::vector<int>> by_pred; // predicate -> facts
        std::map<int, int> achievers_with;       // predicate -> achievers having one
        for (int op : achievers) {
            std::vector<int> seen;
            for (int p : task.preconditions(op)) {
                if (std::find(shared.begin(), shared.end(), p) != shared.end())
                    continue;
                by_pred[pred_id[p]].push_back(p);
                if (std::find(seen.begin(), seen.end(), pred_id[p]) == seen.end()) {
                    seen.push_back(pred_id[p]);
                    ++achievers_with[pred_id[p]];
                }
            }
        }
        for (auto& [pred, set] : by_pred) {
            if (achievers_with[pred] != static_cast<int>(achievers.size()))
                continue;
            std::sort(set.begin(), set.end());
            set.erase(std::unique(set.begin(), set.end()), set.end());
            if (set.size() < 2 || set.size() > kMaxDisjunction)
                continue;
            bool overlaps_lm = false, holds_initially = false;
            for (int p : set) {
                overlaps_lm |= std::find(lm_facts.begin(), lm_facts.end(), p) != lm_facts.end();
                holds_initially |= in_init[p] != 0;
            }
            if (overlaps_lm || holds_initially)
                continue;
            const int id = add(set, false).first;
            order(id, lm);
        }
    }

    of_fact_begin_.assign(n + 1, 0);
    for (int f : facts_)
        ++of_fact_begin_[f + 1];
    for (int f = 0; f < n; ++f)
        of_fact_begin_[f + 1] += of_fact_begin_[f];
    of_fact_.resize(facts_.size());
    std::vector<int> fill(of_fact_begin_.begin(), of_fact_begin_.end() - 1);
    for (int lm = 0; lm < size(); ++lm)
        for (int f : facts(lm))
            of_fact_[fill[f]++] = lm;
}

} // namespace actmap::planning
