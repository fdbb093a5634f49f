"""Where a run's interleave comes from (issue 23), read from its output files alone
(report.json's waypoints and assignment, schedule.json's actuations), not from the routing.

For every pair of neighbouring goals (waypoint cells 8-neighbours) split between robots it
tells which two robots, whether the owners by first actuation differ from the assignment's,
and whether a goal of the pair is actuated by more than one robot; per robot the fragments and
their sizes.

Usage: python benchmarks/makespan/territory_diagnosis.py OUT_DIR [--spacing N]
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

import numpy as np
from scipy import ndimage

HALF = ((0, 1), (1, 0), (1, 1), (1, -1))


def owners_by_actuation(schedule: dict, robots: list[str]) -> tuple[dict, dict]:
    """Goal -> first actuating robot (ties: listed first); goal -> set of actuating robots."""
    first: dict[str, tuple[float, int]] = {}
    every: dict[str, set[str]] = {}
    for rank, robot in enumerate(robots):
        for seg in schedule["robots"].get(robot, ()):
            if seg["kind"] != "actuate":
                continue
            for g in seg["goals"]:
                every.setdefault(g, set()).add(robot)
                key = (float(seg["t0"]), rank)
                if g not in first or key < first[g]:
                    first[g] = key
    return {g: robots[r] for g, (_, r) in first.items()}, every


def diagnose(out: Path, spacing: int) -> dict:
    report = json.loads((out / "report.json").read_text())
    schedule = json.loads((out / "schedule.json").read_text())
    robots = list(report["assignment"])
    assigned = {g: r for r in robots for g in report["assignment"][r]}
    first, every = owners_by_actuation(schedule, robots)
    cells = {g: (p[0] // spacing, p[1] // spacing) for g, p in report["waypoints"].items()}
    at = {c: g for g, c in cells.items()}
    pairs = []
    for g, (i, j) in cells.items():
        for di, dj in HALF:
            h = at.get((i + di, j + dj))
            if h is not None and g in first and h in first:
                pairs.append((g, h))
    split = [(g, h) for g, h in pairs if first[g] != first[h]]
    split_assigned = sum(assigned.get(g) != assigned.get(h) for g, h in pairs)
    by_robots = Counter(tuple(sorted((first[g], first[h]))) for g, h in split)
    multi = {g for g, s in every.items() if len(s) > 1}
    differ = {g for g in first if assigned.get(g) != first[g]}
    rows = max(c[0] for c in cells.values()) + 1
    cols = max(c[1] for c in cells.values()) + 1
    frags = {}
    for r in robots:
        mine = np.zeros((rows, cols), dtype=bool)
        for g, o in first.items():
            if o == r:
                mine[cells[g]] = True
        lab, n = ndimage.label(mine, structure=np.ones((3, 3), dtype=bool))
        sizes = sorted(np.bincount(lab.ravel())[1:].tolist(), reverse=True)
        frags[r] = sizes
    return {
        "pairs": len(pairs),
        "interleave": len(split) / len(pairs) if pairs else None,
        "interleave_by_assignment": split_assigned / len(pairs) if pairs else None,
        "split_by_robots": {f"{a}-{b}": n for (a, b), n in by_robots.most_common()},
        "goals_actuated_by_several": len(multi),
        "split_pairs_with_such_a_goal": sum(g in multi or h in multi for g, h in split),
        "first_actuator_not_assigned": len(differ),
        "fragment_sizes": frags,
        "report_interleave": report["interleave"],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--spacing", type=int, default=10)
    args = parser.parse_args()
    print(json.dumps(diagnose(args.out, args.spacing), indent=1))


if __name__ == "__main__":
    main()
