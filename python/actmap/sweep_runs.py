"""The runs of a sweep: every combination of site, team, strategy, objective and seed, or a
budgeted subset of them, each with a stable id.

A run's id is a hash of everything that decides its result: the site's occupancy grid (its
bytes, resolution and origin, not the file's path, so that a moved checkout keeps its ids), its
waypoint spacing and connectivity, the team's robot records and numbers, how the robots start,
the strategy, objective, seed and time limit. Prices and the shift are not part of it: they
decide only the derived columns (fleet_cost, within_shift), which are recomputed from the sweep
file, so that changing a price does not redo a run.

A budget (``max_runs``) draws that many distinct combinations, reproducibly from its seed:
``random`` uniformly without replacement (the head of a seeded permutation, so that a larger
budget extends a smaller one), ``lhs`` from a Latin hypercube over the sweep's
dimensions (site, each type's number, strategy, objective, seed; scipy's ``qmc``), so that
every level of every dimension appears about equally often; a draw that repeats a combination
or asks for an empty team is replaced by a uniform draw of the combinations not yet taken.
"""

from __future__ import annotations

import functools
import hashlib
import itertools
import json
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from ._errors import SweepError
from .sweep_spec import RobotType, Site, Starts, SweepSpec

__all__ = ["Run", "plan_runs", "site_fingerprint", "MAX_RUNS"]

#: Without a budget a sweep may hold at most this many runs (each is seconds of planning).
MAX_RUNS = 1_000_000


@dataclass(frozen=True)
class Run:
    """One run: a site, a team (one number per robot type, the sweep's type order), a strategy,
    an objective and a seed, with what the worker needs to plan it."""

    run_id: str
    site: Site
    robot_types: tuple[RobotType, ...]
    team: tuple[int, ...]
    strategy: str
    objective: str
    seed: int
    starts: Starts
    time_limit_s: float

    def inputs(self) -> dict[str, Any]:
        """The run's input columns."""
        out: dict[str, Any] = {
            "run_id": self.run_id,
            "site": self.site.name,
            "strategy": self.strategy,
            "objective": self.objective,
            "seed": self.seed,
            "robots": sum(self.team),
        }
        for robot_type, count in zip(self.robot_types, self.team):
            out[f"n_{robot_type.name}"] = count
        out["fleet_cost"] = fleet_cost(self.robot_types, self.team)
        return out


def fleet_cost(robot_types: tuple[RobotType, ...], team: tuple[int, ...]) -> float:
    return float(sum(t.cost * n for t, n in zip(robot_types, team)))


def plan_runs(
    spec: SweepSpec, *, max_runs: int | None = None, method: str | None = None
) -> list[Run]:
    """The sweep's runs in enumeration order (site, team, strategy, objective, seed), or the
    budget's draw of them in draw order. ``max_runs``/``method`` override the file's
    ``sample``."""
    sampling = spec.sampling
    limit = sampling.max_runs if max_runs is None else max_runs
    how = sampling.method if method is None else method
    if limit is not None and (isinstance(limit, bool) or not isinstance(limit, int) or limit < 1):
        raise SweepError(f"max_runs must be an integer >= 1, got {limit!r:.40}")
    if how not in ("random", "lhs"):
        raise SweepError(f"sample method must be random or lhs, got {how!r:.40}")
    teams = _teams(spec)
    levels = [len(spec.sites), len(teams), len(spec.strategies), len(spec.objectives)]
    levels.append(len(spec.seeds))
    total = int(np.prod(levels, dtype=object))
    if limit is None or limit >= total:
        if total > MAX_RUNS:
            raise SweepError(
                f"the sweep has {total} runs (at most {MAX_RUNS} without a budget: give "
                "sample.max_runs or --max-runs)"
            )
        indices = list(range(total))
    elif how == "random":
        indices = _random_draw(total, limit, sampling.seed)
    else:
        indices = _latin_hypercube(spec, teams, total, limit, sampling.seed)
    fingerprints = {site.name: site_fingerprint(site) for site in spec.sites}
    return [_run(spec, teams, fingerprints, levels, i) for i in indices]


def _random_draw(total: int, limit: int, seed: int) -> list[int]:
    """``limit`` distinct indices: the head of a seeded permutation, so that a larger budget
    with the same seed holds every run of a smaller one (a rerun with more runs extends)."""
    rng = np.random.default_rng(seed)
    if total <= MAX_RUNS:
        return [int(i) for i in rng.permutation(total)[:limit]]
    return [int(i) for i in rng.choice(total, size=limit, replace=False)]


def _teams(spec: SweepSpec) -> list[tuple[int, ...]]:
    """Every team: one number per type, at least one robot."""
    sizes = [len(t.counts) for t in spec.robot_types]
    if int(np.prod(sizes, dtype=object)) > MAX_RUNS:
        raise SweepError(f"key 'robots': the counts make more than {MAX_RUNS} teams")
    return [
        team for team in itertools.product(*(t.counts for t in spec.robot_types)) if sum(team) > 0
    ]


def _decode(index: int, levels: list[int]) -> list[int]:
    """Mixed-radix digits of ``index``, the first level most significant."""
    digits = []
    for size in reversed(levels):
        index, digit = divmod(index, size)
        digits.append(digit)
    return digits[::-1]


def _latin_hypercube(
    spec: SweepSpec, teams: list[tuple[int, ...]], total: int, limit: int, seed: int
) -> list[int]:
    """``limit`` distinct run indices from a Latin hypercube over site, each type's number,
    strategy, objective and seed (module docstring)."""
    from scipy.stats import qmc

    counts = [t.counts for t in spec.robot_types]
    dims = [len(spec.sites), *(len(c) for c in counts)]
    dims += [len(spec.strategies), len(spec.objectives), len(spec.seeds)]
    team_index = {team: i for i, team in enumerate(teams)}
    levels = [len(spec.sites), len(teams), len(spec.strategies), len(spec.objectives)]
    levels.append(len(spec.seeds))
    points = qmc.LatinHypercube(d=len(dims), seed=seed).random(limit)
    chosen: list[int] = []
    taken: set[int] = set()
    for point in points:
        digits = [min(int(u * n), n - 1) for u, n in zip(point, dims)]
        team = tuple(c[d] for c, d in zip(counts, digits[1 : 1 + len(counts)]))
        if team not in team_index:  # the empty team
            continue
        index = 0
        for digit, size in zip([digits[0], team_index[team], *digits[1 + len(counts) :]], levels):
            index = index * size + digit
        if index not in taken:
            taken.add(index)
            chosen.append(index)
    rng = np.random.default_rng(seed)
    while len(chosen) < limit:  # replaces repeats, uniformly among the rest
        index = int(rng.integers(total))
        if index not in taken:
            taken.add(index)
            chosen.append(index)
    return chosen


def _run(
    spec: SweepSpec,
    teams: list[tuple[int, ...]],
    fingerprints: dict[str, str],
    levels: list[int],
    index: int,
) -> Run:
    s, t, st, ob, se = _decode(index, levels)
    site, team = spec.sites[s], teams[t]
    strategy, objective, seed = spec.strategies[st], spec.objectives[ob], spec.seeds[se]
    identity = {
        "site": fingerprints[site.name],
        "team": [
            {"robot": _record(robot_type), "count": count}
            for robot_type, count in zip(spec.robot_types, team)
            if count > 0
        ],
        "starts": asdict(spec.starts)
        | (
            {"docks": [list(d) for d in site.docks if team[_type_index(spec, d[0])] > 0]}
            if spec.starts.mode == "dock"
            else {}
        ),
        "strategy": strategy,
        "objective": objective,
        "seed": seed,
        "time_limit_s": spec.time_limit_s,
    }
    text = json.dumps(identity, sort_keys=True, separators=(",", ":"))
    run_id = hashlib.sha256(text.encode()).hexdigest()[:16]
    return Run(
        run_id,
        site,
        spec.robot_types,
        team,
        strategy,
        objective,
        seed,
        spec.starts,
        spec.time_limit_s,
    )


def _type_index(spec: SweepSpec, name: str) -> int:
    return [t.name for t in spec.robot_types].index(name)


def _record(robot_type: RobotType) -> dict[str, Any]:
    """The robot record that decides a run (no placeholder start, no price)."""
    record = asdict(robot_type.spec)
    del record["start"]
    return record


@functools.lru_cache(maxsize=64)
def site_fingerprint(site: Site) -> str:
    """A hash of what the site's map means to a run: the occupancy grid's bytes, resolution,
    origin and yaw, the waypoint spacing and connectivity."""
    occupancy = site.scenario.load_map()
    occupied = np.ascontiguousarray(np.asarray(occupancy.occupied, dtype=bool))
    digest = hashlib.sha256(occupied.tobytes())
    meta = {
        "shape": list(occupied.shape),
        "resolution": float(occupancy.resolution),
        "origin": [float(v) for v in occupancy.origin],
        "yaw": float(getattr(occupancy, "yaw", 0.0)),
        "waypoint_spacing": site.scenario.waypoint_spacing,
        "connectivity": site.scenario.connectivity,
    }
    digest.update(json.dumps(meta, sort_keys=True).encode())
    return digest.hexdigest()
