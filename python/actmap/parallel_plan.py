"""Parallelisation (MAPM line 5): a total-order plan becomes a schedule of parallel steps.

Two passes in one, as the paper describes after Veloso et al. (its [7]):

1. **Partial order.** Action ``i`` is ordered after the achiever of each precondition it uses (the
   last earlier action adding it) and after every earlier action it interferes with: one that
   deletes what ``i`` needs, or needs what ``i`` deletes. Effect clashes (one adds what the
   other deletes) are ordered too, so that every linearisation of a step reaches the same state.
   Negative preconditions are read symmetrically (their achiever deletes the atom, their threat
   adds it).
2. **Earliest steps.** Each action goes to the first step after all its predecessors'
   (``step[i] = 1 + max(step[j] for j before i)``, 0 without predecessors). Makespan = number of
   steps. A robot standing still can so actuate several waypoints in one step, as in the
   authors' plans.

Orderings are never materialised as a graph: per atom the latest step of its adders, deleters
and readers is enough, since ``i`` only needs to exceed each predecessor's step. This keeps the
pass linear in the plan's size.
"""

from __future__ import annotations

from collections.abc import Hashable, Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ._errors import InputError

if TYPE_CHECKING:
    from .validation import Domain
    from .validation.plan import PlanLike

__all__ = ["GroundEffects", "ParallelPlan", "parallelise", "plan_effects"]

Atom = Hashable


@dataclass(frozen=True)
class GroundEffects:
    """What one ground action needs and changes: positive and negative preconditions, adds and
    deletes, as collections of hashable atoms (e.g. ``("at", "robot1", "wp_0_0")``)."""

    pre: frozenset
    add: frozenset
    delete: frozenset
    pre_neg: frozenset = frozenset()


@dataclass(frozen=True)
class ParallelPlan:
    """``step_of[i]`` is the step (from 0) of action ``i`` of the total-order plan."""

    step_of: tuple[int, ...]

    @property
    def makespan(self) -> int:
        """Number of steps (0 for an empty plan)."""
        return max(self.step_of) + 1 if self.step_of else 0

    def steps(self) -> list[list[int]]:
        """Action indices per step, each step in plan order."""
        out: list[list[int]] = [[] for _ in range(self.makespan)]
        for i, s in enumerate(self.step_of):
            out[s].append(i)
        return out

    def lines(self, actions: Sequence[object]) -> list[str]:
        """``step: (action ...)`` lines in step order (stable within a step)."""
        order = sorted(range(len(self.step_of)), key=lambda i: (self.step_of[i], i))
        return [f"{self.step_of[i]}: {actions[i]}" for i in order]


def parallelise(plan: Iterable[GroundEffects]) -> ParallelPlan:
    """Earliest-step schedule of ``plan`` under the orderings of the module docstring."""
    last_add: dict[Atom, int] = {}  # step of the latest adder (the current achiever)
    max_add: dict[Atom, int] = {}
    max_del: dict[Atom, int] = {}
    max_read: dict[Atom, int] = {}  # readers of the atom (positive preconditions)
    max_read_neg: dict[Atom, int] = {}  # readers of its negation
    step_of: list[int] = []
    for act in plan:
        earliest = 0
        for p in act.pre:
            earliest = max(earliest, last_add.get(p, -1) + 1, max_del.get(p, -1) + 1)
        for p in act.pre_neg:
            earliest = max(earliest, max_del.get(p, -1) + 1, max_add.get(p, -1) + 1)
        for p in act.delete:
            earliest = max(earliest, max_read.get(p, -1) + 1, max_add.get(p, -1) + 1)
        for p in act.add:
            earliest = max(earliest, max_del.get(p, -1) + 1, max_read_neg.get(p, -1) + 1)
        step_of.append(earliest)
        for p in act.pre:
            if max_read.get(p, -1) < earliest:
                max_read[p] = earliest
        for p in act.pre_neg:
            if max_read_neg.get(p, -1) < earliest:
                max_read_neg[p] = earliest
        for p in act.delete:
            if max_del.get(p, -1) < earliest:
                max_del[p] = earliest
        for p in act.add:
            last_add[p] = earliest
            if max_add.get(p, -1) < earliest:
                max_add[p] = earliest
    return ParallelPlan(tuple(step_of))


def plan_effects(domain: Domain, plan: PlanLike) -> list[GroundEffects]:
    """Grounds each step of ``plan`` on ``domain`` (the validator's model) into its effects.

    Only the action schemas are needed: a step's atoms are the schema's with parameters replaced
    by the step's arguments (domain constants stand for themselves). Run it on a validated plan;
    an unknown action or a wrong arity raises InputError.
    """
    from .validation import as_plan_steps

    cache: dict[str, tuple] = {}
    out: list[GroundEffects] = []
    for step in as_plan_steps(plan):
        schema = cache.get(step.name)
        if schema is None:
            action = domain.actions.get(step.name)
            if action is None:
                raise InputError(f"plan_effects: unknown action '{step.name}'")
            slots = {p.name: k for k, p in enumerate(action.parameters)}

            def compile_atoms(atoms: tuple, slots: dict = slots) -> tuple:
                return tuple((a[0], tuple(slots.get(t, t) for t in a[1:])) for a in atoms)

            schema = (len(action.parameters), compile_atoms(action.positive_preconditions),
                      compile_atoms(action.negative_preconditions),
                      compile_atoms(action.add_effects), compile_atoms(action.delete_effects))
            cache[step.name] = schema
        arity, pos, neg, add, delete = schema
        args = step.args
        if len(args) != arity:
            raise InputError(f"plan_effects: {step}: action '{step.name}' takes {arity} "
                             f"arguments, got {len(args)}")

        def ground(atoms: tuple, args: Sequence[str] = args) -> frozenset:
            return frozenset(
                (name, *(args[t] if isinstance(t, int) else t for t in terms))
                for name, terms in atoms
            )

        out.append(GroundEffects(ground(pos), ground(add), ground(delete), ground(neg)))
    return out
