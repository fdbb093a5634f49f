"""Fleet design sweeps: which team, on which site, covers it how fast at what cost.

``sweep(spec)`` plans every run of a sweep (``actmap.sweep_runs``: sites x teams x strategies x
objectives x seeds, or a budget of them), each in-process through ``plan_scenario``
(``actmap.sweep_run``), on a local process pool or on Ray (``actmap.sweep_engine``), and returns
one row per run as a pandas DataFrame. With ``out_dir`` the rows go to results.parquet and
results.csv after every finished run (``actmap.sweep_results``) and pareto.png is drawn at the
end (``actmap.sweep_pareto``); rerunning the same sweep into the same folder skips the runs
whose ids are already there, so a sweep killed midway resumes where it stopped.

The module is not named ``sweep`` so that ``actmap.sweep`` stays the function.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from ._errors import InputError
from .sweep_engine import Row, SweepProgress, run_pool, run_ray
from .sweep_pareto import draw_pareto, pareto_column
from .sweep_results import PARETO, ResultStore, to_frame
from .sweep_runs import Run, fleet_cost, plan_runs
from .sweep_spec import SweepSpec, load_sweep, parse_sweep

__all__ = ["sweep", "SweepOutcome", "run_sweep"]


class SweepOutcome:
    """What :func:`run_sweep` did: the sweep's rows (``frame``), how many runs it planned now
    and how many it found done, and whether pareto.png was drawn (``not_drawn``: why not)."""

    def __init__(self, frame: Any, planned: int, skipped: int, not_drawn: str | None) -> None:
        self.frame = frame
        self.planned = planned
        self.skipped = skipped
        self.not_drawn = not_drawn


def sweep(
    spec: SweepSpec | str | os.PathLike[str] | Mapping[str, Any],
    out_dir: str | os.PathLike[str] | None = None,
    *,
    max_runs: int | None = None,
    sample: str | None = None,
    workers: int | None = None,
    ray: str | None = None,
    progress: bool | Callable[[Row], None] = True,
) -> Any:
    """Runs a sweep (a :class:`SweepSpec`, a sweep file, or its content as a mapping with paths
    relative to the current folder) and returns its rows as a pandas DataFrame, one per run in
    run order.

    ``max_runs`` and ``sample`` (``random`` | ``lhs``) override the file's budget; ``workers``
    is the number of processes (default all cores) or Ray CPUs of a local instance; ``ray`` is
    None for the local pool, an address for ``ray.init(address=...)``, or ``"local"`` for a
    local Ray instance. ``progress``: a line with the time left on stderr (True), nothing
    (False), or a callable given each finished row. With ``out_dir`` the sweep is resumable
    (module docstring)."""
    return run_sweep(spec, out_dir, max_runs, sample, workers, ray, progress).frame


def run_sweep(
    spec: SweepSpec | str | os.PathLike[str] | Mapping[str, Any],
    out_dir: str | os.PathLike[str] | None,
    max_runs: int | None = None,
    sample: str | None = None,
    workers: int | None = None,
    ray: str | None = None,
    progress: bool | Callable[[Row], None] = True,
) -> SweepOutcome:
    """:func:`sweep`, telling also what it planned and skipped (the CLI's summary)."""
    checked = _spec(spec)
    runs = plan_runs(checked, max_runs=max_runs, method=sample)
    type_names = [t.name for t in checked.robot_types]
    store = ResultStore(Path(out_dir)).open() if out_dir is not None else None
    try:
        rows: dict[str, Row] = store.rows if store is not None else {}
        if store is not None:
            store.type_names = type_names + [n for n in store.type_names if n not in type_names]
        todo = [run for run in runs if run.run_id not in rows]
        report = _progress(progress, len(todo))

        def on_row(row: Row) -> None:
            rows[row["run_id"]] = row
            if store is not None:
                store.save()
            if report is not None:
                report(row)

        if ray is None:
            run_pool(todo, on_row, workers)
        else:
            run_ray(todo, on_row, ray, workers)
        frame = _finish(checked, runs, rows, type_names)
        not_drawn = None
        if store is not None:
            everything = {**rows, **{r: row for r, row in zip(frame["run_id"], _records(frame))}}
            store.save(to_frame(everything.values(), store.type_names))
            not_drawn = _draw(frame, Path(store.folder) / PARETO, checked.shift_s)
        return SweepOutcome(frame, len(todo), len(runs) - len(todo), not_drawn)
    finally:
        if store is not None:
            store.close()


def _spec(spec: Any) -> SweepSpec:
    if isinstance(spec, SweepSpec):
        return spec
    if isinstance(spec, Mapping):
        return parse_sweep(spec, base=Path.cwd())
    if isinstance(spec, (str, os.PathLike)) and not isinstance(spec, bytes):
        return load_sweep(spec)
    raise InputError(f"sweep: expected a SweepSpec, a sweep file or a mapping, got {spec!r:.60}")


def _progress(progress: Any, total: int) -> Callable[[Row], None] | None:
    if progress is True:
        return SweepProgress(total)
    if progress is False or progress is None:
        return None
    if callable(progress):
        return progress  # type: ignore[no-any-return]
    raise InputError(f"sweep: progress must be True, False or a callable, got {progress!r:.60}")


def _finish(spec: SweepSpec, runs: list[Run], rows: dict[str, Row], type_names: list[str]) -> Any:
    """The sweep's rows in run order, with the columns that follow from the sweep file
    recomputed (fleet cost from today's prices, within_shift from today's shift) and the
    non-dominated runs per site marked."""
    selected = []
    for run in runs:
        row = dict(rows[run.run_id])
        row.update(run.inputs())  # today's names, numbers and prices
        row["fleet_cost"] = fleet_cost(run.robot_types, run.team)
        selected.append(row)
    frame = to_frame(selected, type_names)
    ok = frame["valid"] & frame["schedule_ok"] & frame["makespan_s"].notna()
    if spec.shift_s is not None:
        ok &= frame["makespan_s"] <= spec.shift_s
    frame["within_shift"] = ok.fillna(False).astype(bool)
    frame["pareto"] = pareto_column(frame).astype(bool)
    return frame


def _records(frame: Any) -> list[Row]:
    return list(frame.to_dict("records"))


def _draw(frame: Any, path: Path, shift_s: float | None) -> str | None:
    """Draws pareto.png; why not, when it could not be drawn (matplotlib missing, a failure)."""
    try:
        draw_pareto(frame, path, shift_s)
    except ImportError as err:
        return f"matplotlib is not installed ({err}): pip install 'actmap[sweep]'"
    except Exception as err:  # a picture never costs the results
        return f"{type(err).__name__}: {err}"
    return None
