#pragma once
// The parsed (lifted) PDDL task: schemas over typed parameters, objects, initial atoms, goal.
// Internal to the PDDL front end; the grounder turns it into a StripsTask.

#include "actmap/planning/pddl/pddl_source.hpp"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace actmap::planning::pddl {

/// A parameter (is_var) or an object id.
struct Term {
    int index = 0;
    bool is_var = false;
};

/// A predicate applied to terms.
struct Atom {
    int predicate = 0;
    std::vector<Term> args;
};

/// An action parameter: its name and the types it may take (more than one with `either`).
struct Parameter {
    std::string name;
    std::vector<int> types;
};

/// A STRIPS action schema with negative preconditions and (in)equality constraints.
struct Schema {
    std::string name;
    std::vector<Parameter> params;
    std::vector<Atom> pre, neg_pre, add, del;
    std::vector<std::pair<Term, Term>> eq, neq;
};

/// A declared predicate.
struct Predicate {
    std::string name;
    int arity = 0;
};

/// A parsed domain plus problem, ready for grounding.
struct LiftedTask {
    std::vector<std::string> type_names; // type 0 is "object"
    std::vector<int> type_parent;        // -1 for "object"
    std::vector<std::string> object_names;
    std::vector<std::vector<int>> object_types;
    std::vector<Predicate> predicates;
    std::vector<Schema> schemas;
    std::vector<Atom> init;                // ground (objects only)
    std::vector<Atom> goal, negative_goal; // ground
    bool goal_impossible = false;          // a false ground (in)equality in the goal
    std::vector<std::string> warnings;
};

/// Parses the domain and problem texts; throws PddlError "file:line:col: ..." on bad input.
/// `poll` (optional) is called often while reading and between the parts: it throws to stop
/// (read_task's deadline and stop flag).
LiftedTask parse_lifted_task(const PddlSource& domain, const PddlSource& problem,
                             const std::function<void()>& poll = {});

} // namespace actmap::planning::pddl
