"""The independent plan validator of actmap (pure Python, no code shared with the C++ planner).

It judges every plan the native planner produces: its own PDDL reader (STRIPS, typing, negative
preconditions, equality), its own task model, and a sequential executor that names the first
failing step and why. VAL agrees with it on the test suite (tests/python/test_validation*.py).

    >>> from actmap.validation import validate
    >>> result = validate("domain.pddl", "problem.pddl", "plan.txt")  # doctest: +SKIP
    >>> result.valid, result.failed_step, result.reason  # doctest: +SKIP
"""

from __future__ import annotations

from .model import Action, Atom, Domain, Literal, Parameter, Predicate, Problem, format_atom
from .pddl_reader import check_problem, parse_domain, parse_problem
from .plan import PlanStep, as_plan_steps, format_plan, parse_plan, write_plan
from .sexpr import read_sexprs
from .validator import ValidationResult, validate

__all__ = [
    "validate",
    "ValidationResult",
    "Domain",
    "Problem",
    "Action",
    "Predicate",
    "Parameter",
    "Literal",
    "Atom",
    "format_atom",
    "parse_domain",
    "parse_problem",
    "check_problem",
    "read_sexprs",
    "PlanStep",
    "parse_plan",
    "as_plan_steps",
    "format_plan",
    "write_plan",
]
