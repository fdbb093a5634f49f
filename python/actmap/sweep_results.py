"""A sweep's results folder: results.parquet (and results.csv beside it), one row per run,
keyed by run id, rewritten atomically after every finished run.

Each write goes to a temporary file in the folder and is renamed over the old one, so that a
kill at any moment leaves the last complete table: a sweep killed midway loses only the runs
that were in flight. The folder is locked (``fcntl.flock`` on ``.sweep.lock``) while a sweep
writes it: a second sweep into the same folder is an :class:`~actmap.OutputBusyError`. Rows of
runs outside the current sweep (an earlier, different sweep file) are kept.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ._errors import OutputBusyError, OutputError
from .sweep_run import OUTPUT_COLUMNS

__all__ = [
    "RESULTS",
    "RESULTS_CSV",
    "PARETO",
    "ResultStore",
    "to_frame",
    "INPUT_COLUMNS",
    "DERIVED_COLUMNS",
]

RESULTS = "results.parquet"
RESULTS_CSV = "results.csv"
PARETO = "pareto.png"
#: The input columns before the per-type numbers (``n_<type>``) and ``fleet_cost``.
INPUT_COLUMNS = ("run_id", "site", "strategy", "objective", "seed", "robots")
#: Columns computed over the whole sweep from the sweep file (prices, shift).
DERIVED_COLUMNS = ("within_shift", "pareto")
_INTEGERS = ("makespan", "bound", "plan_length")
_BOOLEANS = ("valid", "schedule_ok", "within_shift", "pareto")
_FLOATS = ("fleet_cost", "makespan_s", "bound_s", "gap_s", "distance_m", "wall_s")
_TEXTS = ("reason", "starts", "error")


def to_frame(rows: Iterable[dict[str, Any]], type_names: Sequence[str] = ()) -> Any:
    """The rows as a DataFrame of fixed column order and types: inputs, ``n_<type>`` per type
    (``type_names`` first, then any others the rows hold), fleet_cost, the results, the derived
    columns. Missing values are NaN/NA (None in text columns)."""
    import pandas as pd

    rows = list(rows)
    counts = [f"n_{name}" for name in type_names]
    for row in rows:
        counts += [k for k in row if k.startswith("n_") and k not in counts]
    columns = [*INPUT_COLUMNS, *counts, "fleet_cost", *OUTPUT_COLUMNS, *DERIVED_COLUMNS]
    frame = pd.DataFrame(rows, columns=columns)
    for name in (*counts, *_INTEGERS, "seed", "robots"):
        frame[name] = pd.to_numeric(frame[name], errors="coerce").astype("Int64")
    for name in _FLOATS:
        frame[name] = pd.to_numeric(frame[name], errors="coerce").astype("float64")
    for name in _BOOLEANS:
        frame[name] = frame[name].map(
            lambda v: bool(v) if isinstance(v, (bool, int, np.bool_, np.integer)) else False
        )
        frame[name] = frame[name].astype(bool)
    for name in (*_TEXTS, "run_id", "site", "strategy", "objective"):
        frame[name] = frame[name].map(lambda v: v if isinstance(v, str) else None).astype(object)
    return frame


class ResultStore:
    """The rows of a results folder, by run id, and their atomic writes (module docstring)."""

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)
        self.rows: dict[str, dict[str, Any]] = {}
        self.type_names: list[str] = []
        self._lock: Any = None

    def open(self) -> ResultStore:
        """Creates and locks the folder, then reads the rows already in it."""
        import fcntl

        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            self._lock = open(self.folder / ".sweep.lock", "a")  # noqa: SIM115 (held till close)
        except OSError as err:
            raise OutputError(f"{self.folder}: cannot write the sweep's folder: {err}") from None
        try:
            fcntl.flock(self._lock.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            self._lock.close()
            raise OutputBusyError(f"{self.folder}: another sweep is writing this folder") from None
        path = self.folder / RESULTS
        if path.exists():
            import pandas as pd

            try:
                frame = pd.read_parquet(path)
            except Exception as err:  # pyarrow raises its own types for a damaged file
                self.close()
                raise OutputError(
                    f"{path}: not a readable results table ({type(err).__name__}: {err}); move "
                    "it away to start the sweep afresh"
                ) from None
            if "run_id" not in frame.columns:
                self.close()
                raise OutputError(f"{path}: has no run_id column: not a sweep's results")
            self.type_names = [c[2:] for c in frame.columns if c.startswith("n_")]
            for row in frame.to_dict("records"):
                self.rows[str(row["run_id"])] = row
        return self

    def close(self) -> None:
        if self._lock is not None:
            self._lock.close()
            self._lock = None

    def __enter__(self) -> ResultStore:
        return self.open()

    def __exit__(self, *exc: object) -> None:
        self.close()

    def save(self, frame: Any | None = None) -> None:
        """Writes every row (or ``frame``) to results.parquet and results.csv, atomically."""
        if frame is None:
            frame = to_frame(self.rows.values(), self.type_names)
        with _replacing(self.folder / RESULTS) as tmp:
            frame.to_parquet(tmp, index=False)
        with _replacing(self.folder / RESULTS_CSV) as tmp:
            frame.to_csv(tmp, index=False)


@contextlib.contextmanager
def _replacing(path: Path) -> Iterator[Path]:
    """A temporary path beside ``path``, renamed over it once written."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        yield tmp
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
