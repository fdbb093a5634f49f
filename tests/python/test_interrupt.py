"""Ctrl-C stops native grounding and search (solve, solve_many, Task.from_pddl, actmap run):
a child process gets SIGINT while a call that would run for minutes is under way and must end
with KeyboardInterrupt within ~2 s. A bounded test (it fails on a hang), not a speed test."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
PATIENCE = 2.5  # seconds from SIGINT to exit: "within a second" plus a loaded machine


def interrupt(cmd: list[str], ready: str, after: float, **kwargs) -> tuple[int, float, str]:
    """Starts ``cmd``, waits for a line containing ``ready`` on stdout (or stderr with
    ``stderr=True``), waits ``after`` seconds more, sends SIGINT; returns (exit code, seconds
    from SIGINT to exit, output)."""
    watch_stderr = kwargs.pop("stderr", False)
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONPATH": str(HERE)}, **kwargs)
    stream = proc.stderr if watch_stderr else proc.stdout
    seen = []
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            line = stream.readline()
            seen.append(line)
            if not line or ready in line:
                break
        assert seen and ready in seen[-1], "".join(seen)
        time.sleep(after)
        assert proc.poll() is None, "the call ended before it could be interrupted"
        sent = time.monotonic()
        proc.send_signal(signal.SIGINT)
        try:
            out, err = proc.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.communicate()
            pytest.fail("SIGINT did not stop the call within 30 s")
        return proc.returncode, time.monotonic() - sent, "".join(seen) + out + err
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()


@pytest.mark.parametrize("mode", ["solve", "solve_many", "ground"])
def test_ctrl_c_stops_a_native_call(mode: str) -> None:
    code, seconds, output = interrupt(
        [sys.executable, str(HERE / "interrupt_child.py"), mode], "ready", after=1.5)
    assert code == 130, output
    assert "KeyboardInterrupt after" in output, output
    assert seconds < PATIENCE, output


def test_ctrl_c_stops_actmap_run(tmp_path: Path) -> None:
    # Corridor at spacing 3: about 0.8 s of per-robot search in native threads, 1.3 s of run
    # after it starts (9 s of search before each robot's goals were planned in parts). Not
    # spacing 2 for a longer search: its bound and PDDL files, which an interrupted run waits
    # for in their threads, then take over a second themselves.
    scenario = (ROOT / "data" / "scenarios" / "corridor-low.yaml").read_text()
    scenario = scenario.replace("../maps/", str(ROOT / "data" / "maps") + "/")
    scenario = scenario.replace("waypoint_spacing: 15", "waypoint_spacing: 3")
    path = tmp_path / "corridor-3.yaml"
    path.write_text(scenario)
    actmap = Path(sys.executable).parent / "actmap"
    code, seconds, output = interrupt(
        [str(actmap), "run", str(path), "--out", str(tmp_path / "out"), "--time-limit", "60"],
        "planning:", after=0.3, stderr=True)
    # The command line turns KeyboardInterrupt into its own message and exit code 130.
    assert code == 130, output
    assert "actmap run: interrupted" in output, output
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".partial")], output
    assert seconds < PATIENCE, output
    assert not (tmp_path / "out").exists()  # nothing half-written
