"""An independent plan checker for STRIPS PDDL (typing, negative preconditions, equality).

It has its own s-expression reader and simulates a plan action by action from the PDDL
semantics, so it shares no code with the C++ parser or grounder it is used to check.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Union

SExpr = Union[str, list["SExpr"]]


def read_sexpr(text: str) -> SExpr:
    """Reads the single top-level list of a PDDL text (lower-cased, comments removed)."""
    tokens: list[str] = []
    for line in text.lower().splitlines():
        line = line.split(";", 1)[0]
        tokens.extend(line.replace("(", " ( ").replace(")", " ) ").replace("?", " ?").split())
    stack: list[list[SExpr]] = [[]]
    for tok in tokens:
        if tok == "(":
            stack.append([])
        elif tok == ")":
            done = stack.pop()
            stack[-1].append(done)
        else:
            stack[-1].append(tok)
    assert len(stack) == 1 and len(stack[0]) == 1, "unbalanced PDDL"
    return stack[0][0]


def _typed(items: list[SExpr]) -> list[tuple[str, list[str]]]:
    out: list[tuple[str, list[str]]] = []
    pending: list[str] = []
    i = 0
    while i < len(items):
        item = items[i]
        if item == "-":
            t = items[i + 1]
            types = [str(x) for x in t[1:]] if isinstance(t, list) else [str(t)]
            out.extend((name, types) for name in pending)
            pending = []
            i += 2
            continue
        pending.append(str(item))
        i += 1
    out.extend((name, ["object"]) for name in pending)
    return out


@dataclass
class _Action:
    params: list[tuple[str, list[str]]]
    pre: SExpr
    eff: SExpr


@dataclass
class PlanChecker:
    """Simulates plans of one domain/problem pair."""

    parents: dict[str, str] = field(default_factory=dict)
    object_types: dict[str, set[str]] = field(default_factory=dict)
    actions: dict[str, _Action] = field(default_factory=dict)
    init: set[tuple[str, ...]] = field(default_factory=set)
    goal: SExpr = field(default_factory=list)

    @classmethod
    def from_files(cls, domain: Path, problem: Path) -> PlanChecker:
        """Reads a domain and a problem file."""
        checker = cls()
        dom = read_sexpr(domain.read_text())
        prob = read_sexpr(problem.read_text())
        assert isinstance(dom, list) and isinstance(prob, list)
        for sec in dom[2:]:
            assert isinstance(sec, list)
            if sec[0] == ":types":
                for name, types in _typed(sec[1:]):
                    checker.parents[name] = types[0]
            elif sec[0] == ":constants":
                checker._objects(sec[1:])
            elif sec[0] == ":action":
                keys = {str(sec[i]): sec[i + 1] for i in range(2, len(sec) - 1, 2)}
                params = keys.get(":parameters", [])
                assert isinstance(params, list)
                checker.actions[str(sec[1])] = _Action(
                    _typed(params), keys.get(":precondition", []), keys.get(":effect", [])
                )
        for sec in prob[2:]:
            assert isinstance(sec, list)
            if sec[0] == ":objects":
                checker._objects(sec[1:])
            elif sec[0] == ":init":
                for atom in sec[1:]:
                    if isinstance(atom, list) and atom[0] != "=":
                        checker.init.add(tuple(str(x) for x in atom))
            elif sec[0] == ":goal":
                checker.goal = sec[1]
        return checker

    def _objects(self, items: list[SExpr]) -> None:
        for name, types in _typed(items):
            self.object_types.setdefault(name, set()).update(types)

    def _is_a(self, obj: str, types: list[str]) -> bool:
        for t in self.object_types.get(obj, set()):
            while True:
                if t in types or "object" in types:
                    return True
                if t not in self.parents or self.parents[t] == t:
                    break
                t = self.parents[t]
        return False

    def _holds(self, f: SExpr, state: set[tuple[str, ...]], bind: dict[str, str]) -> bool:
        if not isinstance(f, list) or not f:
            return True
        head = f[0]
        if head == "and":
            return all(self._holds(g, state, bind) for g in f[1:])
        if head == "not":
            return not self._holds(f[1], state, bind)
        args = tuple(bind.get(str(x), str(x)) for x in f[1:])
        if head == "=":
            return args[0] == args[1]
        return (str(head), *args) in state

    def _apply(self, f: SExpr, bind: dict[str, str], adds: set, dels: set) -> None:
        if not isinstance(f, list) or not f:
            return
        if f[0] == "and":
            for g in f[1:]:
                self._apply(g, bind, adds, dels)
        elif f[0] == "not":
            inner = f[1]
            assert isinstance(inner, list)
            dels.add((str(inner[0]), *(bind.get(str(x), str(x)) for x in inner[1:])))
        elif f[0] in ("increase", "decrease"):
            pass  # action costs: unit cost here
        else:
            adds.add((str(f[0]), *(bind.get(str(x), str(x)) for x in f[1:])))

    def check(self, plan: list[str]) -> str | None:
        """Simulates `plan` (lines "(name args...)"); returns None if valid, else the reason."""
        state = set(self.init)
        for step, line in enumerate(plan):
            tokens = line.strip().strip("()").lower().split()
            name, args = tokens[0], tokens[1:]
            action = self.actions.get(name)
            if action is None:
                return f"step {step}: unknown action {name}"
            if len(args) != len(action.params):
                return f"step {step}: wrong number of arguments in {line}"
            bind = {}
            for (param, types), arg in zip(action.params, args):
                if not self._is_a(arg, types):
                    return f"step {step}: {arg} is not of type {types} in {line}"
                bind[param] = arg
            if not self._holds(action.pre, state, bind):
                return f"step {step}: precondition of {line} does not hold"
            adds: set[tuple[str, ...]] = set()
            dels: set[tuple[str, ...]] = set()
            self._apply(action.eff, bind, adds, dels)
            state = (state - dels) | adds
        if not self._holds(self.goal, state, {}):
            return "the goal does not hold at the end of the plan"
        return None
