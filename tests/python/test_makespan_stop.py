"""The min-makespan routing ends at once on a stop raised before it starts, whatever the size
(issue 23: "Ctrl-C or SIGTERM ends it within 0.5 s"): checked by what the native call did
(its error names how many robots it had laid out), not by wall-clock time. The latencies are
measured in benchmarks/interrupt (the routing rows)."""

from __future__ import annotations

import actmap
import numpy as np
import pytest
from actmap.makespan import route_min_makespan
from actmap.planning import StopToken


def _open_floor(side_cells: int, robots: int):
    """A free floor of side_cells x side_cells waypoint cells (spacing 3), point robots
    reaching 1 px around them, spread along the diagonal: every cell is a goal."""
    px = 3 * side_cells
    occupied = np.zeros((px, px), dtype=bool)
    models = [
        actmap.RobotModel(f"r{k}", 0, (1 + 3 * at, 1 + 3 * at), 1)
        for k, at in enumerate(np.linspace(0, side_cells - 1, robots).astype(int).tolist())
    ]
    return actmap.waypoint_grid(occupied, actmap.actuation_maps(occupied, models), 3)


def test_a_stop_raised_before_the_call_lays_out_no_robot() -> None:
    # 40 robots on 40,000 cells: the binding does not even copy the graphs (the native setup's
    # own polls, per robot, are tests/cpp/coverage/makespan_stop_test.cpp's); before, the setup
    # ran unpolled, about a second on 100 robots of 51,615 cells.
    grid = _open_floor(200, 40)
    assert grid.cell_rows * grid.cell_cols == 40_000
    token = StopToken()
    token.stop()
    with pytest.raises(
        actmap.PlanningError, match=r"stopped before the routing \(its inputs not copied\)"
    ):
        route_min_makespan(grid, stop=token, time_limit=60.0)


def test_a_zero_time_limit_still_routes_every_goal_and_searches_nothing() -> None:
    # The limit counts from the call's start: one cover is built (the answer), no search.
    grid = _open_floor(40, 8)
    routes = route_min_makespan(grid, time_limit=0.0)
    covered = sorted(g for r in routes.routes for _, goals in r.stops for g in goals)
    assert covered == sorted(int(g) for g in np.asarray(grid.goals))
    assert routes.stats["iterations"] == 0
