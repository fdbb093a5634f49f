#pragma once
/// \file
/// The PDDL front end: parse a domain and a problem, ground them, return a StripsTask.
///
/// Supported subset: STRIPS with :typing (type hierarchies, `either`), :negative-preconditions,
/// :equality, constants, conjunctive goals with negative literals. :action-costs is read and
/// ignored (unit cost; the task's warnings() say so). Everything else (`when`, `forall`,
/// `exists`, `or`, `imply`, numeric fluents, `:derived`, durative actions, ...) and malformed
/// input throw actmap::PddlError with a "file:line:col: message" text.
///
/// Grounding is a relaxed-reachability fixpoint (only actions whose preconditions can become
/// true when deletes are ignored); static facts are folded away. Output order is deterministic.

#include "actmap/errors.hpp"
#include "actmap/planning/pddl/pddl_source.hpp"
#include "actmap/planning/task/strips_task.hpp"

namespace actmap::planning {

/// Thrown by read_task when grounding passes its time limit (the task is then not built).
class GroundingTimeout : public actmap::PlanningError {
  public:
    using actmap::PlanningError::PlanningError;
};

/// Parses and grounds a PDDL domain and problem; times are recorded in the task. With a
/// positive `time_limit` (seconds, parsing included), grounding checks the clock as it goes
/// and throws GroundingTimeout once the limit has passed.
StripsTask read_task(const PddlSource& domain, const PddlSource& problem, double time_limit = 0.0);

} // namespace actmap::planning
