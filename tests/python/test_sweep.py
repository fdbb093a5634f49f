"""Sweeps end to end: the same sweep on the local process pool and on a local Ray instance
gives the same rows; a budgeted sweep, or one killed midway with SIGKILL, resumes without
redoing its finished runs; a failed run is a row; results.parquet, results.csv and pareto.png
are written, and the Pareto column agrees with a brute-force check."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import actmap
import pandas as pd
import pytest
import ray
import yaml
from actmap.sweep_results import to_frame

REPO = Path(__file__).resolve().parents[2]
DATA = REPO / "data"
TIMING = ["wall_s"]  # the only columns that may differ between two engines

SPEC: dict[str, Any] = {
    "name": "small",
    "sites": [
        {"scenario": str(DATA / "scenarios" / "corridor-low.yaml")},
        {"scenario": str(DATA / "scenarios" / "turtlebot3-world.yaml")},
    ],
    "robots": [
        {"name": "small", "radius": 0.2, "actuation_radius": 0.3, "cost": 10, "count": [1, 2]},
        {"name": "big", "radius": 0.35, "actuation_radius": 0.5, "cost": 25, "counts": [0, 1]},
    ],
    "starts": {"mode": "spread", "seed": 1},
    "shift_s": 900,
}
RUNS = 2 * 4  # sites x teams (small 1-2, big 0-1)


@pytest.fixture(scope="module")
def local_ray() -> Iterator[None]:
    """One local Ray instance for the module (its start is the slow part)."""
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


@pytest.fixture(scope="module")
def pool_frame(tmp_path_factory: pytest.TempPathFactory) -> pd.DataFrame:
    out = tmp_path_factory.mktemp("pool")
    frame = actmap.sweep(SPEC, out, workers=2, progress=False)
    frame.attrs["out"] = out
    return frame


def _sorted(frame: pd.DataFrame) -> pd.DataFrame:
    return frame.drop(columns=TIMING).sort_values("run_id").reset_index(drop=True)


def test_pool_sweep_writes_every_run(pool_frame: pd.DataFrame) -> None:
    out = pool_frame.attrs["out"]
    assert len(pool_frame) == RUNS
    assert pool_frame["error"].isna().all(), pool_frame["error"].tolist()
    assert pool_frame["valid"].all() and pool_frame["schedule_ok"].all()
    # Each row's numbers are a run's own: the bound never exceeds the makespan.
    assert (pool_frame["bound_s"] <= pool_frame["makespan_s"] + 1e-6).all()
    assert (pool_frame["gap_s"] >= 1 - 1e-9).all()
    assert (pool_frame["fleet_cost"] == 10 * pool_frame["n_small"] + 25 * pool_frame["n_big"]).all()
    assert (pool_frame["within_shift"] == (pool_frame["makespan_s"] <= 900)).all()
    stored = pd.read_parquet(out / "results.parquet")
    # The same values (text columns come back as pandas' string type: compared as objects).
    pd.testing.assert_frame_equal(
        _sorted(to_frame(stored.to_dict("records"), ["small", "big"])), _sorted(pool_frame)
    )
    csv = pd.read_csv(out / "results.csv")
    assert sorted(csv["run_id"]) == sorted(pool_frame["run_id"])
    png = (out / "pareto.png").read_bytes()
    assert png.startswith(b"\x89PNG") and len(png) > 5000


def test_pareto_column_by_brute_force(pool_frame: pd.DataFrame) -> None:
    for site, rows in pool_frame.groupby("site"):
        points = list(zip(rows["fleet_cost"], rows["makespan_s"], rows["pareto"]))
        for cost, span, marked in points:
            beaten = any(c <= cost and m <= span and (c < cost or m < span) for c, m, _ in points)
            assert marked == (not beaten), (site, cost, span)
        assert any(marked for _, _, marked in points)


def test_ray_sweep_matches_the_pool(
    local_ray: None, pool_frame: pd.DataFrame, tmp_path: Path
) -> None:
    frame = actmap.sweep(SPEC, tmp_path, ray="local", progress=False)
    assert ray.is_initialized()  # the test's instance was used, and left running
    pd.testing.assert_frame_equal(_sorted(frame), _sorted(pool_frame))


def test_a_budget_then_the_rest_redoes_nothing(pool_frame: pd.DataFrame, tmp_path: Path) -> None:
    first = actmap.sweep(SPEC, tmp_path, max_runs=3, workers=1, progress=False)
    assert len(first) == 3
    seen: list[str] = []
    rest = actmap.sweep(SPEC, tmp_path, workers=2, progress=lambda row: seen.append(row["run_id"]))
    assert len(seen) == RUNS - 3 and not set(seen) & set(first["run_id"])
    # The first runs' rows are the stored ones (their wall times unchanged), and the whole
    # sweep agrees with the one made in a single go.
    kept = rest.set_index("run_id").loc[first["run_id"], "wall_s"]
    assert list(kept) == list(first["wall_s"])
    pd.testing.assert_frame_equal(_sorted(rest), _sorted(pool_frame))
    again: list[str] = []
    actmap.sweep(SPEC, tmp_path, progress=again.append)
    assert again == []


def test_a_killed_sweep_resumes_without_redoing_finished_runs(tmp_path: Path) -> None:
    spec = tmp_path / "small.yaml"
    spec.write_text(yaml.safe_dump(SPEC))
    out = tmp_path / "out"
    child = subprocess.Popen(
        [sys.executable, "-m", "actmap", "sweep", str(spec), "--out", str(out), "--workers", "1"],
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        deadline = time.monotonic() + 120
        done = 0
        while time.monotonic() < deadline and child.poll() is None:
            if (out / "results.parquet").exists():
                done = len(pd.read_parquet(out / "results.parquet"))
                if done >= 2:
                    break
            time.sleep(0.05)
        assert child.poll() is None, "the sweep ended before it could be killed"
        os.killpg(child.pid, signal.SIGKILL)  # the driver and its worker at once
    finally:
        child.wait(30)
    before = pd.read_parquet(out / "results.parquet")  # a whole table: written atomically
    assert 2 <= len(before) < RUNS
    seen: list[str] = []
    frame = actmap.sweep(spec, out, workers=2, progress=lambda row: seen.append(row["run_id"]))
    assert len(frame) == RUNS
    assert len(seen) == RUNS - len(before) and not set(seen) & set(before["run_id"])
    kept = frame.set_index("run_id").loc[before["run_id"], "wall_s"]
    assert list(kept) == list(before["wall_s"])


def test_a_failed_run_is_a_row_and_the_cli_says_so(tmp_path: Path) -> None:
    spec = {
        "sites": [{"scenario": str(DATA / "scenarios" / "turtlebot3-world.yaml")}],
        "robots": [
            {"name": "ok", "radius": 0.2, "cost": 1, "count": 1},
            # No pixel of the TurtleBot3 world holds a 3 m robot: its runs cannot start.
            {"name": "giant", "radius": 3.0, "cost": 100, "counts": [0, 1]},
        ],
    }
    file = tmp_path / "failing.yaml"
    file.write_text(yaml.safe_dump(spec))
    out = tmp_path / "out"
    done = subprocess.run(
        [sys.executable, "-m", "actmap", "sweep", str(file), "--out", str(out), "--quiet"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 1, done.stderr
    frame = pd.read_parquet(out / "results.parquet")
    assert len(frame) == 2
    failed = frame[frame["n_giant"] == 1].iloc[0]
    assert "ScenarioError" in failed["error"] and "giant_1" in failed["error"]
    assert not failed["valid"] and not failed["pareto"]
    fine = frame[frame["n_giant"] == 0].iloc[0]
    assert pd.isna(fine["error"]) and fine["valid"] and fine["pareto"]


def test_cli_bad_input_exits_2(tmp_path: Path) -> None:
    file = tmp_path / "bad.yaml"
    file.write_text("sites: []\nrobots: []\n")
    done = subprocess.run(
        [sys.executable, "-m", "actmap", "sweep", str(file), "--out", str(tmp_path / "o")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 2
    assert "key 'robots' must be a non-empty list" in done.stderr


def _threads_in_child(env: dict[str, str], pin_one_cpu: bool = False) -> int:
    code = (
        "import os\n"
        + ("os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})\n" if pin_one_cpu else "")
        + "from actmap import _core\nprint(_core.worker_threads())\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], env={**os.environ, **env}, capture_output=True, text=True
    )
    assert out.returncode == 0, out.stderr
    return int(out.stdout)


def test_the_native_threads_follow_actmap_threads_and_the_affinity() -> None:
    cores = len(os.sched_getaffinity(0))
    assert _threads_in_child({"ACTMAP_THREADS": ""}) == min(cores, os.cpu_count() or 1)
    assert _threads_in_child({"ACTMAP_THREADS": "1"}) == 1
    assert _threads_in_child({"ACTMAP_THREADS": "0"}) == _threads_in_child({})  # ignored
    assert _threads_in_child({"ACTMAP_THREADS": "many"}) == _threads_in_child({})
    assert _threads_in_child({"ACTMAP_THREADS": ""}, pin_one_cpu=True) == 1


def test_each_pool_worker_holds_its_share_of_the_cores() -> None:
    from actmap.sweep_engine import _hold_threads, share_of_cores

    assert share_of_cores(1, cores=8) == 8
    assert share_of_cores(2, cores=8) == 4
    assert share_of_cores(3, cores=8) == 2
    assert share_of_cores(16, cores=8) == 1
    old = os.environ.get("ACTMAP_THREADS")
    try:
        _hold_threads(1)
        from actmap import _core

        assert _core.worker_threads() == 1  # the native core reads the variable at each call
    finally:
        if old is None:
            os.environ.pop("ACTMAP_THREADS", None)
        else:
            os.environ["ACTMAP_THREADS"] = old
