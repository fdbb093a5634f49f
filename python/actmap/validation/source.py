"""Where a PDDL or plan input comes from: a path, or the text itself.

The validator accepts either, so every reader first turns its argument into ``(text, name)``;
the name is what error messages print before ``:line`` (the path, or ``<domain>`` for text).
A string naming something that exists is a path; otherwise it is taken as text when it holds a
line break or starts with ``(`` or ``;`` (every PDDL or plan text does; a file name such as
``plan (1).txt`` does not), and as a path (that will then be reported missing) when it does
not. Only regular files are read: a FIFO or a device would block the reader.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path
from typing import Union

from .._errors import InputError

__all__ = ["Source", "is_inline_text", "read_source", "check_regular_file"]

Source = Union[str, "os.PathLike[str]"]


def is_inline_text(source: Source) -> bool:
    """Whether ``source`` is the text itself rather than the path of a file holding it."""
    if not isinstance(source, str):
        return False
    if "\n" in source:
        return True
    if len(source) < 4096 and _exists(source):
        return False
    stripped = source.strip()
    return not stripped or stripped.startswith(("(", ";"))


def _exists(path: str) -> bool:
    try:
        return os.path.exists(path)
    except (OSError, ValueError):  # a NUL byte, a name too long
        return False


def check_regular_file(path: Path, error: type[InputError]) -> None:
    """Raises ``error`` naming ``path`` when it exists but is not a regular file (a FIFO, a
    socket, a device: reading it would block or never end) or is a folder."""
    try:
        mode = path.stat().st_mode
    except (OSError, ValueError):
        return  # missing or unreachable: the read that follows says so
    if stat.S_ISDIR(mode):
        raise error(f"{path}: is a folder, not a file")
    if not stat.S_ISREG(mode):
        raise error(f"{path}: not a regular file (a FIFO, socket or device); not read")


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
    check_regular_file(path, InputError)
    try:
        return path.read_text(encoding="utf-8", errors="replace"), str(path)
    except OSError as exc:
        raise InputError(f"{path}: cannot read: {exc.strerror or exc}") from exc
    except ValueError as exc:  # a NUL byte: no file has that name
        raise InputError(f"{str(path)[:200]!r}: not a file path ({exc})") from None
