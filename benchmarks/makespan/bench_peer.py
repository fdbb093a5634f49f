"""The OR-Tools peer beside actmap's min-makespan routing (``bench_makespan.py --peer ortools``).

Per instance, in one process: ``actmap.plan_scenario(..., strategy="makespan")`` (the seconds
objective, the default), then OR-Tools on the same task (``peer_task.build_peer_task`` from that
run's own waypoint grid and timing) with two search limits: the seconds actmap's routing took
in that run, and the routing's wall cap (``actmap.makespan.routing_budget``: what actmap is
allowed). Both sides run one thread. Figures (seconds; moves on the MCPP grids):

- actmap routing: the routing's own model makespan (report.json ``routing.makespan_s``: drive
  between cell centres, stops and actuations, to a finish; no waits), and its own seconds;
- actmap schedule: the timed, deconflicted schedule's ``makespan_s`` (pixel paths, waits);
- peer: the largest robot cost of OR-Tools' routes in the same model (``peer_task.route_cost``,
  which also prices actmap's routes: the row's "same model" says whether it gives actmap's own
  route costs), its search seconds and the model build (Dijkstra matrices, OR-Tools model).

Instances: the timed mixed fleets of benchmarks/makespan/scenarios and MCPP-style grids made
by benchmarks/routing/mcpp_instances.py's generators (``SMALL`` here, and that benchmark's
own), all with closed tours (``finish: start``). A task whose matrices
exceed ``ortools_peer.MATRIX_LIMIT`` is skipped, and the row says so.

Results go to peer_results.json (merged by instance name) and the README section
``makespan-peer``; a run without ``--peer`` does not touch either.
"""

from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(ROOT / "benchmarks" / "routing"))
from mcpp_instances import INSTANCES, floor, maze, rooms, write_instance  # noqa: E402
from peer_task import PeerTask, build_peer_task, route_cost  # noqa: E402

RESULTS = HERE / "peer_results.json"
MIXED_DIR = HERE / "scenarios"
MIXED = ("turtlebot3-mixed-3", "depot-mixed-3", "depot-mixed-5", "warehouse-mixed-4")
# Smaller grids of the same kinds as benchmarks/routing's (same generators, 450-810 cells,
# 4 robots), within what OR-Tools' min-max search answers in seconds; then the routing
# benchmark's own smaller ones and one beyond the matrix limit.
SMALL = {
    "floor-24-4": lambda: (floor(26, 0.1, 1), 4),
    "maze-15-4": lambda: (maze(15, 2), 4),
    "rooms-32-4": lambda: (rooms(33, 8, 3), 4),
}
MCPP = (*SMALL, "floor-56-4", "maze-33-8", "rooms-128-16")
PEER_INSTANCES = (*MIXED, *MCPP)


def scenario_path(name: str, work: Path) -> Path:
    if name in MIXED:
        return MIXED_DIR / f"{name}.yaml"
    free, robots = (SMALL.get(name) or INSTANCES[name])()
    return write_instance(work, name, free, robots, closed=True)


def actmap_model_check(task: PeerTask, routing: Any) -> int:
    """The largest difference (routing units) between actmap's own route costs and the peer
    model's price of the same routes: 0 when both price the same task alike."""
    worst = 0
    for r, route in enumerate(routing.routes):
        stops = [(cell, list(goals)) for cell, goals in route.stops]
        own = route.steps if route.seconds is None else int(round(route.seconds * 1000))
        worst = max(worst, abs(route_cost(task, r, stops) - own))
    return worst


def measure_one(name: str, work: Path) -> dict[str, Any]:
    import actmap
    import ortools_peer
    from actmap.makespan import routing_budget, routing_timing

    path = scenario_path(name, work)
    t0 = time.perf_counter()
    result = actmap.plan_scenario(path, strategy="makespan")
    run_wall = time.perf_counter() - t0
    report = result.report
    routing = result.goal_assignment.routing
    assert routing is not None and routing.objective == "seconds"
    geo = result.geometry
    timing = routing_timing(
        geo.robots, geo.occupancy.resolution, result.config.objective, grid=geo.grid
    )
    task = build_peer_task(geo.grid, timing)
    cap, _ = routing_budget(geo.grid, True)
    own_s = float(report["routing"]["seconds"])
    row: dict[str, Any] = {
        "instance": name,
        "goals": len(task.goal_cells),
        "robots": len(task.robots),
        "robot_classes": len(task.classes),
        "stands": int(sum(len(set(s[s >= 0].tolist())) for s in task.stands)),
        "actmap": {
            "valid": bool(report["valid"]),
            "routing_makespan_s": float(report["routing"]["makespan_s"]),
            "routing_s": own_s,
            "iterations": report["routing"].get("iterations"),
            "makespan_s": report.get("makespan_s"),
            "run_wall_s": run_wall,
            "model_check": actmap_model_check(task, routing),
        },
        "peer": {},
    }
    del result
    for label, limit, cap_search in runs_of(own_s, cap):
        run = ortools_peer.solve(task, limit, cap_search)
        row["peer"][label] = run.summary()
        print(
            f"{name} peer ({label}, {limit:.1f} s): {run.status} makespan {run.makespan} "
            f"build {run.build_s:.1f} s solve {run.solve_s:.1f} s",
            flush=True,
        )
        if run.status.startswith("skipped"):
            break
    return row


def runs_of(own_s: float, cap: float) -> tuple[tuple[str, float, bool], ...]:
    """The peer's solves of an instance: (label, search limit, cap search)."""
    return (
        ("same_seconds", max(own_s, 0.1), True),
        ("cap", cap, True),
        ("cap_span_only", cap, False),
    )


def measure(names: list[str]) -> list[dict[str, Any]]:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            row = measure_one(name, Path(tmp))
            a = row["actmap"]
            print(
                f"{name}: {row['goals']} goals, actmap routing {a['routing_makespan_s']:.1f} s "
                f"in {a['routing_s']:.2f} s, schedule {a['makespan_s']}",
                flush=True,
            )
            rows.append(row)
    return rows


def merge(stored: list[dict[str, Any]], fresh: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The stored rows with the fresh ones replacing those of the same instance, in the
    benchmark's order."""
    names = {r["instance"] for r in fresh}
    rows = [r for r in stored if r["instance"] not in names] + fresh
    order = list(PEER_INSTANCES)
    return sorted(rows, key=lambda r: order.index(r["instance"]) if r["instance"] in order else 99)


def load(path: Path = RESULTS) -> dict[str, Any]:
    return json.loads(path.read_text()) if path.exists() else {"rows": []}


def _peer_cell(run: dict[str, Any] | None, actmap_s: float) -> list[str]:
    if not run:
        return ["-", "-", "-"]
    if run["status"].startswith("skipped"):
        return [run["status"], "-", "-"]
    limit = f"{run['time_limit']:.1f}"
    if run["makespan"] is None:
        return [f"{run['status']} ({limit} s)", "-", f"{run['build_s']:.1f} + {run['solve_s']:.1f}"]
    return [
        f"{run['makespan']:.0f} ({limit} s)",
        f"{run['makespan'] / actmap_s:.2f}",
        f"{run['build_s']:.1f} + {run['solve_s']:.1f}",
    ]


def cells_bound(row: dict[str, Any]) -> int:
    """An MCPP grid's obvious bound in moves: every cell but the robots' starts is entered, one
    move each, so some robot enters at least ceil((cells - robots) / robots) of them."""
    return -(-(row["goals"] - row["robots"]) // row["robots"])


def table(rows: list[dict[str, Any]]) -> str:
    head = (
        "| instance | goals / robots (classes) | actmap routing s (model) / its s | "
        "actmap schedule makespan_s | cells bound | same model | peer at actmap's s (limit) | "
        "x actmap | "
        "peer build + search s | peer at actmap's cap (limit) | x actmap | "
        "peer build + search s | span only at the cap | x actmap | build + search s |"
    )
    lines = [head, "|" + "---|" * 15]
    for row in rows:
        a = row["actmap"]
        cells = [
            row["instance"],
            f"{row['goals']} / {row['robots']} ({row['robot_classes']})",
            f"{a['routing_makespan_s']:.0f} / {a['routing_s']:.2f}",
            "-" if a["makespan_s"] is None else f"{a['makespan_s']:.0f}",
            str(cells_bound(row)) if row["instance"] in MCPP else "-",
            "yes" if a["model_check"] == 0 else f"**NO** ({a['model_check']})",
        ]
        for label in ("same_seconds", "cap", "cap_span_only"):
            cells += _peer_cell(row["peer"].get(label), a["routing_makespan_s"])
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


NOTES = """\
Like with like: each row is one run, in one process, instance by instance: actmap plans it
(`plan_scenario`, `--strategy makespan`, the seconds objective), then the peer is given the same
task taken from that run's own waypoint grid and timing: the same feasible goals, each robot's
cell graph, start and `finish`, edge times (the distance between the two cells' centre pixels
at the robot's speed, in integer milliseconds as actmap's routing has them), stop time per stop
and actuation time per goal; a goal only to the robots that can actuate it (OR-Tools' allowed
vehicles). Both sides use one thread (OR-Tools' routing search is sequential, and so is
actmap's routing).

- **actmap routing s (model) / its s**: the makespan of actmap's routes in the routing's own
  cost model (report.json `routing.makespan_s`: travel between cell centres, stops, actuations,
  to the finish; no waits for other robots), and the routing stage's own wall seconds
  (`routing.seconds`, distance rows included).
- **actmap schedule makespan_s**: the same run's timed, deconflicted schedule (pixel paths
  to stands within reach, waits for other robots): what a fleet would take. It is not
  comparable with the peer's number, which has no schedule; it is here to show how far the
  routing's model is from the schedule.
- **cells bound** (MCPP grids only): ceil((cells - robots) / robots), computed here from the
  instance (every cell but the starts must be entered, one move each): the yardstick both
  sides' makespans can be held against.
- **same model**: `peer_task.route_cost` prices actmap's routes stop by stop; "yes" when it
  gives exactly actmap's own route costs for every robot (else the largest difference, in ms).
  The peer's routes are priced by the same function, and that price is checked against
  OR-Tools' own cumul at each route's end.
- **peer at actmap's s**: OR-Tools' makespan in that model (cap search, below) when its search
  is limited to the seconds actmap's routing took in the same run; **peer at actmap's cap**:
  limited to the routing's wall cap (`actmap.makespan.routing_budget`: the time actmap is
  allowed; actmap stops on its iteration budget before it); **span only at the cap**: the
  plain formulation under the cap's limit (below). **x actmap** is the peer's makespan over
  actmap's routing makespan (> 1: actmap's routes are shorter; < 1 marks an instance where
  actmap's routing is the weak side, one to look at). **build + search s**: the cost
  matrices (Dijkstra from every stand) outside the limit, then the search inside it (OR-Tools
  models included); wall time against actmap's routing seconds, which include its own
  distance rows.

The peer model (`peer_task.py`): one node per feasible goal, per robot a fixed stand per goal
(the cell of its greedy set cover over its reach pairs), so a routing solver that visits fixed
nodes can take the task; consecutive goals at one stand share a stop. On the MCPP grids (point
robots: a goal's only stand is its own cell) the reduction is exact. On the mixed fleets it
fixes stops beforehand (the UV lamp's 2 m reach, the robots' footprints), which actmap chooses
in its search; every peer solution is still a solution of actmap's task, priced the same.
Min-max (`ortools_peer.solve`): the time dimension's global span cost (coefficient 100) over
summed arc costs, first solution PARALLEL_CHEAPEST_INSERTION, then GUIDED_LOCAL_SEARCH. Alone
("span only at the cap") that search stalls on grids: the first solution gives one robot most
of the floor, and moving one cell out of the longest tour rarely shortens it, so GLS's moves
see a plateau. The peer's main columns therefore add a cap on every route's time (the
dimension's capacity), lowered by bisection between the farthest goal's round trip and the
uncapped first solution (each probe a first solution under the cap, made without the span
cost, whose filter slows OR-Tools' insertion heuristics several times; one not found within
4x the uncapped first solution's time counts as too low), and spend the last 40 % of the
limit on GLS with the span cost under the best cap. All of it is inside the limit but the
first cost matrices (the build column). Where no first solution came within the limit, the
row says so. Instances whose cost matrices (nodes^2 x robot classes; identical robots share
one) exceed 4e7 entries are skipped, and the row says so: no number is given for them.

MCPP-style grids (benchmarks/routing/mcpp_instances.py): point robots, 4-connected, 1 m cells
at 1 m/s, no dwell, closed tours (`finish: start`): seconds are moves. The machine is shared
with other engineers' builds and tests (2 cores), so the wall times are noisy, and they set
the peer's first limit. actmap's routing makespans are deterministic where it stops on its
iterations (a routing time at its wall cap, about 20 s, means it stopped on the clock
instead); OR-Tools' depend on how far its search gets in its wall-clock limit, so they vary
with the load.
"""


def section(stored: dict[str, Any]) -> str:
    """The README section of the peer's stored results."""
    rows = stored.get("rows", [])
    version = next(
        (run["version"] for r in rows for run in r["peer"].values() if run.get("version")), "?"
    )
    return "\n".join(
        [
            "## OR-Tools peer of the routing (`bench_makespan.py --peer ortools`)",
            "",
            f"Machine: {stored.get('machine', '?')}; measured {stored.get('measured', '?')}"
            + (f" (load average after the run {stored['load']})" if "load" in stored else "")
            + f"; OR-Tools {version}. Makespans in seconds of the routing's cost model.",
            "",
            table(rows) if rows else "Not measured.",
            "",
            NOTES,
        ]
    )
