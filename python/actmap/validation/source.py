"""Where a PDDL or plan input comes from: a path, or the text itself.

The validator accepts either, so every reader first turns its argument into ``(text, name)``;
the name is what error messages print before ``:line`` (the path, or ``<domain>`` for text).
A string naming an existing file is a path; otherwise it is taken as text when it holds a
parenthesis or a line break (every PDDL or plan text with content does), and as a path (that
will then be reported missing) when it does not.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Union

from .._errors import InputError

__all__ = ["Source", "is_inline_text", "read_source"]

Source = Union[str, "os.PathLike[str]"]


def is_inline_text(source: Source) -> bool:
    """Whether ``source`` is the text itself rather than the path of a file holding it."""
    if not isinstance(source, str):
        return False
    if "\n" not in source and len(source) < 4096 and os.path.isfile(source):
        return False
    return "(" in source or "\n" in source or not source.strip()


def read_source(source: Source, text_name: str) -> tuple[str, str]:
    """Returns ``(text, name)``; ``text_name`` (e.g. ``"<plan>"``) names inline text.

    Raises:
        InputError: the path does not exist or cannot be read (a bad input, not a bad plan).
    """
    if is_inline_text(source):
        return str(source), text_name
    if not isinstance(source, (str, os.PathLike)):
        raise InputError(f"expected a path or PDDL text, got {type(source).__name__}")
    path = Path(source)
    try:
        return path.read_text(encoding="utf-8", errors="replace"), str(path)
    except OSError as exc:
        raise InputError(f"{path}: cannot read: {exc.strerror or exc}") from exc
