"""``actmap progress OUT_DIR --at T``: what a run has done by T and what remains, per robot.

From the run's schedule (actmap.plan_state): per robot its goals done (stops ended by T) and
remaining, the floor area of each (a goal's area is the free pixels of its cell, as report.json's
``area_m2`` counts them), its position at T and its ETA (the end of its schedule), and the
team's totals. ``progress.json``::

    {"out": OUT_DIR, "at_s": T, "goals_done_before": n, "makespan_s": ...,
     "eta_s": seconds left for the team,
     "robots": {"r1": {"goals_done": 3, "goals_remaining": 5, "area_done_m2": ...,
                       "area_remaining_m2": ..., "eta_s": ..., "remaining_s": ...,
                       "pose": [x, y], "state": "navigate" | "actuate" | "wait" | "done"}},
     "total": {"goals_done": ..., "goals_remaining": ..., "area_done_m2": ...,
               "area_remaining_m2": ...}}

A robot's goals count once each (done: in a stop that ended by T; remaining: in a later stop
and not done). In a run with capabilities each robot and the total also count its (goal,
capability) units (``units_done``, ``units_remaining``; ``actmap.unit_progress``): a goal a
robot mops and doses at one stop is one goal and two units.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from .names import pddl_name
from .output_dir import record_output_file
from .plan_state import PlanState, checked_time, read_plan_state
from .unit_progress import plan_units, units_served

__all__ = ["goal_areas_m2", "progress_at", "progress_table", "write_progress"]


def goal_areas_m2(state: PlanState) -> dict[str, float]:
    """Each goal's floor area (m2): the free pixels of the cell holding its centre pixel
    (report.json's ``waypoints``)."""
    occupancy = state.scenario.load_map()
    free = ~np.asarray(occupancy.occupied, dtype=bool)
    s = int(state.report["config"]["waypoint_spacing"])
    pixel = float(occupancy.resolution) ** 2
    out = {}
    for name, (row, col) in state.report["waypoints"].items():
        r0, c0 = (int(row) // s) * s, (int(col) // s) * s
        out[name] = float(free[r0 : r0 + s, c0 : c0 + s].sum()) * pixel
    return out


def _state_of(segments: Any, at: float) -> str:
    for seg in segments:
        if float(seg["t0"]) <= at < float(seg["t1"]):
            return str(seg["kind"])
    return "done"


def progress_at(state: PlanState, at: Any) -> dict[str, Any]:
    """The content of progress.json (module docstring)."""
    t = checked_time(at)
    areas = goal_areas_m2(state)
    # A goal counts once per robot: a stop lists a goal once per unit it serves there (a run
    # with capabilities), and a goal done stays done when a later stop passes it again.
    done = {r: set(goals) for r, goals in state.done_at(t).items()}
    remaining = {r: set(goals) - done[r] for r, goals in state.remaining_at(t).items()}
    units = plan_units(state.folder / "plan.txt") if state.uses_capabilities else None
    served = units_served(state.schedule, units, at=t) if units is not None else frozenset()
    robots: dict[str, Any] = {}
    for robot, segments in state.schedule.items():
        eta = float(segments[-1]["t1"]) if segments else 0.0
        pose = state.pose_at(robot, t)
        robots[robot] = {
            "goals_done": len(done[robot]),
            "goals_remaining": len(remaining[robot]),
            "area_done_m2": sum(areas.get(g, 0.0) for g in done[robot]),
            "area_remaining_m2": sum(areas.get(g, 0.0) for g in remaining[robot]),
            "eta_s": eta,
            "remaining_s": max(0.0, eta - t),
            "pose": list(pose) if pose is not None else None,
            "state": _state_of(segments, t),
        }
        if units is not None:
            mine = set(units.get(pddl_name(robot), ()))
            robots[robot]["units_done"] = len(mine & served)
            robots[robot]["units_remaining"] = len(mine - served)
    keys = ["goals_done", "goals_remaining", "area_done_m2", "area_remaining_m2"]
    total = {key: sum(r[key] for r in robots.values()) for key in keys}
    if units is not None:
        total |= {k: sum(r[k] for r in robots.values()) for k in ("units_done", "units_remaining")}
    return {
        "out": str(state.folder),
        "at_s": t,
        # A replanned run: the goals done before it began (not in the counts above).
        "goals_done_before": len(state.done_before),
        "makespan_s": state.makespan_s,
        "eta_s": max(0.0, state.makespan_s - t),
        "robots": robots,
        "total": total,
    }


def progress_table(progress: Mapping[str, Any]) -> str:
    """The progress as a text table (one line per robot, then the team)."""
    head = f"{'robot':<16} {'done':>5} {'left':>5} {'area done':>10} {'area left':>10} "
    head += f"{'ETA s':>9} {'state':<8}"
    lines = [f"at {progress['at_s']:.1f} s of {progress['makespan_s']:.1f} s", head]
    for name, r in progress["robots"].items():
        lines.append(
            f"{name:<16} {r['goals_done']:>5} {r['goals_remaining']:>5} "
            f"{r['area_done_m2']:>8.1f}m2 {r['area_remaining_m2']:>8.1f}m2 "
            f"{r['eta_s']:>9.1f} {r['state']:<8}"
        )
    t = progress["total"]
    lines.append(
        f"{'team':<16} {t['goals_done']:>5} {t['goals_remaining']:>5} "
        f"{t['area_done_m2']:>8.1f}m2 {t['area_remaining_m2']:>8.1f}m2 "
        f"{progress['makespan_s']:>9.1f}"
    )
    return "\n".join(lines) + "\n"


def write_progress(out_dir: str | Path, at: Any) -> dict[str, Any]:
    """Reads the run in ``out_dir``, writes ``out_dir/progress.json`` (atomically: a reader
    never sees half of it) and returns its content."""
    state = read_plan_state(out_dir)
    progress = progress_at(state, at)
    path = Path(out_dir) / "progress.json"
    tmp = path.with_name(".progress.json.tmp")
    tmp.write_text(json.dumps(progress, indent=1) + "\n")
    tmp.replace(path)
    record_output_file(out_dir, path.name)
    return progress
