"""A PDDL text read in bounded pieces: a run's own problem reaches hundreds of megabytes.

:func:`text_pieces` turns a path (or text given inline) into lower-cased pieces of at most a few
million characters, each starting and ending where a token may start or end, never inside a
comment, and each with the line it starts on. A reader that consumes the pieces one by one
never holds more than one piece and the little it keeps, whatever the file's size.

The text is the one :func:`.source.read_source` would return: UTF-8 with undecodable bytes
replaced, universal newlines for a file (text given inline is taken as it is). Two things are
refused as typed errors where they are, since a bounded reader cannot take them: a NUL byte
(no PDDL text holds one: a binary file or a truncated write; the native reader refuses it too)
and a token longer than :data:`MAX_TOKEN_CHARS` (a token must be held whole).
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterator
from pathlib import Path

from .._errors import InputError
from .sexpr import pddl_error
from .source import Source, check_regular_file, is_inline_text

__all__ = ["MAX_TOKEN_CHARS", "PIECE_CHARS", "text_pieces", "source_name"]

#: The longest token (a name, a comment line's is not one) a streamed text may hold: 16 Mi
#: characters. Real names are short; the limit only bounds what one token may cost.
MAX_TOKEN_CHARS = 16 * 1024 * 1024
#: Characters read at a time (a piece is at most this plus one carried token).
PIECE_CHARS = 4 * 1024 * 1024

# The last place a piece may end when it has no line break: after a parenthesis or a space.
_LAST_DELIMITER = re.compile(r"[\s()](?=[^\s()]*\Z)")


def source_name(source: Source, text_name: str) -> str:
    """The name error messages give ``source``: its path, or ``text_name`` for inline text."""
    if is_inline_text(source) or not isinstance(source, (str, os.PathLike)):
        return text_name
    return str(Path(source))


def _raw_chunks(source: Source) -> Iterator[str]:
    if is_inline_text(source):
        text = str(source)
        for start in range(0, len(text), PIECE_CHARS):
            yield text[start : start + PIECE_CHARS]
        return
    if not isinstance(source, (str, os.PathLike)):
        raise InputError(f"expected a path or PDDL text, got {type(source).__name__}")
    path = Path(source)
    check_regular_file(path, InputError)
    try:
        with open(path, encoding="utf-8", errors="replace") as handle:
            while True:
                chunk = handle.read(PIECE_CHARS)
                if not chunk:
                    return
                yield chunk
    except OSError as exc:
        raise InputError(f"{path}: cannot read: {exc.strerror or exc}") from exc
    except ValueError as exc:  # a NUL byte in the path: no file has that name
        raise InputError(f"{str(path)[:200]!r}: not a file path ({exc})") from None


def text_pieces(source: Source, text_name: str) -> Iterator[tuple[str, int]]:
    """Yields ``(piece, line)``: the lower-cased text of ``source`` in order, cut into pieces
    that end at a line break (or, on an overlong line, after a delimiter) with comments that
    run past a cut dropped, and the 1-based line each piece starts on.

    Raises:
        InputError: the path cannot be read.
        PddlError: ``file:line: ...`` at a NUL byte or at a token longer than MAX_TOKEN_CHARS.
    """
    name = source_name(source, text_name)
    line = 1
    carry = ""
    in_comment = False  # the previous piece ended inside a comment that goes on
    for chunk in _raw_chunks(source):
        buffer = carry + chunk
        carry = ""
        if in_comment:
            newline = buffer.find("\n")
            if newline < 0:
                continue  # the whole chunk is comment
            buffer = buffer[newline:]
            in_comment = False
        cut = buffer.rfind("\n") + 1
        if cut == 0:
            # One line longer than a chunk: cut where a comment starts (dropping the rest of
            # the line), else after the last delimiter, carrying the token that goes on.
            semicolon = buffer.find(";")
            if semicolon >= 0:
                cut, in_comment = semicolon, True
            else:
                last = _LAST_DELIMITER.search(buffer)
                cut = last.end() if last else 0
                if len(buffer) - cut > MAX_TOKEN_CHARS:
                    raise pddl_error(
                        name,
                        line,
                        f"a token longer than {MAX_TOKEN_CHARS} characters (not a PDDL name)",
                    )
            piece = buffer[:cut]
            if not in_comment:
                carry = buffer[cut:]
        else:
            piece, carry = buffer[:cut], buffer[cut:]
        if piece:
            yield _checked(piece, name, line), line
            line += piece.count("\n")
    if carry and not in_comment:
        yield _checked(carry, name, line), line


def _checked(piece: str, name: str, line: int) -> str:
    nul = piece.find("\0")
    if nul >= 0:
        raise pddl_error(
            name, line + piece.count("\n", 0, nul), "NUL byte in the text (not a PDDL text file)"
        )
    return piece.lower()
