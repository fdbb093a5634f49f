"""An independent check of the schedule planner's timelines on a small pixel grid (no actmap
code): each robot starts on its start at t = 0, never moves faster than its speed, stands on
navigable pixels only, dwells at each stand (its arrival and the knot after it on the stand,
for at least, or ``exact_dwell`` exactly, its dwell), and no two robots' disks of ``radius``
overlap at any time (positions interpolated every 0.01 s)."""

from __future__ import annotations

import math

import numpy as np


def check_timelines(
    robots: list[dict],
    timelines: list,
    navigable: list[np.ndarray],
    *,
    cols: int,
    speed: float,
    radius: float,
    exact_dwell: bool = False,
    tolerance: float = 1e-6,
) -> None:
    """``robots``: the planner's robot dicts (``start``, ``stands``, ``dwell``); ``timelines``:
    its (pixels, times, arrivals) per robot; ``navigable``: each robot's mask."""
    tracks = []
    for robot, (pixels, times, arrivals), nav in zip(robots, timelines, navigable):
        pixels, times = np.asarray(pixels), np.asarray(times, dtype=float)
        rc = np.stack([pixels // cols, pixels % cols], axis=1).astype(float)
        assert pixels[0] == robot["start"] and times[0] == 0.0
        steps = np.linalg.norm(np.diff(rc, axis=0), axis=1)
        assert np.all(steps <= speed * np.diff(times) + 1e-9), "faster than its speed"
        assert all(nav[int(r), int(c)] for r, c in rc)
        if exact_dwell:
            assert len(arrivals) == len(robot["stands"])
        for k, stand, dwell in zip(arrivals, robot["stands"], robot["dwell"]):
            assert pixels[k] == stand and pixels[k + 1] == stand
            if exact_dwell:
                assert math.isclose(times[k + 1] - times[k], dwell, rel_tol=1e-9)
            else:
                assert times[k + 1] - times[k] >= dwell - 1e-9
        tracks.append((rc, times))
    horizon = max(times[-1] for _, times in tracks) + 1.0
    t = np.arange(0.0, horizon, 0.01)
    pos = [
        np.stack([np.interp(t, tm, rc[:, 0]), np.interp(t, tm, rc[:, 1])], axis=1)
        for rc, tm in tracks
    ]
    for i in range(len(pos)):
        for j in range(i + 1, len(pos)):
            gap = np.linalg.norm(pos[i] - pos[j], axis=1)
            worst = int(np.argmin(gap))
            assert gap[worst] >= 2 * radius - tolerance, (
                f"robots {i} and {j} come {gap[worst]:.2f} px close at t={t[worst]:.2f}"
            )
