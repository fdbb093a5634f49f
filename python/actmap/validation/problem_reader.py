"""The validator's problem reader: a ``(define (problem ...))`` text of a domain to a
:class:`.model.Problem`, and the same checks for a problem built as a model."""

from __future__ import annotations

from collections.abc import Callable

from .._errors import PddlError
from .form_reader import UNSUPPORTED_CONDITIONS, UNSUPPORTED_SECTIONS, FormReader
from .ground_checker import GroundChecker
from .init_stream import InitStream
from .model import Atom, AtomSet, Domain, Literal, Problem, TypeSpec
from .sexpr import Item, SList, read_sexprs, shown
from .sexpr_stream import read_sexpr_stream
from .source import Source, read_source
from .text_stream import source_name, text_pieces

__all__ = ["ProblemReader", "check_problem", "parse_problem"]


class ProblemReader(FormReader):
    def read(self, text: str, domain: Domain) -> Problem:
        """The problem in ``text``, read whole into memory."""
        return self.problem(read_sexprs(text, self.filename), domain, None)

    def stream(self, source: Source, domain: Domain) -> Problem:
        """The problem in ``source`` read piece by piece, its init facts checked and kept
        compactly as they go by (:mod:`.init_stream`); the same problem and the same errors
        as :meth:`read` on the whole text."""
        init = InitStream(domain, self.read_objects, self.read_item)
        root = read_sexpr_stream(text_pieces(source, "<problem>"), self.filename, init)
        if init.restart:  # an ':objects' section after ':init': read it all again
            return self.read(read_source(source, "<problem>")[0], domain)
        return self.problem(root, domain, init)

    def problem(self, root: SList, domain: Domain, streamed: InitStream | None) -> Problem:
        name, form = self.define(root, "problem")
        domain_name: str | None = None
        objects: dict[str, TypeSpec] = dict(domain.constants)
        own_objects: dict[str, TypeSpec] = {}
        init_section: SList | None = None
        goal_section: SList | None = None
        for keyword, section in self.sections(form):
            if keyword == ":domain":
                if len(section) != 2 or not isinstance(section[1], str):
                    raise self.error(section.line, "expected '(:domain NAME)'")
                domain_name = section[1]
                if domain_name != domain.name:
                    raise self.error(
                        section.line,
                        f"problem is for domain '{domain_name}', "
                        f"but the domain given is '{domain.name}'",
                    )
            elif keyword == ":objects":
                self.read_objects(section, own_objects, objects, domain)
            elif keyword == ":init":
                if init_section is not None:
                    raise self.error(section.line, "'(:init ...)' is given twice")
                init_section = section
            elif keyword == ":goal":
                if goal_section is not None:
                    raise self.error(section.line, "'(:goal ...)' is given twice")
                goal_section = section
            elif keyword in (":requirements", ":metric", ":length"):
                continue  # unit cost: the metric of :action-costs is ignored
            elif keyword in UNSUPPORTED_SECTIONS:
                raise self.unsupported(section.line, UNSUPPORTED_SECTIONS[keyword])
            else:
                raise self.error(section.line, f"unknown problem section '{shown(keyword)}'")
        if domain_name is None:
            raise self.error(form.line, "the problem has no '(:domain NAME)'")
        if goal_section is None:
            raise self.error(form.line, "the problem has no '(:goal ...)'")
        checker = GroundChecker(domain, objects)
        init: frozenset[Atom] | AtomSet = frozenset()
        if streamed is not None and init_section is streamed.section:
            init = streamed.init()
        elif init_section is not None:
            init = self.read_init(init_section, checker)
        goal: list[Literal] = []
        if len(goal_section) != 2:
            raise self.error(goal_section.line, "':goal' takes exactly one formula")
        self.goal(goal_section[1], goal_section.line_of(1), checker, goal)
        return Problem(name, domain_name, own_objects, init, tuple(goal))

    def read_objects(
        self,
        section: SList,
        own_objects: dict[str, TypeSpec],
        objects: dict[str, TypeSpec],
        domain: Domain,
    ) -> None:
        """Adds the objects of an ``(:objects ...)`` section to ``own_objects`` and ``objects``."""
        for obj, line, types, type_line in self.typed_list(section, 1):
            self.check_types(types, domain.types, type_line)
            if obj.startswith("?"):
                raise self.error(line, f"an object cannot be a variable: '{obj}'")
            # Refused like Fast Downward's translator does: which declaration would count is
            # a guess either way.
            if obj in own_objects or obj in domain.constants:
                raise self.error(
                    line, f"object '{shown(obj)}' is declared twice (in :constants or :objects)"
                )
            own_objects[obj] = types
            objects[obj] = types

    def read_init(self, section: SList, checker: GroundChecker) -> frozenset[Atom]:
        init: set[Atom] = set()
        for i in range(1, len(section)):
            self.read_item(section[i], section.line_of(i), checker, init.add)
        return frozenset(init)

    def read_item(
        self, item: Item, line: int, checker: GroundChecker, add: Callable[[Atom], None]
    ) -> None:
        """Judges one child of ``(:init ...)`` (starting on ``line``); a fact to keep goes to
        ``add``. Cost values and negative literals are checked, not kept."""
        if not isinstance(item, SList) or not item or not isinstance(item[0], str):
            raise self.error(line, "expected a ground atom '(PREDICATE OBJECT ...)'")
        head = item[0]
        if head == "=" and len(item) == 3 and isinstance(item[1], SList):
            fluent = item[1][0] if item[1] else None
            if fluent in checker.functions:
                return  # a cost value of :action-costs, ignored at unit cost
            raise self.unsupported(line, "numeric fluent initialisation '(= (f ...) v)'")
        if head == "not":
            # Closed world: a negative initial literal states nothing new, but it must still
            # be well formed.
            if len(item) != 2 or not isinstance(item[1], SList):
                raise self.error(line, "'not' takes exactly one atom")
            item = item[1]
            if not item or not isinstance(item[0], str):
                raise self.error(line, "expected a ground atom")
            message = checker.check(tuple(self.ground_args(item)))
            if message:
                raise self.error(line, message)
            return
        if head == "at" and len(item) == 3 and isinstance(item[2], SList):
            raise self.unsupported(line, "timed initial literal '(at TIME ...)'")
        atom = tuple(self.ground_args(item))
        message = checker.check(atom)
        if message:
            raise self.error(line, message)
        add(atom)

    def ground_args(self, item: SList) -> list[str]:
        for i in range(1, len(item)):
            if isinstance(item[i], SList):
                raise self.unsupported(item.line_of(i), "function term (object fluents)")
            if item[i].startswith("?"):  # type: ignore[union-attr]
                raise self.error(
                    item.line_of(i), f"a ground atom cannot hold a variable: '{item[i]}'"
                )
        return item  # type: ignore[return-value]

    def goal(self, item: Item, line: int, checker: GroundChecker, out: list[Literal]) -> None:
        parts = self.conjuncts(item, line, "a goal formula")
        for head, item in parts:
            positive = True
            if head == "not":
                if len(item) != 2 or not isinstance(item[1], SList) or not item[1]:
                    raise self.error(item.line, "'not' takes exactly one atom")
                item = item[1]
                inner = item[0]
                positive = False
                if not isinstance(inner, str):
                    raise self.error(item.line, "expected a predicate name")
                head = inner
                if head in ("and", "not") or head in UNSUPPORTED_CONDITIONS:
                    raise self.unsupported(
                        item.line, f"negation of a compound formula '(not ({head} ...))'"
                    )
            if head in UNSUPPORTED_CONDITIONS:
                raise self.unsupported(item.line, UNSUPPORTED_CONDITIONS[head])
            if head == "=" and any(isinstance(t, SList) for t in item[1:]):
                raise self.unsupported(item.line, "numeric condition '=' on function terms")
            atom = tuple(self.ground_args(item))
            message = checker.check(atom)
            if message:
                raise self.error(item.line, message)
            out.append(Literal(atom, positive))


def parse_problem(source: Source, domain: Domain) -> Problem:
    """Reads a problem of ``domain`` from a path or PDDL text.

    Every init and goal atom is checked against the domain (known predicate, arity, declared
    objects of fitting types), so a problem that parses is one the validator can judge.

    Raises:
        PddlError: ``file:line: ...`` for malformed input or a construct outside the fragment.
        InputError: the path cannot be read.
    """
    return ProblemReader(source_name(source, "<problem>")).stream(source, domain)


def check_problem(domain: Domain, problem: Problem) -> None:
    """Checks a problem built as a model (no text) the way :func:`parse_problem` checks text.

    Raises:
        PddlError: ``<problem model>: ...`` naming the bad atom and what is wrong with it.
    """
    if problem.domain_name != domain.name:
        raise PddlError(
            f"<problem model>: problem is for domain '{problem.domain_name}', "
            f"but the domain given is '{domain.name}'"
        )
    objects = dict(domain.constants)
    objects.update(problem.objects)
    for obj, types in objects.items():
        for t in types:
            if t not in domain.types:
                raise PddlError(f"<problem model>: object '{obj}': unknown type '{t}'")
    checker = GroundChecker(domain, objects)
    if isinstance(problem.init, AtomSet):
        message = problem.init.check(lambda atom: checker.check(atom) if atom else "empty atom")
        if message:
            raise PddlError(f"<problem model>: init {message}")
    init = () if isinstance(problem.init, AtomSet) else problem.init
    for where, atoms in (("init", init), ("goal", [g.atom for g in problem.goal])):
        for atom in atoms:
            message = checker.check(atom) if atom else "empty atom"
            if message:
                raise PddlError(f"<problem model>: {where} atom {atom!r}: {message}")
