"""Territories of the makespan strategy on the timed mixed fleets (issue 23): report.json's
``interleave`` and ``territories`` (fragments), the schedule's ``makespan_s``, the routing's
model makespan and the wall time of whole ``actmap run --strategy makespan`` processes, with
the routing's territory pass off (as before it) and on, and with a slack or a search weight
(``actmap.makespan.TERRITORIES``, ``TERRITORY_SLACK``, ``TERRITORY_WEIGHT``), all in one run,
variant after variant per scenario.

Usage: python benchmarks/makespan/bench_territories.py [--scenarios NAME ...] [--no-write]
       [--from-json]
Writes the ``makespan-territories`` section of benchmarks/makespan/README.md and
territories_results.json (``--from-json`` re-renders the section from that file).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT / "benchmarks"))
from report import machine, write_section  # noqa: E402

SCENARIOS = ("turtlebot3-mixed-3", "depot-mixed-3", "depot-mixed-5", "warehouse-mixed-4")
# (label, TERRITORIES, TERRITORY_SLACK, TERRITORY_WEIGHT)
VARIANTS = (
    ("off (before)", False, 0.0, 0.0),
    ("pass (default)", True, 0.0, 0.0),
    ("pass, slack 1 %", True, 0.01, 0.0),
    ("pass, weight 0.5", True, 0.0, 0.5),
)
RUN = (
    "import sys, actmap.makespan as m; "
    "m.TERRITORIES, m.TERRITORY_SLACK, m.TERRITORY_WEIGHT = {on}, {slack}, {weight}; "
    "from actmap.cli import run; sys.argv[0] = 'actmap'; sys.exit(run())"
)


def run(scenario: Path, variant: tuple[str, bool, float, float], out: Path) -> dict[str, Any]:
    _, on, slack, weight = variant
    code = RUN.format(on=on, slack=slack, weight=weight)
    t0 = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-c", code, "run", str(scenario), "--strategy", "makespan"]
        + ["--out", str(out)],
        capture_output=True,
        text=True,
    )
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        raise SystemExit(f"{scenario.name}: actmap run failed:\n{done.stderr[-2000:]}")
    report = json.loads((out / "report.json").read_text())
    routing = report["routing"]
    return {
        "interleave": report["interleave"],
        "fragments": {k: v["fragments"] for k, v in report["territories"].items()},
        "goals": sum(v["goals"] for v in report["territories"].values()),
        "makespan_s": report["makespan_s"],
        "model_s": routing["model_makespan_s"],
        "moves": routing.get("territory_moves", 0),
        "routing_s": routing["seconds"],
        "wall": wall,
    }


def table(rows: list[dict[str, Any]]) -> str:
    lines = [
        "| fleet | goals | variant | **interleave** | fragments (max; per robot) | makespan_s "
        "(x off) | routing model s | pass moves | routing s | wall s |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        base = row["variants"][0]["result"]["makespan_s"]
        for v in row["variants"]:
            r = v["result"]
            frag = r["fragments"]
            lines.append(
                f"| {row['scenario']} | {r['goals']} | {v['label']} | **{r['interleave']:.3f}** "
                f"| {max(frag.values())}; {', '.join(f'{k} {n}' for k, n in frag.items())} "
                f"| {r['makespan_s']:.0f} ({r['makespan_s'] / base:.3f}) | {r['model_s']:.0f} "
                f"| {r['moves']} | {r['routing_s']:.1f} | {r['wall']:.1f} |"
            )
    return "\n".join(lines)


NOTES = """\
Command: `python benchmarks/makespan/bench_territories.py` (every variant is a whole `actmap
run SCENARIO --strategy makespan` process, the default seconds objective; the variants set
`actmap.makespan.TERRITORIES`, `TERRITORY_SLACK`, `TERRITORY_WEIGHT` before the run; one run
each, the variants of a scenario back to back). The table above was measured on main with the
tree cover's rooted forest (`cpp/src/coverage/rooted_forest.cpp`) merged, on an otherwise
idle machine. The makespans, interleave and fragments do not depend on the load only as long
as the routing stops on its iterations well inside its wall cap: the annealing cools by the
larger of the iterations' and the wall clock's share, so on a loaded machine the search, and
with it the plan, changes (an earlier run beside pytest, load about 7: depot-mixed-3's routing
reached its 19.6 s cap in every variant and the pass had no time left).

- **off (before)**: the routing without the territory pass, as it was.
- **pass (default)**: after polishing, goals go one by one to the robot owning most of their
  8-neighbours when that strictly lowers the split pairs and no robot passes the routing's
  makespan (a goal alone when the robot's stops reach it, or swapped against one the other
  way when it has no room; else a stop inserted at its cheapest position). The routing's
  model makespan does not grow.
- **slack 1 %**: robots may grow to 1.01 x the makespan in the pass.
- **weight 0.5**: the search itself prices a split pair at half a mean edge cost beside the
  makespan (`MakespanOptions::territory_weight`), then the pass.

Issue 23's target is interleave <= 0.06 on the real maps of 1,000+ goals (depot-mixed-3,
depot-mixed-5, warehouse-mixed-4) while the mixed fleets' makespan targets (the `--mixed`
table above, re-measured in the same session: all four "met") still hold. **It is not met.**
With the default pass: warehouse-mixed-4 0.141 -> 0.083 (the mop's patches 61 -> 34, makespan
+0.4 %), depot-mixed-3 0.243 -> 0.222, depot-mixed-5 0.115 (0.271 before the rooted forest,
which is now its start; the pass finds one move there). The weight buys more (warehouse 0.054,
depot-mixed-3 0.099, depot-mixed-5 0.095, TurtleBot3 0.095) with makespan (warehouse +7.1 %,
depot-mixed-3 +1.0 %, 1,782 s, over its target of 1.4 x the dwell bound, 1,774 s), so it is
off by default. What is left interleaved is mostly the UV lamp's: its reach (line of sight,
metres) actuates goals from stands far from them, so its goals lie in strands through the
other robots' floors (8-37 fragments); and strands two or three goals wide where a slow
robot's route runs through another's area: no single-goal move dissolves them, and every
robot is at the makespan to within seconds, so handing a strand over needs another robot to
give back as much elsewhere. Region-level moves (whole fragments exchanged between robots,
the rooted forest as the mixed fleets' start) are what is left to try."""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS))
    parser.add_argument("--no-write", action="store_true")
    parser.add_argument("--from-json", action="store_true")
    args = parser.parse_args()
    results = HERE / "territories_results.json"
    if args.from_json:
        stored = json.loads(results.read_text())
        rows, where = stored["rows"], stored["machine"]
    else:
        rows = []
        with tempfile.TemporaryDirectory() as tmp:
            for name in args.scenarios:
                scenario = HERE / "scenarios" / f"{name}.yaml"
                row: dict[str, Any] = {"scenario": name, "variants": []}
                for i, variant in enumerate(VARIANTS):
                    result = run(scenario, variant, Path(tmp) / f"{name}-{i}")
                    print(name, variant[0], json.dumps(result), flush=True)
                    row["variants"].append({"label": variant[0], "result": result})
                rows.append(row)
        stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
        where = f"{machine()}; measured {stamp}"
    body = "\n".join(
        [
            "## Territories of the makespan strategy (`bench_territories.py`)",
            "",
            f"Machine: {where}.",
            "",
            table(rows),
            "",
            NOTES,
        ]
    )
    print(body)
    if args.no_write:
        return
    if not args.from_json:
        results.write_text(json.dumps({"machine": where, "rows": rows}, indent=1) + "\n")
    write_section(HERE / "README.md", "makespan-territories", body, heading="# Makespan benchmark")


if __name__ == "__main__":
    main()
