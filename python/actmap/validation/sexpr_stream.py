"""The s-expression layer over a streamed text: :mod:`.sexpr`'s lists, built piece by piece,
with the children of one section handed on as they close instead of kept.

A problem's ``(:init ...)`` is by far its largest part (a 500-robot run writes millions of
``connected`` and ``reachable`` facts), and nothing about an initial fact needs the facts around
it. :func:`read_sexpr_stream` therefore builds the usual tree of :class:`.sexpr.SList` for every
part of a ``(define ...)`` form but that section: :class:`StreamHooks` is told when a section
of the form closes, may take the first ``(:init`` as it opens, and then receives each child of
it instead of the tree (:class:`InitSink`). Between children, the sink may first take a run of
flat atoms ``(p a b) (q c)`` straight from the piece, for a reader that does its own fast
matching; everything else (nested lists, bare names, comments) goes through the
token loop, so the lists, lines and errors are those :func:`.sexpr.read_sexprs` gives.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from typing import Protocol

from .sexpr import MAX_NESTING_DEPTH, Item, SList, pddl_error

__all__ = ["InitSink", "StreamHooks", "read_sexpr_stream", "FLAT_RUN"]

# The tokens of :mod:`.sexpr`, and a line break as a token of its own to count lines by.
_TOKEN = re.compile(r"\n|[()]|;[^\n]*|\?[^\s();?]*|[^\s();?]+")
#: One or more flat lists in a row, each ``(`` names ``)`` with no comment and no variable.
FLAT_RUN = re.compile(r"(?:\s*\([^();?]*\))+")


class InitSink(Protocol):
    def flat(self, piece: str, start: int, line: int) -> int:
        """Takes the flat lists (:data:`FLAT_RUN`) that follow ``start`` in ``piece`` (on
        ``line``), as many as it likes, and returns where it stopped (``start``: none)."""

    def item(self, item: Item, line: int) -> None:
        """Any other child of the section (a list or a bare token) and the line it starts."""


class StreamHooks(Protocol):
    def section_closed(self, section: SList) -> None:
        """A ``(:section ...)`` of the first top-level form has closed."""

    def init_opened(self, form: SList, section: SList) -> InitSink | None:
        """The first ``(:init`` of the first top-level form opens: a sink takes its children."""


def read_sexpr_stream(
    pieces: Iterable[tuple[str, int]], filename: str, hooks: StreamHooks
) -> SList:
    """Reads the pieces of :func:`.text_stream.text_pieces` into one root list (line 0), as
    :func:`.sexpr.read_sexprs` reads a text, but with the first ``(:init`` section of the
    first form streamed into ``hooks``: it stays in the tree as ``(:init)`` alone.

    Raises:
        PddlError: on an unmatched ``)`` (its line), an unclosed ``(`` (the line it opened)
            or nesting deeper than MAX_NESTING_DEPTH, as soon as it is read.
    """
    root = SList(0)
    current = root
    stack: list[SList] = []
    init_list: SList | None = None
    sink: InitSink | None = None
    streamed = False
    for piece, line in pieces:
        search = _TOKEN.search
        pos = 0
        while True:
            if current is init_list:
                end = sink.flat(piece, pos, line)  # type: ignore[union-attr]
                if end > pos:
                    line += piece.count("\n", pos, end)
                    pos = end
            match = search(piece, pos)
            if match is None:
                break
            token = match.group()
            pos = match.end()
            first = token[0]
            if first == "\n":
                line += 1
            elif first == "(":
                if len(stack) >= MAX_NESTING_DEPTH:
                    raise pddl_error(
                        filename, line, f"parentheses nested deeper than {MAX_NESTING_DEPTH} levels"
                    )
                child = SList(line)
                if current is not init_list:
                    current.append(child)
                    current.lines.append(line)
                stack.append(current)
                current = child
            elif first == ")":
                if not stack:
                    raise pddl_error(filename, line, "unbalanced parentheses: unmatched ')'")
                done = current
                current = stack.pop()
                if current is init_list:
                    sink.item(done, done.line)  # type: ignore[union-attr]
                elif done is init_list:
                    init_list = None
                elif len(stack) == 1 and len(root) == 1 and current is root[0]:
                    hooks.section_closed(done)
            elif first == ";":
                continue
            elif current is init_list:
                sink.item(token, line)  # type: ignore[union-attr]
            else:
                current.append(token)
                current.lines.append(line)
                if (
                    not streamed
                    and token == ":init"
                    and len(current) == 1
                    and len(stack) == 2
                    and len(root) == 1
                    and stack[1] is root[0]
                ):
                    streamed = True
                    sink = hooks.init_opened(stack[1], current)
                    if sink is not None:
                        init_list = current
    if stack:
        raise pddl_error(
            filename, current.line, "unbalanced parentheses: '(' opened here is never closed"
        )
    return root
