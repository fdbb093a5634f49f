#pragma once
/// \file
/// Compiles negative preconditions and negative goals away, as Fast Downward's translator does
/// with its negated atoms: every fact f that some operator or the goal needs false gets a
/// complementary fact "(not f)", true exactly when f is false. An operator that deletes f adds
/// "(not f)", one that adds f deletes it, and a condition "f is false" becomes the positive
/// condition "(not f)".
///
/// Why: the delete relaxation must treat a negative precondition as always satisfiable (nothing
/// in a relaxed state is ever false), so FF, h^add and the landmarks are blind to it. With the
/// complement the relaxation has to *reach* "(not f)", through an operator that deletes f: on a
/// domain whose moves need a free cell, "(not (blocked c))", the heuristic sees what frees it,
/// and a state where nothing can is recognised as a dead end. IPC snake p02: 3.2 million
/// expansions without a plan in 20 s before, a few thousand after (Fast Downward lama-first:
/// 4,726).
///
/// The compiled task has the same operators, with the same ids, names and order, so a plan of
/// one is a plan of the other; it has no negative preconditions or goals left.

#include "actmap/planning/task/strips_task.hpp"

namespace actmap::planning {

/// True when `task` has negative preconditions or negative goals (compile them first).
bool has_negative_conditions(const StripsTask& task);

/// `task` with its negative preconditions and goals replaced by complementary facts (appended
/// after the task's facts, in fact order, named "(not NAME)"); the warnings and times carry
/// over. A task without negative conditions comes back as an equal copy.
StripsTask compile_negative_conditions(const StripsTask& task);

} // namespace actmap::planning
