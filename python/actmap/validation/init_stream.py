"""A problem's ``(:init ...)`` read as it streams by: each fact checked, then kept compactly.

:class:`InitStream` is the :class:`.sexpr_stream.StreamHooks` and :class:`.sexpr_stream.InitSink`
of the problem reader. When the ``:objects`` section closes it reads the objects (the same
reading the problem reader does afterwards); when ``(:init`` opens it numbers the objects and
builds, per predicate and argument, the table of the objects whose type fits
(:class:`.ground_checker.GroundChecker`'s rule), so that a flat fact ``(p a b)`` is checked and
packed by two dictionary look-ups (the fast path). Anything else, and any fact the fast path
does not accept, is read as a list and judged by the problem reader's own rule for one init
item, which gives exactly the message and line the in-memory reader gives.

Errors keep the in-memory reader's order: the problem reader checks every section before the
init facts, so the first bad fact is kept (:attr:`InitStream.error`) and raised only after the
sections have passed; a bad ``:objects`` section makes the facts unread (its own error comes
first). An ``:objects`` section after ``(:init`` (allowed, rare) would have checked the facts
against too few objects: :attr:`InitStream.restart` asks the reader to read the text again in
memory.
"""

from __future__ import annotations

import re
from array import array
from collections.abc import Callable

import numpy as np

from .._errors import PddlError
from .atom_store import AtomStore, CompactAtoms
from .fact_vectors import FactVectors
from .ground_checker import GroundChecker
from .model import ROOT_TYPE, Atom, Domain, TypeSpec
from .sexpr import Item, SList, read_sexprs
from .sexpr_stream import FLAT_RUN, InitSink

__all__ = ["InitStream"]

# One flat list of a run (see sexpr_stream.FLAT_RUN), its inside as group 1.
_FLAT = re.compile(r"\s*\(([^();?]*)\)")
# What may follow a run cut by the end of a probe: the start of one more flat list.
_PARTIAL = re.compile(r"\s*(?:\([^();?]*)?")
_PROBE = 4096  # a run that ends within this many characters is taken fact by fact

ReadObjects = Callable[[SList, dict[str, TypeSpec], dict[str, TypeSpec], Domain], None]
ReadItem = Callable[[Item, int, GroundChecker, Callable[[Atom], None]], None]
_Adder = Callable[[list[str]], bool]


class InitStream:
    """Hooks of :func:`.sexpr_stream.read_sexpr_stream` for one problem of ``domain``.

    ``read_objects(section, own, objects, domain)`` adds an ``:objects`` section's objects to both
    tables (raising PddlError as the reader does); ``read_item(item, line, checker, add)``
    judges one init child and calls ``add`` for a fact to keep.
    """

    def __init__(self, domain: Domain, read_objects: ReadObjects, read_item: ReadItem) -> None:
        self.domain = domain
        self.read_objects = read_objects
        self.read_item = read_item
        self.own: dict[str, TypeSpec] = {}
        self.objects: dict[str, TypeSpec] = dict(domain.constants)
        self.objects_failed = False
        self.section: SList | None = None
        self.error: PddlError | None = None
        self.restart = False
        self.checker: GroundChecker | None = None
        self.store: AtomStore | None = None
        self.adders: dict[str, _Adder] = {}
        self.vectors: FactVectors | None = None
        self.void = False

    # ---- hooks --------------------------------------------------------------------------

    def section_closed(self, section: SList) -> None:
        if not section or section[0] != ":objects" or self.objects_failed:
            return
        if self.section is not None:
            self.restart, self.void = True, True
            return
        try:
            self.read_objects(section, self.own, self.objects, self.domain)
        except PddlError:
            self.objects_failed = True  # the reader raises it again, before any init fact

    def init_opened(self, form: SList, section: SList) -> InitSink:
        self.section = section
        self.void = self.objects_failed
        if not self.void:
            self.checker = GroundChecker(self.domain, self.objects)
            arities = {name: p.arity for name, p in self.domain.predicates.items()}
            arities["="] = 2
            self.store = AtomStore(list(self.objects), arities)
            self.adders = self._adders()
        return self

    def flat(self, piece: str, start: int, line: int) -> int:
        # A short run (or text the vectors cannot take) fact by fact; a long one by windows.
        if self.void or self.vectors is None or not piece.isascii():
            run = FLAT_RUN.match(piece, start)
            if run is None:
                return start
            if not self.void:
                self._flat_slowly(piece, start, run.end(), line, 0)
            return run.end()
        probe_end = min(len(piece), start + _PROBE)
        run = FLAT_RUN.match(piece, start, probe_end)
        end = run.end() if run is not None else start
        if probe_end == len(piece) or _PARTIAL.fullmatch(piece, end, probe_end) is None:
            if end > start:
                self._flat_slowly(piece, start, end, line, 0)
            return end
        return self._flat_by_windows(piece, start, line)

    def item(self, item: Item, line: int) -> None:
        if self.void:
            return
        assert self.checker is not None and self.store is not None
        try:
            self.read_item(item, line, self.checker, self.store.add)
        except PddlError as exc:
            self.error, self.void = exc, True

    # ---- results -----------------------------------------------------------------------

    def init(self) -> frozenset[Atom] | CompactAtoms:
        """The initial state read (after the sections passed).

        Raises:
            PddlError: the first bad init item, as the in-memory reader reports it.
        """
        if self.error is not None:
            raise self.error
        assert self.store is not None
        return self.store.finish()

    # ---- the fast path -----------------------------------------------------------------

    def _flat_by_windows(self, piece: str, start: int, line: int) -> int:
        """Takes the run of flat facts at ``start`` window by window (each twice the last,
        from 64 Ki characters); returns where the run ends."""
        assert self.vectors is not None
        pos, size = start, 1 << 16
        while pos < len(piece) and not self.void:
            window_end = min(len(piece), pos + size)
            stop, broken = self.vectors.window(piece, pos, window_end)
            if stop > pos and not self.vectors.keep(piece, pos, stop):
                self._flat_slowly(piece, pos, stop, line + piece.count("\n", start, pos), 0)
            if broken or (stop == pos and (window_end == len(piece) or size >= 1 << 22)):
                return stop
            pos = stop
            size = min(size * 2, 1 << 22)
        return pos

    def _flat_slowly(self, piece: str, start: int, end: int, line: int, skip: int) -> None:
        """The run from its ``skip``-th list on, each list the fast path refuses read as a
        list with its lines (a message must name the right line)."""
        get = self.adders.get
        at = start
        for k, match in enumerate(_FLAT.finditer(piece, start, end)):
            if k < skip:
                continue
            parts = match.group(1).split()
            add = get(parts[0]) if parts else None
            if add is not None and add(parts):
                continue
            opening = match.start(1) - 1
            line += piece.count("\n", at, opening)
            at = opening
            self.item(_list_at(piece[opening : match.end()], line), line)
            if self.void:
                return

    def _adders(self) -> dict[str, _Adder]:
        """Per predicate, a function that packs and keeps a flat fact ``[p, a, b, ...]`` when
        its arity and every object's type fit, and says False otherwise."""
        assert self.checker is not None and self.store is not None
        store, checker = self.store, self.checker
        tables: dict[TypeSpec, dict[str, int]] = {}

        def table(want: TypeSpec) -> dict[str, int]:
            if want not in tables:
                tables[want] = {
                    name: i
                    for name, i in store.ids.items()
                    if ROOT_TYPE in want or not checker.ancestors[name].isdisjoint(want)
                }
            return tables[want]

        adders: dict[str, _Adder] = {}
        columns: dict[str, tuple[list[np.ndarray], array[int]]] = {}
        for name, predicate in self.domain.predicates.items():
            keys = store.keys.get(name)
            if keys is None or name in ("not", "="):
                continue
            tabs = [table(p.types) for p in predicate.parameters]
            adders[name] = _adder(tabs, store.bits, keys.append)
            fits = []
            for tab in tabs:
                fit = np.zeros(len(store.names), dtype=bool)
                fit[list(tab.values())] = True
                fits.append(fit)
            columns[name] = (fits, keys)
        self.vectors = FactVectors.build(store.names, columns, store.bits)
        return adders


def _adder(tables: list[dict[str, int]], bits: int, append: Callable[[int], None]) -> _Adder:
    width = len(tables) + 1
    if width == 2:
        (t1,) = tables

        def add1(parts: list[str]) -> bool:
            if len(parts) != 2:
                return False
            a = t1.get(parts[1])
            if a is None:
                return False
            append(a)
            return True

        return add1
    if width == 3:
        t1, t2 = tables

        def add2(parts: list[str]) -> bool:
            if len(parts) != 3:
                return False
            a = t1.get(parts[1])
            b = t2.get(parts[2])
            if a is None or b is None:
                return False
            append((a << bits) | b)
            return True

        return add2
    if width == 4:
        t1, t2, t3 = tables
        shift2 = 2 * bits

        def add3(parts: list[str]) -> bool:
            if len(parts) != 4:
                return False
            a = t1.get(parts[1])
            b = t2.get(parts[2])
            c = t3.get(parts[3])
            if a is None or b is None or c is None:
                return False
            append((a << shift2) | (b << bits) | c)
            return True

        return add3

    def add(parts: list[str]) -> bool:
        if len(parts) != width:
            return False
        key = 0
        for t, name in zip(tables, parts[1:]):
            i = t.get(name)
            if i is None:
                return False
            key = (key << bits) | i
        append(key)
        return True

    return add


def _list_at(text: str, line: int) -> SList:
    """The one flat list ``text`` as an :class:`SList` whose lines start at ``line``."""
    item = read_sexprs(text)[0]
    assert isinstance(item, SList)
    shift = line - 1
    item.line += shift
    item.lines[:] = [at + shift for at in item.lines]
    return item
