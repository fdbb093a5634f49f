#!/usr/bin/env python3
"""Reproduce the paper's Tables I-IV: six problems x five configurations, next to the paper's
published figures and Fast Downward's lama-first on the same centralized task.

    .venv/bin/python benchmarks/paper/run_paper.py [--time-limit S] [--no-fd]

Writes ``benchmarks/paper/results/{tables.md,runs.csv,runs.json,fd.json}`` and rewrites the
measured part of ``benchmarks/paper/README.md`` (between the ``results`` markers). Fast Downward
comes from the optional ``peers`` extra (``pip install up-fast-downward``); without it the FD
column says so.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from actmap import validation
from actmap.bench import PAPER_CONFIGS, run_bench, tables_markdown
from actmap.parallel_plan import parallelise, plan_effects

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from peers import fd_driver, run_fast_downward  # noqa: E402
from report import machine, write_section  # noqa: E402

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
# Ours beyond the paper's five: the same LB-EC/BC-EC with each robot's search plan kept as
# found (no stop re-ordering), i.e. the paper's pipeline with our planner.
EXTRA_CONFIGS = ("LB-EC-search", "BC-EC-search")
SCENARIOS = [f"{s}-{d}" for s in ("corridor", "extremities", "mutex") for d in ("high", "low")]
PAPER_NAMES = {"corridor-high": "CorridorH", "corridor-low": "CorridorL",
               "extremities-high": "ExtremH", "extremities-low": "ExtremL",
               "mutex-high": "MutExH", "mutex-low": "MutExL"}


def paper_tables() -> str:
    data = json.loads((HERE / "paper_tables.json").read_text())
    cols = ["LB-EC", "BC-EC", "LB", "BC", "ADP", "LAMA"]

    def cell(v: object) -> str:
        return "" if v is None else str(v)

    lines = ["| problem | " + " | ".join(cols) + " |", "|---|" + "---:|" * len(cols)]
    for s in SCENARIOS:
        lines.append(f"| {PAPER_NAMES[s]} | "
                     + " | ".join(cell(data["table_III_total"][s].get(c)) for c in cols) + " |")
    out = ["Published total times (s), Table III:", "", *lines, ""]
    lines = ["| problem | " + " | ".join(f"len {c}" for c in cols) + " | "
             + " | ".join(f"span {c}" for c in cols) + " |",
             "|---|" + "---:|" * (2 * len(cols))]
    for s in SCENARIOS:
        lens = [cell(data["table_IV_plan_length"][s].get(c)) for c in cols]
        spans = [cell(data["table_IV_makespan"][s].get(c)) for c in cols]
        lines.append(f"| {PAPER_NAMES[s]} | " + " | ".join(lens + spans) + " |")
    out += ["Published plan length and makespan, Table IV:", "", *lines, ""]
    return "\n".join(out)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time-limit", type=float, default=300.0)
    parser.add_argument("--no-fd", action="store_true", help="skip Fast Downward")
    parser.add_argument("--out", default=str(ROOT / "out" / "paper-bench"))
    args = parser.parse_args()

    scenarios = [ROOT / "data" / "scenarios" / f"{s}.yaml" for s in SCENARIOS]
    out = Path(args.out)
    configs = [*PAPER_CONFIGS, *EXTRA_CONFIGS]
    rows = run_bench(scenarios, configs, out_dir=out, time_limit=args.time_limit,
                     progress=lambda stage, detail: print(f"{stage}: {detail}", flush=True))
    results = HERE / "results"
    results.mkdir(exist_ok=True)
    for name in ("tables.md", "runs.csv", "runs.json"):
        (results / name).write_text((out / name).read_text())

    fd_rows = {}
    driver = None if args.no_fd else fd_driver()
    for row in rows:
        if row["config"] != "LB-EC" or "out" not in row or driver is None:
            continue
        run = Path(row["out"])
        print(f"fast downward: {row['scenario']}", flush=True)
        peer = run_fast_downward(driver, run / "domain.pddl", run / "problem.pddl",
                                 args.time_limit)
        fd = {"status": peer.status, "wall": peer.wall, "expansions": peer.expansions,
              "landmark_time": peer.landmark_time}
        if peer.solved:
            fd["plan_length"] = len(peer.plan)
            verdict = validation.validate(run / "domain.pddl", run / "problem.pddl", peer.plan)
            fd["valid"] = bool(verdict.valid)
            if verdict.valid:
                effects = plan_effects(validation.parse_domain(run / "domain.pddl"), peer.plan)
                fd["makespan"] = parallelise(effects).makespan
        fd_rows[row["scenario"]] = fd
    (results / "fd.json").write_text(json.dumps(fd_rows, indent=2) + "\n")

    by = {(r["scenario"], r["config"]): r for r in rows}
    fd_lines = ["| problem | MAPM-LB-EC total (s) | FD lama-first, same full task (s) | speed-up "
                "| FD plan length | FD makespan | FD expansions |",
                "|---|---:|---:|---:|---:|---:|---:|"]
    sum_ours = sum_fd = 0.0
    for s in SCENARIOS:
        ours = by.get((s, "LB-EC"), {})
        fd = fd_rows.get(s, {})
        t_ours = ours.get("total")
        t_fd = fd.get("wall") if fd.get("status") == "solved" else None
        if t_ours is not None:
            sum_ours += t_ours
        if t_fd is not None:
            sum_fd += t_fd
        speed = f"{t_fd / t_ours:.1f}x" if t_ours and t_fd else ""
        fd_lines.append(
            f"| {PAPER_NAMES[s]} | {t_ours:.2f} | "
            f"{f'{t_fd:.2f}' if t_fd is not None else fd.get('status', 'not run')} | {speed} | "
            f"{fd.get('plan_length', '')} | {fd.get('makespan', '')} | {fd.get('expansions', '')} |"
            if t_ours is not None else f"| {PAPER_NAMES[s]} | {ours.get('status', '')} | | | | | |")
    fd_lines.append(f"| **sum** | **{sum_ours:.2f}** | **{sum_fd:.2f}** | "
                    f"**{(sum_fd / sum_ours) if sum_ours else 0:.1f}x** | | | |")

    measured = "\n".join([
        f"Measured on {machine()}, {time.strftime('%Y-%m-%d')}, with",
        f"`.venv/bin/python benchmarks/paper/run_paper.py --time-limit {args.time_limit:g}`.",
        "",
        tables_markdown(rows, configs),
        "### MAPM-LB-EC against Fast Downward on the same centralized task",
        "",
        *fd_lines,
        "",
        paper_tables(),
    ])
    readme = HERE / "README.md"
    write_section(readme, "results", measured, heading="# Reproducing the paper")
    print(f"wrote {readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
