"""Benchmark: ``actmap replan`` after a robot failure at 40 % of the makespan (issue 25).

For each scenario: the original run (``plan_scenario`` with an output folder); at T = 0.4 x its
makespan the robot with the most goals still ahead of it fails (``--without``); then

- ``replan`` (read the folder, the robots' poses at T, plan the remaining goals, write the new
  folder), timed wall to wall; its report's ``continues.mode`` says whether the incremental
  repair ran ("repair") or the whole pipeline ("full");
- a fresh run of the same remaining task (``plan_scenario`` on the same remaining scenario,
  with an output folder), timed the same way, in the same process;
- the two interleaved ``REPEATS`` times (replan, fresh, replan, fresh, ...): the median of
  each is reported (the machine is shared);
- ``replan --at 0`` against the original makespan.

Checked here, independently of the module: every goal the original schedule actuates that no
segment ending by T actuated is actuated by the replanned schedule, unless the robots left
cannot reach it (then it is in the new report's unfeasible goals, counted in "lost"); the new
schedule is collision-free (schedule_ok). Targets: replanned makespan <= 1.1 x the fresh run's,
replan wall time <= 50 % of the fresh run's, ``--at 0`` within 1 % of the original makespan.

Scenarios: the shipped fleets (data/scenarios/*.yaml with two or more robots, the mixed fleets
of benchmarks/makespan/scenarios) and the 20-robot warehouse of benchmarks/scale.

Writes the table into benchmarks/replan/README.md (between ``<!-- replan:begin -->`` and
``<!-- replan:end -->``) and results.json beside it; ``--scenarios`` runs a subset without
writing.

Usage: python benchmarks/replan/bench_replan.py [--scenarios NAME ...] [--no-write]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from actmap import ReplanError, load_scenario, plan_scenario
from actmap.plan_state import read_plan_state
from actmap.replan import remaining_scenario, replan, resume_point

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT / "benchmarks"))
from report import machine, write_section  # noqa: E402

FRACTION = 0.4
REPEATS = 3


def scenarios() -> list[Path]:
    shipped = [p for p in sorted((ROOT / "data" / "scenarios").glob("*.yaml"))]
    fleets = [p for p in shipped if len(load_scenario(p).robots) >= 2]
    mixed = sorted((ROOT / "benchmarks" / "makespan" / "scenarios").glob("*mixed*.yaml"))
    return [*fleets, *mixed, ROOT / "benchmarks" / "scale" / "scenarios" / "warehouse-20.yaml"]


def _actuated(schedule: dict[str, Any]) -> set[str]:
    return {g for segs in schedule["robots"].values() for s in segs for g in s["goals"]}


def measure(path: Path, work: Path) -> dict[str, Any]:
    orig = work / "orig"
    t0 = time.perf_counter()
    first = plan_scenario(path, out_dir=orig)
    orig_wall = time.perf_counter() - t0
    row: dict[str, Any] = {"scenario": path.stem, "robots": len(first.scenario.robots)}
    if not first.valid or not first.report["schedule_ok"]:
        row["error"] = "the original run has no valid schedule"
        return row
    schedule = json.loads((orig / "schedule.json").read_text())
    makespan = float(schedule["makespan_s"])
    at = FRACTION * makespan
    ahead = {
        robot: sum(len(s["goals"]) for s in segs if s["kind"] == "actuate" and s["t1"] > at)
        for robot, segs in schedule["robots"].items()
    }
    failed = max(ahead, key=lambda r: (ahead[r], r))
    done = {
        g
        for segs in schedule["robots"].values()
        for s in segs
        if s["kind"] == "actuate" and s["t1"] <= at
        for g in s["goals"]
    }
    remaining = _actuated(schedule) - done

    state = read_plan_state(orig)
    task = remaining_scenario(state, resume_point(state, at=at), [failed])
    replan_walls, fresh_walls = [], []
    try:
        replan(orig, work / "probe", at=at, without=[failed])
    except ReplanError as err:  # a run replan does not continue (capabilities)
        row["error"] = f"replan: {err}".replace(str(orig), "the run")
        return row
    for k in range(REPEATS):
        t0 = time.perf_counter()
        again = replan(orig, work / f"replan{k}", at=at, without=[failed])
        replan_walls.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        fresh = plan_scenario(task, out_dir=work / f"fresh{k}")
        fresh_walls.append(time.perf_counter() - t0)
    replan_wall = statistics.median(replan_walls)
    fresh_wall = statistics.median(fresh_walls)
    at_zero = replan(orig, work / "zero", at=0)

    new_schedule = json.loads((work / "replan0" / "schedule.json").read_text())
    unfeasible = set(again.report["unfeasible_goals"])
    missed = remaining - unfeasible - _actuated(new_schedule)
    replanned = again.report["makespan_s"]
    fresh_s = fresh.report["makespan_s"]
    row |= {
        "makespan_s": makespan,
        "at_s": at,
        "failed": failed,
        "remaining": len(remaining),
        "lost": len(remaining & unfeasible),
        "missed": len(missed),
        "valid": bool(again.valid and again.report["schedule_ok"]),
        "mode": again.report["continues"]["mode"],
        "at_zero_mode": at_zero.report["continues"]["mode"],
        "replan_makespan_s": replanned,
        "fresh_makespan_s": fresh_s,
        "makespan_ratio": (replanned / fresh_s) if fresh_s else 1.0,
        "replan_wall_s": replan_wall,
        "fresh_wall_s": fresh_wall,
        "original_wall_s": orig_wall,
        "wall_ratio": replan_wall / fresh_wall,
        "at_zero_ratio": at_zero.report["makespan_s"] / makespan if makespan else 1.0,
    }
    return row


def table(rows: list[dict[str, Any]]) -> str:
    head = (
        "| scenario | robots | makespan s | T s | failed | goals left | lost | missed | valid "
        "| mode | replan s | fresh s | ratio | replan wall s | fresh wall s | wall ratio "
        "| original wall s | at 0 / original |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
    )
    lines = []
    for r in rows:
        if "error" in r:
            lines.append(f"| {r['scenario']} | {r['robots']} | {r['error']} |" + " |" * 16)
            continue
        lines.append(
            f"| {r['scenario']} | {r['robots']} | {r['makespan_s']:.1f} | {r['at_s']:.1f} "
            f"| {r['failed']} | {r['remaining']} | {r['lost']} | {r['missed']} "
            f"| {'yes' if r['valid'] else 'NO'} | {r['mode']} | {r['replan_makespan_s']:.1f} "
            f"| {r['fresh_makespan_s']:.1f} | {r['makespan_ratio']:.3f} "
            f"| {r['replan_wall_s']:.2f} | {r['fresh_wall_s']:.2f} | {r['wall_ratio']:.2f} "
            f"| {r['original_wall_s']:.2f} | {r['at_zero_ratio']:.4f} |"
        )
    return head + "\n".join(lines) + "\n"


def verdict(rows: list[dict[str, Any]]) -> str:
    ok = [r for r in rows if "error" not in r]
    if not ok:
        return "No scenario measured.\n"
    makespan = sum(r["makespan_ratio"] <= 1.1 for r in ok)
    wall = sum(r["wall_ratio"] <= 0.5 for r in ok)
    zero = sum(abs(r["at_zero_ratio"] - 1) <= 0.01 for r in ok)
    covered = sum(r["missed"] == 0 and r["valid"] for r in ok)
    repaired = sum(r["mode"] == "repair" for r in ok)
    zero_repaired = sum(r["at_zero_mode"] == "repair" for r in ok)
    vs_original = sum(r["replan_wall_s"] <= 0.5 * r["original_wall_s"] for r in ok)
    n = len(ok)
    return (
        f"- every remaining goal covered (or reported unreachable by the robots left), valid "
        f"collision-free schedule: {covered} / {n}\n"
        f"- replanned makespan <= 1.1 x the fresh run of the remaining task: {makespan} / {n}\n"
        f"- replan wall time <= 50 % of the fresh run of the remaining task: {wall} / {n}\n"
        f"- (replan wall time <= 50 % of the original full run: {vs_original} / {n})\n"
        f"- replan --at 0 within 1 % of the original makespan: {zero} / {n}\n"
        f"- replans by the incremental repair (the rest by the whole pipeline): {repaired} / {n} "
        f"(--at 0: {zero_repaired} / {n})\n"
    )


NOTES = """
**How replan plans** (`continues.mode`): "repair" keeps the continuing robots' remaining
stops in order, inserts the failed robot's goals where they raise the makespan least (the
routing's seconds model), relocates stops off the robot that ends last for a bounded time,
validates the merged plan with the independent validator and times it with the schedule
planner (the run's own priority order first, one more order polished instead of a run's
four); cheap lower bounds only. "full" is the whole pipeline (robots added, no plan.txt, a
plan that would not stand). A run with capabilities is refused by replan (a ReplanError: what
is done is per (goal, capability), which the schedule does not record): depot-zones' row.

**Where a fresh run of the remaining task spends its wall time** (report.json `times`, one run
each while the machine was shared): corridor-high 0.19 s: task generation 0.05, write 0.05,
schedule 0.03, validation 0.02, geometry 0.02, planning 0.01 (the LP bound, 0.09, beside);
depot-mixed-5 2.1 s: schedule 1.0, LP bound 1.7 beside (0.5 s waited for), write 0.2,
planning and stop re-ordering 0.2; warehouse-20 20.5 s: schedule 14.5, write 2.3, geometry 1.9,
planning and stop re-ordering 1.5, validation and parallelisation 0.5. The repair leaves out
the assignment, the robots' searches, the stop re-ordering and the LP bound, polishes fewer
schedule orders, and adds reading the run (report, schedule, plan.txt, map: 0.05-0.3 s) and
the repair itself (0.02-1 s, its relocation at least 0.5 s when a robot failed). What both
pay is most of the time on the small tasks: geometry (the remaining task's actuation maps and
grid, twice for a team with line of sight: its report's disk twins), validation and
parallelisation, the timed schedule, and writing the folder (PDDL, plans, routes, Nav2
graphs, RMF tasks, map.png, report.html).

**So the 50 % target is met only where the fresh run's own search, LP bound or schedule
polishing is a large share of its time** (the extremities, depot-mixed-5 close). The runs use
the default strategy (LB), whose assignment and searches are cheap; on the small tasks the
shared stages and the writing are most of a fresh run, and the repair's relocation (0.5 s at
least) can make it slower. On warehouse-20 the first collision-free schedule itself dominates
(over 10 s of either run). Meeting the target there needs a cheaper schedule for a repair
(timing only the robots whose routes changed against the others' timed paths as fixed
reservations), a change to cpp/src/execution/schedule_planner.cpp that is not made.

**Makespan**: within 1.1 x the fresh run's on every row but warehouse-20 (1.1007: the
original plan ends 712 s after T, a fresh plan of the remaining task 620 s after it; keeping
the 19 routes and moving single stops off the robot that ends last reaches 683 s, where the
relocation finds no further move among its candidates; a wider search in it, tried, ran into
its time budget and ended at 706 s), often below it elsewhere (the relocation balances the
team left by seconds, which LB's goal counts do not).

Wall times are the medians of 3 interleaved runs (replan, fresh, replan, ...) in one process,
on a 2-core machine shared with four other sessions building and testing: sub-second figures
vary by tens of per cent. "original wall s" is the full run's wall time, for scale. "lost":
goals only the failed robot could reach (unfeasible for the robots left, reported in the new
report's unfeasible_goals). "missed": remaining goals neither actuated nor reported unreachable
(must be 0).
"""


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", nargs="+", metavar="NAME", help="a subset (by stem)")
    parser.add_argument("--no-write", action="store_true")
    parser.add_argument(
        "--from-results",
        action="store_true",
        help="write the table again from results.json (its notes changed), measuring nothing",
    )
    args = parser.parse_args(argv)
    paths = scenarios()
    if args.scenarios:
        paths = [p for p in paths if p.stem in args.scenarios]
    rows = []
    if args.from_results:
        rows = json.loads((HERE / "results.json").read_text())
    else:
        with tempfile.TemporaryDirectory() as tmp:
            for path in paths:
                print(f"{path.stem} ...", file=sys.stderr, flush=True)
                rows.append(measure(path, Path(tmp) / path.stem))
                print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
    body = (
        f"Failure of the robot with the most goals ahead at {FRACTION:.0%} of the makespan; "
        f"{machine()}.\n\n" + table(rows) + "\n" + verdict(rows) + NOTES
    )
    print(body)
    if not args.no_write and not args.scenarios:
        write_section(HERE / "README.md", "replan", body, heading="# Replan benchmark")
        if not args.from_results:
            (HERE / "results.json").write_text(json.dumps(rows, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
