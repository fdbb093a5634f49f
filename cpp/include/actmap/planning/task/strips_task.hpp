#pragma once
/// \file
/// The grounded planning task: the only thing heuristics and searches see.
///
/// Concepts (after Fast Downward's task_proxy.h):
/// - A *fact* is a ground atom, an integer in [0, num_facts()). A *state* is the set of facts
///   that are true in it; every other fact is false (closed world). States are packed as bit
///   sets (`PackedState`, see state_bits.hpp).
/// - An *operator* is a ground action with positive preconditions, negative preconditions
///   (facts that must be false), add effects and delete effects, each a sorted list of facts.
///   All operators cost 1 (unit cost; PDDL action costs are read and ignored, see warnings()).
///   Applying an operator deletes first, then adds, so a fact both added and deleted ends true.
/// - The *goal* is a set of facts that must be true and a set that must be false.
/// Lists are stored CSR-style: one flat vector of facts and one vector of offsets per kind, so
/// hot loops walk contiguous memory. A task is immutable once built (see TaskBuilder) and knows
/// nothing about search.

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace actmap::planning {

/// A read-only view of a contiguous run of facts (or operators): [begin, end).
struct IdRange {
    const int* begin_ = nullptr; ///< first element
    const int* end_ = nullptr;   ///< one past the last element
    /// First element.
    const int* begin() const { return begin_; }
    /// One past the last element.
    const int* end() const { return end_; }
    /// Number of elements.
    int size() const { return static_cast<int>(end_ - begin_); }
    /// True when empty.
    bool empty() const { return begin_ == end_; }
    /// The i-th element.
    int operator[](int i) const { return begin_[i]; }
};

/// A grounded STRIPS task with negative preconditions: integer facts and unit-cost operators.
class StripsTask {
  public:
    /// Number of facts.
    int num_facts() const { return static_cast<int>(fact_names_.size()); }
    /// Number of operators.
    int num_operators() const { return static_cast<int>(operator_names_.size()); }
    /// Name of a fact, e.g. "(at r1 wp_0_0)" for a task read from PDDL.
    const std::string& fact_name(int fact) const { return fact_names_.at(fact); }
    /// Name of an operator, e.g. "(navigate r1 wp_0_0 wp_0_1)" for a task read from PDDL.
    const std::string& operator_name(int op) const { return operator_names_.at(op); }
    /// All fact names, indexed by fact.
    const std::vector<std::string>& fact_names() const { return fact_names_; }
    /// All operator names, indexed by operator.
    const std::vector<std::string>& operator_names() const { return operator_names_; }
    /// The fact with this exact name, or -1.
    int fact_index(std::string_view name) const;

    /// Facts true in the initial state (sorted, no duplicates).
    const std::vector<int>& init() const { return init_; }
    /// Facts that must be true in a goal state (sorted).
    const std::vector<int>& goal() const { return goal_; }
    /// Facts that must be false in a goal state (sorted).
    const std::vector<int>& negative_goal() const { return negative_goal_; }

    /// Positive preconditions of an operator.
    IdRange preconditions(int op) const { return range(pre_, pre_begin_, op); }
    /// Negative preconditions (facts that must be false) of an operator.
    IdRange negative_preconditions(int op) const { return range(neg_, neg_begin_, op); }
    /// Add effects of an operator.
    IdRange add_effects(int op) const { return range(add_, add_begin_, op); }
    /// Delete effects of an operator (never overlapping its add effects).
    IdRange delete_effects(int op) const { return range(del_, del_begin_, op); }
    /// Operators that have `fact` as a positive precondition.
    IdRange operators_with_precondition(int fact) const {
        return range(pre_of_, pre_of_begin_, fact);
    }
    /// True when some operator has a negative precondition.
    bool has_negative_preconditions() const { return !neg_.empty(); }

    /// Notes about input that was read but not used (e.g. "action costs ignored").
    const std::vector<std::string>& warnings() const { return warnings_; }
    /// Seconds spent parsing PDDL text into this task (0 for built tasks).
    double parse_time() const { return parse_time_; }
    /// Seconds spent grounding (0 for built tasks).
    double grounding_time() const { return grounding_time_; }

  private:
    friend class TaskBuilder;
    static IdRange range(const std::vector<int>& v, const std::vector<int>& b, int i) {
        return IdRange{v.data() + b[i], v.data() + b[i + 1]};
    }
    void finalize(); // builds the name index and the precondition -> operator lists

    std::vector<std::string> fact_names_;
    std::vector<std::string> operator_names_;
    std::unordered_map<std::string, int> fact_index_;
    std::vector<int> init_, goal_, negative_goal_;
    std::vector<int> pre_begin_{0}, pre_;
    std::vector<int> neg_begin_{0}, neg_;
    std::vector<int> add_begin_{0}, add_;
    std::vector<int> del_begin_{0}, del_;
    std::vector<int> pre_of_begin_, pre_of_;
    std::vector<std::string> warnings_;
    double parse_time_ = 0.0;
    double grounding_time_ = 0.0;

  public:
    /// Records the time spent producing this task (set by the PDDL reader).
    void set_times(double parse_time, double grounding_time) {
        parse_time_ = parse_time;
        grounding_time_ = grounding_time;
    }
};

} // namespace actmap::planning
