"""Benchmark: the ``makespan`` strategy against LB-EC and BC-EC, and each plan's gap to the
proven lower bound of its report.

Every run is its own ``actmap run`` process (as ``actmap bench`` does), timed wall to wall; the
three configurations of a problem run one after the other on the same machine. Targets
(issue 12):

- the paper's six problems: makespan no higher than the outside reference solver's (cheapest
  insertion, OR-Tools global-span routing over goal groups, OR-Tools TSP re-cover, covering
  LNS; 60 s per problem): CorridorH 276, CorridorL 215, ExtremH 290, ExtremL 245, MutExH 76,
  MutExL 56; each run within 3 x LB-EC's wall time;
- the real maps: makespan <= 0.8 x the better of LB-EC and BC-EC, or <= 1.05 x the bound where
  that is higher; plan length <= 1.1 x the better of the two.

Where is a large gap weak, the plan or the bound? The column "10x search" re-runs the routing
alone (in this process) with ten times the iterations and the time cap: when that does not lower
the makespan either, the search has converged and the bound is the likelier weak side.

Writes benchmarks/makespan/README.md (table and notes, between ``<!-- makespan:begin -->`` and
``<!-- makespan:end -->``), the same section of benchmarks/README.md, and results.json.

Usage: python benchmarks/makespan/bench_makespan.py [--scenarios NAME ...] [--warehouse]
       [--no-write] [--from-json]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))
from report import machine, write_section  # noqa: E402

HERE = Path(__file__).resolve().parent
SCENARIOS = ROOT / "data" / "scenarios"
PAPER = ("corridor-high", "corridor-low", "extremities-high", "extremities-low", "mutex-high",
         "mutex-low")
REAL = ("depot", "turtlebot3-world", "room-64", "maze-128")
# The outside reference's makespan / plan length on the paper's problems (issue 12).
REFERENCE = {"corridor-high": (276, 1222), "corridor-low": (215, 586),
             "extremities-high": (290, 2725), "extremities-low": (245, 1343),
             "mutex-high": (76, 623), "mutex-low": (56, 320)}
# benchmarks/scale's synthetic warehouse (1000 x 1700 px, 4 robots), spacing 12 px.
WAREHOUSE = "warehouse-4-robots"
CONFIGS = {"LB-EC": ["--strategy", "lb", "--costs", "am"],
           "BC-EC": ["--strategy", "bc", "--costs", "am"],
           "makespan": ["--strategy", "makespan"]}


def run(scenario: Path, config: str, workdir: Path) -> dict[str, Any]:
    out = workdir / f"{scenario.stem}-{config}"
    cmd = [sys.executable, "-m", "actmap", "run", str(scenario), *CONFIGS[config], "--out",
           str(out), "--quiet"]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed: {proc.stderr.strip()[-400:]}")
    report = json.loads((out / "report.json").read_text())
    return {"wall": wall, "valid": report["valid"], "makespan": report["makespan"],
            "length": report["plan_length"], "bounds": report["bounds"], "gap": report["gap"],
            "times": report["times"], "routing": report.get("routing")}


def longer_search(scenario: Path) -> int:
    """The routing alone with 10x its iterations and time cap (same seed)."""
    from actmap.makespan import route_min_makespan, routing_budget
    from actmap.mapm import _geometry, _silent
    from actmap.scenario import load_scenario

    grid = _geometry(load_scenario(scenario), _silent).grid
    seconds, iterations = routing_budget(grid)
    return route_min_makespan(grid, time_limit=10 * seconds,
                              max_iterations=10 * iterations).makespan


def measure(names: list[str], warehouse: bool) -> list[dict[str, Any]]:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        paths = [(name, SCENARIOS / f"{name}.yaml") for name in names]
        if warehouse:
            sys.path.insert(0, str(ROOT / "benchmarks" / "scale"))
            from bench_scale import write_warehouse

            paths.append((WAREHOUSE, write_warehouse(Path(tmp), 12)))
        for name, path in paths:
            row: dict[str, Any] = {"scenario": name}
            for config in CONFIGS:
                row[config] = run(path, config, Path(tmp))
                print(f"{name} {config}: makespan {row[config]['makespan']} length "
                      f"{row[config]['length']} wall {row[config]['wall']:.2f} s", flush=True)
            # Ten times the warehouse's search would take ten minutes: not run there.
            row["longer_search"] = None if name == WAREHOUSE else longer_search(path)
            rows.append(row | check(row))
    return rows


def check(row: dict[str, Any]) -> dict[str, Any]:
    name, ms, lb, bc = row["scenario"], row["makespan"], row["LB-EC"], row["BC-EC"]
    ratio = ms["wall"] / lb["wall"]
    if name in REFERENCE:
        ok = ms["makespan"] <= REFERENCE[name][0] and ratio <= 3.0
    else:
        best_mk = min(lb["makespan"], bc["makespan"])
        best_len = min(lb["length"], bc["length"])
        limit = max(0.8 * best_mk, 1.05 * ms["bounds"]["makespan"])
        ok = ms["makespan"] <= limit and ms["length"] <= 1.1 * best_len
    return {"wall_ratio": ratio, "target_met": bool(ok and ms["valid"])}


def table(rows: list[dict[str, Any]]) -> str:
    head = ("| problem | reference mk / len | LB-EC mk / len / s | BC-EC mk / len / s | "
            "**makespan** mk / len / s | x LB-EC time | bound mk | gap | 10x search | target |")
    lines = [head, "|" + "---|" * 10]
    for row in rows:
        ref = REFERENCE.get(row["scenario"])
        cells = [row["scenario"], f"{ref[0]} / {ref[1]}" if ref else "-"]
        for config in CONFIGS:
            r = row[config]
            text = f"{r['makespan']} / {r['length']} / {r['wall']:.2f}"
            cells.append(f"**{text}**" if config == "makespan" else text)
        ms = row["makespan"]
        cells += [f"{row['wall_ratio']:.2f}", str(ms["bounds"]["makespan"]), f"{ms['gap']:.2f}",
                  "-" if row["longer_search"] is None else str(row["longer_search"]),
                  "met" if row["target_met"] else "**missed**"]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


NOTES = """\
Targets: on the paper's problems makespan <= the reference and wall time <= 3 x LB-EC's; on the
real maps makespan <= 0.8 x min(LB-EC, BC-EC) (or <= 1.05 x the bound where that is higher) and
length <= 1.1 x min(LB-EC, BC-EC). Wall times are whole `actmap run` processes (interpreter
start, imports, the bound's LP in its own thread) on a machine shared with other jobs, so they
vary by some tenths of a second between runs; the makespans do not (the search is bounded by
iterations, deterministic).

Gap = makespan / proven lower bound (report.json `bounds`, `actmap.bounds`: an LP over stop
covers with layered walks, or the farthest goal). Which side is weak where the gap is large?
"10x search" re-runs the routing with ten times its budget. On the paper's problems it changes
the makespan by at most one step, and the outside reference (60 s per problem) ends at the same
makespans: there the plans are near what search finds and the bound is the weak side. The LP
prices a robot's walk as one navigation per distinct cell it stands on or passes, layer by
layer; it cannot see that a robot covering two far-apart regions must walk between them, which
is most of a coverage tour on the long maps (ExtremH, depot, maze-128). On maze-128 (and by a
few steps on depot and room-64) the longer search does find lower makespans (247 vs 269): there
the plan is weak too, and the default budget (kept so that a run stays within about 2x
LB-EC's wall time) is what limits it.

The warehouse row (`--warehouse`: benchmarks/scale's map, 7,075 goals, 4 robots) is the one
run where the search stops on its wall-time cap (60 s) rather than its iterations, and where
the native planner needs about twice LB-EC's time on the routed tasks, so that run takes
about 4x LB-EC's wall time and is not deterministic. Its LP (over 150,000 non-zeros) is not
solved, so its bound is the farthest goal alone and its gap says little. The bound's LP takes
up to ~2 s (ExtremH), more than a small run's own planning; it runs in a thread beside
the run from the waypoint grid on, and `times.bounds` in report.json gives its wall time.
A run without `--warehouse` keeps the committed warehouse row as it was measured (the one in
the table: earlier on 2026-12-15, before the schedule's speed-up and the bound's early start,
on a loaded machine); the other rows are from the latest run.
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenarios", nargs="*", default=[*PAPER, *REAL])
    parser.add_argument("--warehouse", action="store_true",
                        help="also the warehouse of benchmarks/scale (about 5 minutes)")
    parser.add_argument("--no-write", action="store_true")
    parser.add_argument("--from-json", action="store_true",
                        help="re-render the tables from results.json without running")
    args = parser.parse_args()
    if args.from_json:
        rows = json.loads((HERE / "results.json").read_text())
    else:
        rows = measure(args.scenarios, args.warehouse)
        # Rows of problems not measured this time are kept from results.json.
        path = HERE / "results.json"
        old = json.loads(path.read_text()) if path.exists() else []
        fresh = {r["scenario"] for r in rows}
        order = [*PAPER, *REAL, WAREHOUSE]
        rows = sorted([r for r in old if r["scenario"] not in fresh] + rows,
                      key=lambda r: order.index(r["scenario"]) if r["scenario"] in order else 99)
    body = "\n".join([
        "## Makespan strategy and lower bounds (`python benchmarks/makespan/bench_makespan.py`)",
        "", f"Machine: {machine()}.", "", table(rows), "", NOTES])
    print(body)
    if args.no_write:
        return
    if not args.from_json:
        (HERE / "results.json").write_text(json.dumps(rows, indent=2) + "\n")
    write_section(HERE / "README.md", "makespan", body, heading="# Makespan benchmark")
    write_section(ROOT / "benchmarks" / "README.md", "makespan", body)


if __name__ == "__main__":
    main()
