"""Sequential plans: the IPC plan format in and out, and the other shapes a caller may hand in.

The IPC format is one ground action per line, ``(name arg1 arg2)``, with ``;`` comments. Planners
add decorations that carry no meaning for a sequential plan and are tolerated: a step prefix
``N:`` or ``0.000:`` (temporal planners, VAL's own examples) and a ``[duration]`` suffix. Names
are lower-cased, as PDDL is case-insensitive.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

from .._errors import InputError, PddlError
from .sexpr import cut_long_words
from .source import Source, check_regular_file, is_inline_text, read_source
from .text_stream import MAX_TOKEN_CHARS

__all__ = ["PlanStep", "PlanLike", "parse_plan", "as_plan_steps", "format_plan", "write_plan"]

_PREFIX = re.compile(r"^\d+(?:\.\d*)?\s*:\s*")
_SUFFIX = re.compile(r"\s*\[[^\]]*\]$")


@dataclass(frozen=True)
class PlanStep:
    """One ground action; ``line`` is its line in the plan text (``None`` when not from text)."""

    name: str
    args: tuple[str, ...] = ()
    line: int | None = None

    def __str__(self) -> str:
        return "(" + " ".join((self.name, *self.args)) + ")"


PlanLike = Source | Iterable[Any]


def _split_action(body: str) -> list[str] | None:
    """``(move a b)`` -> ``["move", "a", "b"]``; ``None`` if it is not one flat action."""
    if not (body.startswith("(") and body.endswith(")")):
        return None
    inner = body[1:-1]
    if "(" in inner or ")" in inner:
        return None
    words = inner.split()
    return words or None


def parse_plan(source: Source) -> list[PlanStep]:
    """Reads an IPC plan from a path or from the plan text itself.

    Raises:
        PddlError: ``file:line: ...`` for a line that is not one ``(action args...)``.
        InputError: the path cannot be read.
    """
    steps: list[PlanStep] = []
    lines, filename = _plan_lines(source)
    for lineno, raw in enumerate(lines, 1):
        if "\0" in raw:
            raise PddlError(f"{filename}:{lineno}: NUL byte in the text (not a plan text file)")
        raw = raw.lower()
        body = raw.split(";", 1)[0].strip()
        if not body:
            continue
        body = _SUFFIX.sub("", _PREFIX.sub("", body))
        words = _split_action(body)
        if words is None:
            raise PddlError(
                f"{filename}:{lineno}: expected one action '(NAME ARG ...)' per "
                f"line, found '{cut_long_words(raw.strip()[:200])}'"
            )
        steps.append(PlanStep(words[0], tuple(words[1:]), lineno))
    return steps


def _plan_lines(source: Source) -> tuple[Iterator[str], str]:
    """The lines of a plan (without their line breaks) and its name in messages: text given
    inline split as it is, a file read a line at a time (a plan file need not fit in memory
    twice; a line longer than MAX_TOKEN_CHARS is refused, not read whole)."""
    if is_inline_text(source) or not isinstance(source, (str, os.PathLike)):
        text, filename = read_source(source, "<plan>")
        return iter(text.split("\n")), filename
    path = Path(source)
    check_regular_file(path, InputError)
    try:
        handle = open(path, encoding="utf-8", errors="replace")
    except OSError as exc:
        raise InputError(f"{path}: cannot read: {exc.strerror or exc}") from exc
    except ValueError as exc:  # a NUL byte: no file has that name
        raise InputError(f"{str(path)[:200]!r}: not a file path ({exc})") from None
    return _file_lines(handle, str(path)), str(path)


def _file_lines(handle: TextIO, filename: str) -> Iterator[str]:
    with handle:
        lineno = 0
        while True:
            try:
                raw = handle.readline(MAX_TOKEN_CHARS + 1)
            except OSError as exc:
                raise InputError(f"{filename}: cannot read: {exc.strerror or exc}") from exc
            if not raw:
                return
            lineno += 1
            if len(raw) > MAX_TOKEN_CHARS and not raw.endswith("\n"):
                raise PddlError(
                    f"{filename}:{lineno}: a line longer than {MAX_TOKEN_CHARS} characters "
                    "(not a plan step)"
                )
            yield raw[:-1] if raw.endswith("\n") else raw


def _as_step(index: int, item: Any) -> PlanStep:
    if isinstance(item, PlanStep):
        return item
    if isinstance(item, str):
        body = item.strip().lower()
        words = _split_action(body) if body.startswith("(") else body.split()
        if not words:
            raise InputError(f"plan step {index}: expected '(NAME ARG ...)', got {item!r}")
        return PlanStep(words[0], tuple(words[1:]))
    if isinstance(item, (tuple, list)) and item and isinstance(item[0], str):
        if len(item) == 2 and not isinstance(item[1], str):
            name, args = item
        else:
            name, args = item[0], item[1:]
        if isinstance(args, Iterable) and all(isinstance(a, str) for a in args):
            return PlanStep(name.lower(), tuple(a.lower() for a in args))
    elif hasattr(item, "name") and hasattr(item, "args"):
        return PlanStep(str(item.name).lower(), tuple(str(a).lower() for a in item.args))
    raise InputError(
        f"plan step {index}: expected a string, a (name, args) pair or an object "
        f"with 'name' and 'args', got {item!r}"
    )


def as_plan_steps(plan: PlanLike) -> list[PlanStep]:
    """Any accepted plan shape as a list of :class:`PlanStep`.

    A ``str`` or path is a plan file or plan text (see :func:`parse_plan`); any other iterable
    holds one step per item: ``"(move a b)"`` / ``"move a b"``, ``("move", ["a", "b"])``,
    ``("move", "a", "b")``, a :class:`PlanStep` or any object with ``name`` and ``args`` (such
    as the native planner's steps).

    Raises:
        InputError: an item of none of these shapes.
    """
    if isinstance(plan, (str, os.PathLike)):
        return parse_plan(plan)
    if not isinstance(plan, Iterable):
        raise InputError(
            f"expected a plan path, text or sequence of steps, got {type(plan).__name__}"
        )
    return [_as_step(i, item) for i, item in enumerate(plan)]


def format_plan(plan: PlanLike) -> str:
    """The IPC text of a plan, ending with Fast Downward's ``; cost = N (unit cost)`` line."""
    steps = as_plan_steps(plan)
    lines = [str(step) for step in steps]
    lines.append(f"; cost = {len(steps)} (unit cost)")
    return "\n".join(lines) + "\n"


def write_plan(plan: PlanLike, path: str | os.PathLike[str]) -> Path:
    """Writes a plan as an IPC plan file (readable by VAL and :func:`parse_plan`)."""
    out = Path(path)
    out.write_text(format_plan(plan), encoding="utf-8")
    return out
