"""Benchmark: the execution layer (routes + timed collision-free schedule) per scenario.

    .venv/bin/python benchmarks/execution/bench_execution.py [--no-warehouse]

One `actmap run` (MAPM-LB-EC, defaults) per shipped scenario and on the warehouse-size map of
benchmarks/scale (1000 x 1700 px, 4 robots); a row each: makespan in seconds, total wait, time
to build the schedule (routes + SIPP + segments, `report.json` times.schedule) next to the
whole run. Writes benchmarks/execution/README.md and the `execution` section of
benchmarks/README.md.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(REPO / "benchmarks"))
sys.path.insert(0, str(REPO / "benchmarks" / "scale"))

from report import machine, write_section  # noqa: E402


def run(scenario: Path, out: Path) -> dict:
    subprocess.run([sys.executable, "-m", "actmap", "run", str(scenario), "--out", str(out),
                    "--quiet"], check=False, stdout=subprocess.DEVNULL)
    return json.loads((out / "report.json").read_text())


def row(name: str, report: dict) -> str:
    robots = report["robots"]
    waits = [r["wait_s"] for r in robots.values() if r.get("wait_s") is not None]
    ok = "yes" if report["schedule_ok"] else f"no ({report['schedule_reason'][:60]})"
    makespan = f"{report['makespan_s']:.1f}" if report["makespan_s"] is not None else "-"
    return (f"| {name} | {len(report['config']['robots'])} | {report['goals']} | "
            f"{report['makespan']} | {makespan} | {sum(waits):.1f} | "
            f"{report['times']['schedule']:.3f} | {report['times']['total']:.2f} | {ok} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-warehouse", action="store_true")
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for scenario in sorted((REPO / "data" / "scenarios").glob("*.yaml")):
            rows.append(row(scenario.stem, run(scenario, work / scenario.stem)))
            print(rows[-1], flush=True)
        if not args.no_warehouse:
            import actmap.scenario  # noqa: F401  (bench_scale reads actmap.scenario)
            from bench_scale import write_warehouse

            (work / "warehouse").mkdir()
            scenario = write_warehouse(work / "warehouse", 14)
            rows.append(row("warehouse (1700 x 1000 px)", run(scenario, work / "wh")))
            print(rows[-1], flush=True)
    body = "\n".join([
        "## Execution: routes and the timed, collision-free schedule",
        "",
        f"Machine: {machine()}. Command: `.venv/bin/python benchmarks/execution/"
        "bench_execution.py`. MAPM-LB-EC with default speed 0.5 m/s and actuation time 1 s. "
        "Steps: the parallel plan's makespan (steps); makespan s: the schedule's (seconds); "
        "wait: all robots' wait segments summed; schedule s: building routes and schedule.",
        "",
        "| scenario | robots | goals | steps | makespan s | wait s | schedule s | run s | "
        "collision-free |",
        "|---|---|---|---|---|---|---|---|---|",
        *rows,
    ])
    write_section(HERE / "README.md", "execution", body, heading="# Execution benchmark")
    write_section(REPO / "benchmarks" / "README.md", "execution", body)


if __name__ == "__main__":
    main()
