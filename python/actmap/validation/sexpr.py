"""The s-expression layer of the validator's PDDL reader: text to nested lists with line numbers.

PDDL is case-insensitive and its comments run from ``;`` to the end of the line, so the reader
lower-cases the text once and drops comments while it splits each line into tokens. Every list
remembers the line of its opening parenthesis and the line of each of its items, so that the
reader above it can point at the exact line of a bad name even inside a list that spans many
lines (an ``:objects`` or ``:init`` block). This module knows nothing about PDDL keywords.

Speed matters: generated coverage problems reach megabytes. One regular expression per line and
a flat loop over its tokens keeps a 2 MB file well under a second.
"""

from __future__ import annotations

import re

from .._errors import PddlError

__all__ = [
    "SList",
    "Item",
    "read_sexprs",
    "pddl_error",
    "MAX_NESTING_DEPTH",
    "shown",
    "cut_long_words",
]

#: Deepest nesting of parentheses accepted (the native reader's limit too). Real PDDL nests a
#: few levels; 100,000 nested ``(and`` is refused with a PddlError instead of a RecursionError
#: somewhere above.
MAX_NESTING_DEPTH = 1000
_SHOWN = 60  # longest token echoed whole in a message

# A token is a parenthesis, a comment (to the end of the line, skipped), a variable (``?`` then
# a name) or a name. ``?`` always starts a new token, as in Fast Downward's reader: IPC zenotravel
# writes ``(aircraft?a)``.
_TOKEN = re.compile(r"[()]|;.*|\?[^\s();?]*|[^\s();?]+")


class SList(list["Item"]):
    """A parenthesised list; ``line`` is where it opens, ``lines[i]`` where item ``i`` starts."""

    __slots__ = ("line", "lines")

    def __init__(self, line: int) -> None:
        super().__init__()
        self.line = line
        self.lines: list[int] = []

    def line_of(self, index: int) -> int:
        """The line of item ``index``, or the list's own line when the index is out of range."""
        return self.lines[index] if 0 <= index < len(self.lines) else self.line


Item = str | SList


def shown(token: str) -> str:
    """A token as echoed in a message, cut to 60 characters (a 50 MB token must not be)."""
    if len(token) <= _SHOWN:
        return token
    return f"{token[:_SHOWN]}... ({len(token)} characters)"


_LONG_WORD = re.compile(rf"[^\s'()]{{{_SHOWN + 1},}}")


def cut_long_words(message: str) -> str:
    """``message`` with every word longer than 60 characters cut (see :func:`shown`)."""
    return _LONG_WORD.sub(lambda m: shown(m.group(0)), message)


def pddl_error(filename: str, line: int, message: str) -> PddlError:
    """The one error format of the reader: ``file:line: message`` (as compilers print it).
    Names and tokens quoted in ``message`` are cut to 60 characters."""
    return PddlError(f"{filename}:{line}: {cut_long_words(message)}")


def read_sexprs(text: str, filename: str = "<pddl>") -> SList:
    """Reads every top-level s-expression of ``text`` into one root list (line 0).

    Raises:
        PddlError: on an unmatched ``)`` (its line), an unclosed ``(`` (the line it opened) or
            a NUL byte.
    """
    nul = text.find("\0")
    if nul >= 0:  # no PDDL text holds one (a binary file, a truncated write); the native too
        raise pddl_error(
            filename, 1 + text.count("\n", 0, nul), "NUL byte in the text (not a PDDL text file)"
        )
    root = SList(0)
    current = root
    stack: list[SList] = []
    findall = _TOKEN.findall
    for lineno, raw in enumerate(text.lower().split("\n"), 1):
        if not raw or raw.isspace():
            continue
        for token in findall(raw):
            if token == "(":
                if len(stack) >= MAX_NESTING_DEPTH:
                    raise pddl_error(
                        filename,
                        lineno,
                        f"parentheses nested deeper than {MAX_NESTING_DEPTH} levels",
                    )
                child = SList(lineno)
                current.append(child)
                current.lines.append(lineno)
                stack.append(current)
                current = child
            elif token == ")":
                if not stack:
                    raise pddl_error(filename, lineno, "unbalanced parentheses: unmatched ')'")
                current = stack.pop()
            elif token[0] != ";":
                current.append(token)
                current.lines.append(lineno)
    if stack:
        raise pddl_error(
            filename, current.line, "unbalanced parentheses: '(' opened here is never closed"
        )
    return root
