"""Child process of test_interrupt.py: starts one long native call, prints "ready" when it is
about to start, and reports how it ended.
Usage: interrupt_child.py solve|solve_many|ground|geometry|map."""

from __future__ import annotations

import sys
import time

import numpy as np
from actmap import RobotModel, actuation_map, waypoint_grid_of_robots
from actmap.planning import Task, solve, solve_many
from hostile_tasks import BLOWUP_DOMAIN, TOGGLES_DOMAIN, blowup_problem, toggles_problem


def main(mode: str) -> int:
    # Limits far beyond the test's patience keep a failing test from running away.
    limits = {"time_limit": 120, "memory_limit_mb": 2000}
    task = Task.from_pddl(TOGGLES_DOMAIN, toggles_problem(40))
    # 64 robots' actuation maps with line of sight on 2000 x 2000 px (12 s on 2 cores), walls with
    # doors every 100 px so that the reach stops somewhere.
    occ = np.zeros((2000, 2000), dtype=bool)
    occ[::100, :] = occ[:, ::100] = True
    occ[50::100, :] = occ[:, 50::100] = False
    team = [
        RobotModel(
            f"r{i}",
            3,
            (25 + 100 * (i % 8), 25 + 100 * (i // 8)),
            actuation_radius=40,
            line_of_sight=True,
        )
        for i in range(64)
    ]
    # One robot, one large map with line of sight on a pillar field (many seconds).
    pillars = np.zeros((2500, 2500), dtype=bool)
    pillars[:2, :] = pillars[-2:, :] = pillars[:, :2] = pillars[:, -2:] = True
    pillars[3::7, 3::7] = True
    print("ready", flush=True)
    start = time.monotonic()
    try:
        if mode == "geometry":
            result = waypoint_grid_of_robots(occ, team, 10)
        elif mode == "map":
            result = actuation_map(pillars, 1, (5, 5), actuation_radius=60, line_of_sight=True)
        elif mode == "solve":
            result = solve(task, **limits)
        elif mode == "solve_many":
            result = solve_many([task, task, task], **limits)
        else:
            result = Task.from_pddl(BLOWUP_DOMAIN, blowup_problem(), time_limit=120)
    except KeyboardInterrupt:
        print(f"KeyboardInterrupt after {time.monotonic() - start:.2f} s", flush=True)
        return 130
    print(f"not interrupted: {result!r:.200}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
