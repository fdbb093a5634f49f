"""``json.dumps(value, indent=n) + "\\n"`` written to a file by the native writer: the same
bytes, without the pure-Python encoder that ``indent`` selects (seconds, and temporaries of
several times the text, on the route graphs and rmf/tasks.json of 100 robots). The value is
encoded compactly by json's C encoder and re-indented natively in blocks
(``actmap/execution/json_indent.hpp``)."""

from __future__ import annotations

import json
import os
from typing import Any

from . import _core

__all__ = ["write_indented_json"]


def write_indented_json(path: str | os.PathLike[str], value: Any, indent: int) -> None:
    """Writes ``json.dumps(value, indent=indent) + "\\n"`` to ``path`` (created or
    replaced). A value json cannot encode raises json's own TypeError or ValueError, before
    the file is opened."""
    compact = json.dumps(value, separators=(",", ":"))
    _core.write_indented_json(os.fspath(path), compact, indent)
