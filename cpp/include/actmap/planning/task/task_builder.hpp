#pragma once
/// \file
/// Builds a StripsTask from integer facts and operators, without PDDL text (e.g. a coverage
/// task straight from a waypoint grid), and is what the PDDL grounder uses too.

#include "actmap/planning/task/strips_task.hpp"

#include <string>
#include <vector>

namespace actmap::planning {

/// Collects facts, initial state, goal and operators, checks them and builds a StripsTask.
class TaskBuilder {
  public:
    /// Adds a fact and returns its id (ids are consecutive from 0). Names must be unique.
    int add_fact(std::string name);
    /// Adds an operator and returns its id. Fact lists may be unsorted and hold duplicates;
    /// a fact that is both added and deleted is kept as an add effect only.
    int add_operator(std::string name, std::vector<int> pre, std::vector<int> add,
                     std::vector<int> del, std::vector<int> negative_pre = {});
    /// Sets the facts true in the initial state.
    void set_init(std::vector<int> facts);
    /// Sets the goal: facts that must be true, and facts that must be false.
    void set_goal(std::vector<int> facts, std::vector<int> negative_facts = {});
    /// Adds a note to the task's warnings().
    void add_warning(std::string warning);
    /// Number of facts added so far.
    int num_facts() const { return static_cast<int>(task_.fact_names_.size()); }
    /// Checks every fact id and name and returns the task; throws actmap::InputError (a
    /// std::invalid_argument) naming the offending operator or fact. The builder is left empty.
    StripsTask build();
    /// build() for a rewrite of `source` (a task derived from it fact by fact): the result
    /// also carries `source`'s warnings and parse and grounding times.
    StripsTask build_like(const StripsTask& source);

  private:
    StripsTask task_;
};

} // namespace actmap::planning
