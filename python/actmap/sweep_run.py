"""One run of a sweep, in the worker that plans it: the team placed on its site, a scenario
built in memory, ``plan_scenario`` called in-process, one row of results.

Each worker process (a pool's or a Ray worker) reads each map once: the occupancy grid and the
candidate starts per robot radius are cached per process, keyed by the map file and its
resolution. A run that raises (a team that does not fit, a map that cannot be read) is a row
whose ``error`` names the exception; an invalid plan is a row with ``valid`` False and the
report's ``reason``. Neither stops the sweep.
"""

from __future__ import annotations

import functools
import json
import math
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from .scenario import Scenario
from .sweep_runs import Run
from .sweep_starts import navigable_region, place_robots

__all__ = [
    "execute_run",
    "build_scenario",
    "OUTPUT_COLUMNS",
    "CachedMapScenario",
    "map_reads",
    "clear_caches",
]

#: The result columns of a row, after the inputs (``Run.inputs``).
OUTPUT_COLUMNS = (
    "valid",
    "schedule_ok",
    "makespan_s",
    "bound_s",
    "gap_s",
    "makespan",
    "bound",
    "plan_length",
    "distance_m",
    "reason",
    "starts",
    "error",
    "wall_s",
)


@functools.lru_cache(maxsize=32)
def _occupancy(map_path: Path, resolution: float | None) -> Any:
    bare = Scenario("site", map_path, resolution, 1, ())
    return bare.load_map()


@functools.lru_cache(maxsize=256)
def _region(map_path: Path, resolution: float | None, radius: int, connectivity: int) -> Any:
    occupied = np.asarray(_occupancy(map_path, resolution).occupied, dtype=bool)
    return navigable_region(occupied, radius, connectivity)


def map_reads() -> int:
    """How many map files this process has read (the cache's misses)."""
    return int(_occupancy.cache_info().misses)


def clear_caches() -> None:
    _occupancy.cache_clear()
    _region.cache_clear()


class CachedMapScenario(Scenario):
    """A scenario whose map comes from this process's cache (read once per worker)."""

    def load_map(self) -> Any:
        return _occupancy(self.map_path, self.resolution)


def build_scenario(run: Run) -> Scenario:
    """The run's scenario: the site with the team placed on it (``actmap.sweep_starts``)."""
    site = run.site.scenario
    occupancy = _occupancy(site.map_path, site.resolution)
    robots = []
    docks = []
    for robot_type, count in zip(run.robot_types, run.team):
        for k in range(count):
            robots.append(replace(robot_type.spec, name=f"{robot_type.name}_{k + 1}"))
            docks.append(run.site.dock(robot_type.name))
    # The spread's seed mixes the sweep's and the run's, so that each seed moves the starts.
    seed = int(np.random.SeedSequence([run.starts.seed, run.seed]).generate_state(1)[0])
    starts = place_robots(
        occupancy,
        robots,
        run.starts.mode,
        seed,
        site.connectivity,
        docks,
        regions=lambda radius: _region(site.map_path, site.resolution, radius, site.connectivity),
    )
    placed = tuple(replace(r, start=xy) for r, xy in zip(robots, starts))
    return CachedMapScenario(
        run.site.name,
        site.map_path,
        site.resolution,
        site.waypoint_spacing,
        placed,
        None,
        site.connectivity,
    )


def execute_run(run: Run) -> dict[str, Any]:
    """The run's row: its inputs, then ``OUTPUT_COLUMNS`` (None where the run has no value)."""
    from .mapm import plan_scenario

    t0 = time.perf_counter()
    row = run.inputs() | {key: None for key in OUTPUT_COLUMNS}
    row["valid"] = row["schedule_ok"] = False
    try:
        scenario = build_scenario(run)
        row["starts"] = json.dumps(
            {r.name: [round(v, 4) for v in r.start] for r in scenario.robots}
        )
        result = plan_scenario(
            scenario,
            strategy=run.strategy,
            objective=run.objective,
            time_limit=run.time_limit_s,
        )
        report = result.report
        robots = report.get("robots") or {}
        distances = [m.get("distance_m") for m in robots.values() if isinstance(m, dict)]
        row.update(
            valid=bool(report["valid"]),
            schedule_ok=bool(report["schedule_ok"]),
            makespan_s=_number(report["makespan_s"]),
            bound_s=_number(report["bounds"].get("makespan_s")),
            gap_s=_number(report["gap_s"]),
            makespan=int(report["makespan"]) if report["valid"] else None,
            bound=int(report["bounds"]["makespan"]),
            plan_length=int(report["plan_length"]) if report["valid"] else None,
            distance_m=(
                float(sum(d for d in distances if d is not None))
                if report["schedule_ok"] and distances
                else None
            ),
            reason=report.get("reason") or None,
        )
    except Exception as err:  # a failed run is a row, never a lost sweep
        row["error"] = f"{type(err).__name__}: {err}"[:2000]
    row["wall_s"] = time.perf_counter() - t0
    return row


def _number(value: Any) -> float | None:
    if value is None:
        return None
    number = float(value)
    return number if math.isfinite(number) else None
