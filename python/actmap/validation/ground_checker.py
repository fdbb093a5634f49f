"""Ground atoms checked against a domain and an object table (known predicate, arity, declared
objects of fitting types): the one rule for a problem read from text and one built as a model."""

from __future__ import annotations

from .form_reader import type_text
from .model import ROOT_TYPE, Atom, Domain, TypeSpec, type_closure

__all__ = ["GroundChecker"]


class GroundChecker:
    """Checks ground atoms against a domain and an object table; shared by the problem reader
    and :func:`check_problem` (models built without text), so both enforce the same rules.

    ``check`` returns an error message or ``None``; callers add the location.
    """

    def __init__(self, domain: Domain, objects: dict[str, TypeSpec]) -> None:
        self.predicates = domain.predicates
        self.functions = domain.functions
        self.objects = objects
        closure = type_closure(domain.types)
        # Per object, every type it belongs to: one set lookup per argument afterwards.
        cache: dict[TypeSpec, frozenset[str]] = {}
        self.ancestors: dict[str, frozenset[str]] = {}
        for name, types in objects.items():
            anc = cache.get(types)
            if anc is None:
                anc = frozenset().union(*(closure.get(t, frozenset((t,))) for t in types))
                cache[types] = anc
            self.ancestors[name] = anc

    def check(self, atom: Atom) -> str | None:
        name = atom[0]
        if name == "=":
            if len(atom) != 3:
                return f"wrong arity: '=' takes 2 arguments, got {len(atom) - 1}"
            for obj in atom[1:]:
                if obj not in self.objects:
                    return f"undeclared object '{obj}'"
            return None
        predicate = self.predicates.get(name)
        if predicate is None:
            return f"unknown predicate '{name}'"
        params = predicate.parameters
        if len(atom) - 1 != len(params):
            return (
                f"wrong arity: predicate '{name}' takes {len(params)} arguments, "
                f"got {len(atom) - 1}"
            )
        for obj, param in zip(atom[1:], params):
            anc = self.ancestors.get(obj)
            if anc is None:
                return f"undeclared object '{obj}'"
            want = param.types
            if ROOT_TYPE not in want and anc.isdisjoint(want):
                return (
                    f"type mismatch: '{obj}' is of type {type_text(self.objects[obj])}, "
                    f"but {param.name} of '{name}' wants {type_text(want)}"
                )
        return None
