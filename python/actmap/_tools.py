"""Console entry points that run the C++ tools shipped inside the wheel."""

from __future__ import annotations

import os
import sys
from pathlib import Path


def _binary(name: str) -> Path:
    path = Path(__file__).resolve().parent / "bin" / name
    if not path.exists():
        raise FileNotFoundError(
            f"{name}: not found at {path} (was actmap built with ACTMAP_TOOLS=ON?)"
        )
    return path


def actmap_plan() -> None:
    """`actmap-plan DOMAIN PROBLEM [...]`: the native planner's command line (see its --help)."""
    binary = _binary("actmap-plan")
    os.execv(binary, [str(binary), *sys.argv[1:]])
