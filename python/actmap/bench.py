"""``actmap bench``: the paper's configurations on a set of scenarios, and its Tables I-IV.

Each run is a separate ``actmap run`` process with a wall-clock limit (native searches release
the GIL and cannot be interrupted from Python, so a process is the unit that can be stopped).
Tables come out as Markdown (``tables.md``), CSV (``runs.csv``) and JSON (``runs.json``).

Two clocks, kept apart because they measure different things:

- ``total`` (the paper's TOTAL) is the run's own ``times.total``: in the process, from reading
  the scenario to the end of parallelisation. It leaves out the interpreter's start, importing
  actmap and writing the output folder.
- ``wall`` is the ``actmap run`` process end to end, as a user waits for it: interpreter start,
  imports, the run, writing the output folder. Compare this one with another program's
  whole-process time (e.g. Fast Downward's).

Columns follow the paper: GA includes the pre-processing (map, actuation maps, waypoint grid,
PDDL generation) and the assignment; Planning is the per-robot (or centralized) search including
its parsing and grounding, plus the plan improvement when on; Parallel is the parallelisation.
The ``-search`` configurations keep the search's plans as found (the paper's pipeline).
Validation and merge are reported in their own columns (the paper folds VAL into its totals).
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from ._errors import InputError
from .output_dir import StagedOutput
from .planning import NO_LIMIT_PAST

__all__ = ["CONFIGS", "run_one", "run_bench", "tables_markdown", "check_time_limit"]

# name -> arguments of `actmap run`. The first five are the paper's; the others are ours.
CONFIGS: dict[str, list[str]] = {
    "LB-EC": ["--strategy", "lb", "--costs", "am"],
    "BC-EC": ["--strategy", "bc", "--costs", "am"],
    "LB": ["--strategy", "lb", "--costs", "relaxed"],
    "BC": ["--strategy", "bc", "--costs", "relaxed"],
    "centralized": ["--centralized"],
    "LB-hadd": ["--strategy", "lb", "--costs", "hadd"],
    "BC-hadd": ["--strategy", "bc", "--costs", "hadd"],
    "LB-EC-search": ["--strategy", "lb", "--costs", "am", "--no-improve"],
    "BC-EC-search": ["--strategy", "bc", "--costs", "am", "--no-improve"],
    "LB-task": ["--strategy", "lb", "--costs", "task"],
    "BC-task": ["--strategy", "bc", "--costs", "task"],
    # The paper's measure: parallel steps (the run's default objective is seconds).
    "makespan": ["--strategy", "makespan", "--objective", "steps"],
}
PAPER_CONFIGS = ("LB-EC", "BC-EC", "LB", "BC", "centralized")

_GA_KEYS = ("map_load", "actuation_maps", "waypoint_grid", "task_generation", "assignment")


def run_one(
    scenario: str | Path,
    config: str,
    time_limit: float,
    workdir: Path,
    shown: Path | None = None,
) -> dict[str, Any]:
    """One ``actmap run`` in its own process, its folder in ``workdir``; returns a row of the
    tables (whose ``out`` names the folder under ``shown`` instead, when given: where the
    bench's staged folder will be)."""
    out = workdir / f"{Path(scenario).stem}-{config}"
    cmd = [
        sys.executable,
        "-m",
        "actmap",
        "run",
        str(scenario),
        *CONFIGS[config],
        "--time-limit",
        str(time_limit),
        "--out",
        str(out),
        "--quiet",
    ]
    t0 = time.perf_counter()
    row: dict[str, Any] = {"scenario": Path(scenario).stem, "config": config}
    try:
        # A limit past NO_LIMIT_PAST is none, for the run as for this wait (1e308 overflowed it).
        wait = None if time_limit >= NO_LIMIT_PAST else time_limit + 30
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=wait)
    except subprocess.TimeoutExpired:
        return row | {"status": "timeout", "wall": time.perf_counter() - t0}
    row["wall"] = time.perf_counter() - t0
    # A failed run over a valid earlier one writes to <out>.failed; the summary says where.
    with contextlib.suppress(ValueError, KeyError, TypeError, IndexError):
        out = Path(json.loads(proc.stdout.strip().splitlines()[-1])["out"])
    report_path = out / "report.json"
    if not report_path.is_file():
        message = proc.stderr.strip().splitlines()[-1:] or [f"exit {proc.returncode}"]
        return row | {"status": "error", "error": message[0]}
    report = json.loads(report_path.read_text())
    times = report["times"]
    failures = report.get("failures") or []
    status = "solved" if report["valid"] else (failures[0]["status"] if failures else "invalid")
    return row | {
        "status": status,
        "total": times["total"],
        "ga": sum(times.get(k, 0.0) for k in _GA_KEYS),
        "planning": times.get("planning", 0.0) + times.get("improvement", 0.0),
        "merge": times.get("merge", 0.0),
        "validation": times.get("validation", 0.0),
        "parallel": times.get("parallelisation", 0.0),
        "plan_length": report["plan_length"],
        "makespan": report["makespan"],
        "goals": report["goals"],
        "out": str(out if shown is None else shown / out.relative_to(workdir)),
    }


def _fmt(row: dict[str, Any] | None, key: str) -> str:
    if row is None:
        return ""
    if row.get("status") != "solved":
        return row.get("status", "")
    value = row.get(key)
    return f"{value:.2f}" if isinstance(value, float) else str(value)


def tables_markdown(rows: Sequence[dict[str, Any]], configs: Sequence[str]) -> str:
    """The paper's Tables I-IV (those whose configurations were run) as Markdown."""
    by = {(r["scenario"], r["config"]): r for r in rows}
    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))
    out = io.StringIO()
    for number, config in (("I", "LB-EC"), ("II", "LB")):
        if config not in configs:
            continue
        out.write(f"### Table {number}: MAPM-{config}, time per phase (s)\n\n")
        out.write(
            "| scenario | TOTAL | GA | Planning | Merge | Validation | Parallel | process wall |\n"
        )
        out.write("|---|---:|---:|---:|---:|---:|---:|---:|\n")
        for s in scenarios:
            r = by.get((s, config))
            cells = [
                _fmt(r, k)
                for k in ("total", "ga", "planning", "merge", "validation", "parallel", "wall")
            ]
            out.write(f"| {s} | " + " | ".join(cells) + " |\n")
        out.write("\n")
    out.write(
        "TOTAL: in-process `times.total`, from reading the scenario to the parallel plan "
        "(no interpreter start, imports or writing); process wall: the whole `actmap run` "
        "process, interpreter start and writing the output folder included.\n\n"
    )
    for title, key in (
        ("Table III: total time (s), in-process", "total"),
        ("Table III (wall): `actmap run` process wall time (s)", "wall"),
    ):
        out.write(f"### {title}\n\n")
        out.write("| scenario | " + " | ".join(configs) + " |\n")
        out.write("|---|" + "---:|" * len(configs) + "\n")
        for s in scenarios:
            out.write(f"| {s} | " + " | ".join(_fmt(by.get((s, c)), key) for c in configs) + " |\n")
        out.write("\n")
    out.write("### Table IV: plan length and makespan\n\n")
    out.write(
        "| scenario | "
        + " | ".join(f"length {c}" for c in configs)
        + " | "
        + " | ".join(f"makespan {c}" for c in configs)
        + " |\n"
    )
    out.write("|---|" + "---:|" * (2 * len(configs)) + "\n")
    for s in scenarios:
        lengths = [_fmt(by.get((s, c)), "plan_length") for c in configs]
        spans = [_fmt(by.get((s, c)), "makespan") for c in configs]
        out.write(f"| {s} | " + " | ".join(lengths + spans) + " |\n")
    return out.getvalue()


def check_time_limit(time_limit: Any) -> float:
    """``time_limit`` as a finite number of seconds > 0; InputError otherwise (nan, inf and
    negative values made every run fail or the bench crash)."""
    if isinstance(time_limit, bool) or not isinstance(time_limit, (int, float)):
        raise InputError(f"bench: time limit must be a number of seconds, got {time_limit!r:.60}")
    if not (math.isfinite(time_limit) and time_limit > 0):
        raise InputError(
            f"bench: time limit must be a finite number of seconds > 0, got {time_limit}"
        )
    return float(time_limit)


def run_bench(
    scenarios: Sequence[str | Path],
    configs: Sequence[str],
    *,
    out_dir: Path,
    time_limit: float = 300.0,
    progress: Callable[[str, str], None] | None = None,
    force: bool = False,
) -> list[dict[str, Any]]:
    """Runs every scenario x configuration; writes tables.md, runs.csv and runs.json, and keeps
    each run's folder under ``out_dir/runs/<scenario>-<config>``. ``out_dir`` follows the
    output-folder rules of ``actmap run`` (``actmap.output_dir``: someone else's folder is
    refused unless ``force``, a second bench into it is an OutputBusyError, and the folder
    appears complete or not at all)."""
    time_limit = check_time_limit(time_limit)
    with StagedOutput(out_dir, force=force, kind="bench") as staged:
        rows = _run_all(scenarios, configs, time_limit, staged.path, out_dir, progress)
        _write_tables(staged.path, rows, configs)
        staged.commit()
    return rows


def _run_all(
    scenarios: Sequence[str | Path],
    configs: Sequence[str],
    time_limit: float,
    folder: Path,
    out_dir: Path,
    progress: Callable[[str, str], None] | None,
) -> list[dict[str, Any]]:
    rows = []
    runs = folder / "runs"
    runs.mkdir()
    for scenario in scenarios:
        for config in configs:
            if progress:
                progress("bench", f"{Path(scenario).stem} {config}")
            row = run_one(scenario, config, time_limit, runs, out_dir / "runs")
            rows.append(row)
            if progress:
                progress(
                    "bench",
                    f"  {row['status']} total {row.get('total', 0):.2f} s "
                    f"(process wall {row.get('wall', 0):.2f} s), "
                    f"length {row.get('plan_length', '-')}, "
                    f"makespan {row.get('makespan', '-')}",
                )
    return rows


def _write_tables(folder: Path, rows: list[dict[str, Any]], configs: Sequence[str]) -> None:
    (folder / "runs.json").write_text(json.dumps(rows, indent=2) + "\n")
    fields = [
        "scenario",
        "config",
        "status",
        "total",
        "ga",
        "planning",
        "merge",
        "validation",
        "parallel",
        "plan_length",
        "makespan",
        "goals",
        "wall",
        "error",
        "out",
    ]
    with (folder / "runs.csv").open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    (folder / "tables.md").write_text(tables_markdown(rows, configs))
