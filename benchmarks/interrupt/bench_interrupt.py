"""Benchmark: how soon `actmap run` ends after SIGINT (Ctrl-C) or SIGTERM in the stages that
were slow to stop (issue 27), and how close `--time-limit` holds when the geometry is what
takes long.

Stages, each a whole `actmap run` process on a large input, the signal sent a fixed delay after
the stage's progress line appears on stderr:

- ``improvement``: the stop re-ordering of the 3000 x 3000 px building with 20 robots
  (benchmarks/scale/scenarios/building-20.yaml; about 1.6 s of re-ordering), the signal
  0.2 s after "improvement:".
- ``grounding``: the same building, ``--centralized``: the full task's parse and grounding
  (tens of seconds), the signal 1.0 s after "planning: centralized".
- ``actuation map``: one robot with line of sight on a synthetic 4800 x 4800 px building
  (benchmarks/actuation's ``building``; one actuation map of several seconds), the signal
  1.0 s after "actuation maps:".
- ``routing start`` and ``routing``: ``--strategy makespan`` on rooms-256-100 (benchmarks/
  routing's instance: 51,615 cells, 100 robots), the signal 0.05 s and 1.0 s after
  "assignment:" (the routing's per-robot setup and its tree cover, which were not polled).

Latency = seconds from the signal to the process's exit, measured here (the parent); the exit
code (130 for SIGINT, 143 for SIGTERM), a traceback on stderr and a staging folder left beside
the output are checked and reported. A time-limit row runs the large map with
``--time-limit 1`` and reports the wall time, the exit code and the report's ``valid`` and
``limit`` stage.

The machine is shared: each case runs ``--repeat`` times (interleaved over the cases) and
the median is reported. Writes its table into benchmarks/interrupt/README.md between
``<!-- interrupt:begin -->`` and ``<!-- interrupt:end -->`` unless ``--no-write``; ``--label``
names the build measured (e.g. "before" and "after" tables side by side).

``--routing`` measures instead, in this process, the native routing call on rooms-256-100
(``actmap.makespan.route_min_makespan``, time limit 20 s) with a StopToken raised before the
call or a fixed delay into it: the seconds from the stop to the call's return, and what it
ended with (its own stop, or the binding's 200 ms grace, after which the worker is left to
finish in the background). Own section ``interrupt-routing``.

Usage: python benchmarks/interrupt/bench_interrupt.py [--repeat N] [--cases NAME ...]
       [--label TEXT] [--no-write] [--routing]
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT / "benchmarks" / "actuation"))
sys.path.insert(0, str(ROOT / "benchmarks" / "routing"))
from bench_actuation import building  # noqa: E402
from mcpp_instances import INSTANCES, write_instance  # noqa: E402
from report import machine, write_section  # noqa: E402

BUILDING = ROOT / "benchmarks" / "scale" / "scenarios" / "building-20.yaml"
BIG_MAP_PX = 4800
ACTMAP = Path(sys.executable).parent / "actmap"


def big_map_scenario(folder: Path) -> Path:
    """One robot with line of sight (body 0.25 m, reach 2.5 m at 0.05 m/px) on a synthetic
    4800 x 4800 px building: one actuation map of several seconds."""
    from PIL import Image

    occ = building(BIG_MAP_PX, BIG_MAP_PX)
    png = folder / "big.png"
    Image.fromarray(np.where(occ, 0, 255).astype(np.uint8)).save(png)
    # The first free pixel near the centre room's middle where a 5 px body fits.
    r0 = c0 = BIG_MAP_PX // 2 + 50
    free = np.argwhere(~occ[r0 - 20 : r0 + 20, c0 - 20 : c0 + 20])
    r, c = (int(v) for v in free[len(free) // 2])
    row, col = r0 - 20 + r, c0 - 20 + c
    # Start in metres: x = col, y from the bottom (ROS convention of the scenario files).
    x = (col + 0.5) * 0.05
    y = (BIG_MAP_PX - row - 0.5) * 0.05
    path = folder / "big-map.yaml"
    path.write_text(
        "name: big-map\n"
        "map: big.png\n"
        "resolution: 0.05\n"
        "waypoint_spacing: 40\n"
        "robots:\n"
        "  - name: uv\n"
        "    radius: 0.25\n"
        "    actuation_radius: 2.5\n"
        "    line_of_sight: true\n"
        f"    start: [{x:.3f}, {y:.3f}]\n"
    )
    return path


def cases(folder: Path) -> dict[str, tuple[list[str], str, float]]:
    """name -> (actmap run arguments after the scenario, progress marker, delay after it)."""
    big = big_map_scenario(folder)
    rooms = routing_scenario(folder)
    return {
        "improvement": ([str(BUILDING)], "improvement:", 0.2),
        "grounding": ([str(BUILDING), "--centralized"], "planning: centralized", 1.0),
        "actuation map": ([str(big)], "actuation maps:", 1.0),
        "routing start": ([str(rooms), "--strategy", "makespan"], "assignment:", 0.05),
        "routing": ([str(rooms), "--strategy", "makespan"], "assignment:", 1.0),
    }


ROUTING_INSTANCE = "rooms-256-100"


def routing_scenario(folder: Path) -> Path:
    """benchmarks/routing's rooms-256-100 (51,615 cells, 100 robots) as a scenario."""
    free, robots = INSTANCES[ROUTING_INSTANCE]()
    return write_instance(folder, ROUTING_INSTANCE, free, robots)


ROUTING_DELAYS = (None, 0.05, 0.3, 0.6, 1.0, 1.5, 2.5, 4.0)


def routing_rows(repeat: int) -> list[str]:
    """The native routing call on rooms-256-100 with a StopToken raised before it (delay "-")
    or ``delay`` seconds into it: per delay the median seconds from the stop to the call's
    return over ``repeat`` calls, and how the calls ended."""
    import threading

    from actmap import PlanningError
    from actmap.geometry import build_geometry
    from actmap.makespan import route_min_makespan
    from actmap.planning import StopToken
    from actmap.scenario import load_scenario

    with tempfile.TemporaryDirectory(prefix="bench-interrupt-routing-") as tmp:
        geo = build_geometry(load_scenario(routing_scenario(Path(tmp))), lambda *_: None)
    results: dict[float | None, list[tuple[float, str]]] = {d: [] for d in ROUTING_DELAYS}
    for _ in range(repeat):
        for delay in ROUTING_DELAYS:
            token = StopToken()
            timer = None
            if delay is None:
                token.stop()
            else:
                timer = threading.Timer(delay, token.stop)
                timer.start()
            t = time.monotonic()
            try:
                route_min_makespan(geo.grid, stop=token, time_limit=20.0)
                outcome = "routes"
            except PlanningError as err:
                text = str(err)
                outcome = (
                    "binding's grace (worker left running)"
                    if "frees its memory" in text
                    else text.replace("route_min_makespan: ", "").split(" (")[0]
                )
            latency = time.monotonic() - t - (delay or 0.0)
            if timer is not None:
                timer.cancel()
            results[delay].append((latency, outcome))
            print(delay, f"{latency:.3f}", outcome, flush=True)
            time.sleep(3.0)  # a worker left running must not weigh on the next call
    rows = []
    for delay, runs in results.items():
        lat = sorted(r[0] for r in runs)
        outcomes = ", ".join(sorted({r[1] for r in runs}))
        rows.append(
            f"| {'-' if delay is None else f'{delay:g} s'} | {statistics.median(lat):.2f} s | "
            f"{lat[0]:.2f}-{lat[-1]:.2f} s | {outcomes} |"
        )
    return rows


def interrupt_once(args: list[str], marker: str, delay: float, sig: int, out: Path) -> dict:
    """One run: start, wait for ``marker`` on stderr, sleep ``delay``, send ``sig``; returns
    latency, exit code and what was left."""
    cmd = [str(ACTMAP), "run", *args, "--out", str(out), "--time-limit", "600"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert proc.stderr is not None
    seen: list[str] = []
    try:
        while True:
            line = proc.stderr.readline()
            if not line:
                break
            seen.append(line)
            if marker in line:
                break
        if not seen or marker not in seen[-1]:
            rest = proc.communicate()[1]
            return {"error": "marker not seen: " + "".join(seen)[-400:] + rest[-400:]}
        time.sleep(delay)
        if proc.poll() is not None:
            return {"error": "the run ended before the signal"}
        sent = time.monotonic()
        proc.send_signal(sig)
        # Drain stderr while waiting: the process must not block on a full pipe.
        _, err = proc.communicate(timeout=120)
        latency = time.monotonic() - sent
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    left = [p.name for p in out.parent.iterdir() if p.name.startswith((out.name, "." + out.name))]
    return {
        "latency": latency,
        "code": proc.returncode,
        "traceback": "Traceback" in err,
        "partial": bool(left),
    }


def time_limit_once(args: list[str], out: Path, limit: float) -> dict:
    """One run with ``--time-limit``: wall time, exit code, and the report's verdict."""
    cmd = [str(ACTMAP), "run", *args, "--out", str(out), "--time-limit", str(limit), "--quiet"]
    t = time.monotonic()
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    wall = time.monotonic() - t
    report = out / "report.json"
    if not report.exists():
        failed = out.with_name(out.name + ".failed") / "report.json"
        report = failed if failed.exists() else report
    verdict: dict = {}
    if report.exists():
        data = json.loads(report.read_text())
        times = data.get("times", {})
        verdict = {
            "valid": data.get("valid"),
            "failures": data.get("failures"),
            # The run's stages, without writing the folder (which may finish after the limit).
            "stages": times.get("total", 0.0) - times.get("write", 0.0),
        }
    return {"wall": wall, "code": done.returncode, **verdict, "stderr": done.stderr[-300:]}


def from_pddl_rows(repeat: int) -> list[str]:
    """``Task.from_pddl(domain, problem, time_limit=L)`` on the full problem of building-20 (the
    text of ``actmap run --centralized``, a few hundred MB), in this process: the call's wall
    time per limit (median of ``repeat``), and what it raised."""
    import actmap.mapm as mapm
    from actmap import PlanningError
    from actmap.geometry import build_geometry
    from actmap.pddl_files import PddlFiles
    from actmap.planning import Task
    from actmap.scenario import load_scenario

    scenario = load_scenario(BUILDING)
    geo = build_geometry(scenario, lambda *_: None)
    problem = PddlFiles(geo.grid, scenario.name).problem_text()
    domain = mapm.DOMAIN_PATH.read_text()
    rows = []
    for limit in (1.0, 0.3):
        walls, outcome = [], ""
        for _ in range(repeat):
            t = time.monotonic()
            try:
                Task.from_pddl(domain, problem, time_limit=limit)
                outcome = "built"
            except PlanningError as err:
                outcome = str(err).split(":")[0]
            walls.append(time.monotonic() - t)
        rows.append(
            f"| {len(problem) / 1e6:.0f} MB | {limit:g} s | {statistics.median(walls):.2f} s | "
            f"{min(walls):.2f}-{max(walls):.2f} s | {outcome} |"
        )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--cases", nargs="*", default=None)
    parser.add_argument("--label", default="")
    parser.add_argument("--no-write", action="store_true")
    parser.add_argument("--no-time-limit", action="store_true")
    parser.add_argument(
        "--from-pddl", action="store_true", help="only Task.from_pddl(time_limit=...) (own section)"
    )
    parser.add_argument(
        "--routing", action="store_true", help="only the native routing call's stop (own section)"
    )
    opts = parser.parse_args()
    if opts.routing:
        label = f" ({opts.label})" if opts.label else ""
        body = "\n".join(
            [
                f"## The routing's stop on {ROUTING_INSTANCE}{label}",
                "",
                f"Machine: {machine()}, shared with other jobs (median of {opts.repeat} calls). "
                "Command: `python benchmarks/interrupt/bench_interrupt.py --routing "
                f"--repeat {opts.repeat}`. Delay: when the StopToken was raised after the "
                "call began (-: before it); latency: from the stop to the call's return.",
                "",
                "| delay | latency (median) | range | ended by |",
                "|---|---|---|---|",
                *routing_rows(opts.repeat),
            ]
        )
        print(body)
        if not opts.no_write:
            name = "interrupt-routing" + ("-" + opts.label.replace(" ", "-") if opts.label else "")
            write_section(HERE / "README.md", name, body, heading="# Interrupt latency")
        return
    if opts.from_pddl:
        label = f" ({opts.label})" if opts.label else ""
        body = "\n".join(
            [
                f"## Task.from_pddl(time_limit=...) on building-20's full problem{label}",
                "",
                f"Machine: {machine()}, shared with other jobs (median of {opts.repeat} calls). "
                f"Command: `python benchmarks/interrupt/bench_interrupt.py --from-pddl "
                f"--repeat {opts.repeat}`.",
                "",
                "| problem | time_limit | wall (median) | range | outcome |",
                "|---|---|---|---|---|",
                *from_pddl_rows(opts.repeat),
            ]
        )
        print(body)
        if not opts.no_write:
            name = "interrupt-from-pddl" + (
                "-" + opts.label.replace(" ", "-") if opts.label else ""
            )
            write_section(HERE / "README.md", name, body, heading="# Interrupt latency")
        return
    rows: list[str] = []
    with tempfile.TemporaryDirectory(prefix="bench-interrupt-") as tmp:
        folder = Path(tmp)
        todo = cases(folder)
        names = opts.cases or list(todo)
        results: dict[tuple[str, str], list[dict]] = {}
        for k in range(opts.repeat):
            for name in names:
                for sig in (signal.SIGINT, signal.SIGTERM):
                    args, marker, delay = todo[name]
                    out = folder / f"out-{k}-{sig}"
                    r = interrupt_once(args, marker, delay, sig, out)
                    print(name, sig.name, r, flush=True)
                    results.setdefault((name, sig.name), []).append(r)
        for (name, sig_name), runs in results.items():
            ok = [r for r in runs if "latency" in r]
            errors = [r["error"] for r in runs if "error" in r]
            if not ok:
                rows.append(f"| {name} | {sig_name} | - | - | - | - | {errors[0][:80]} |")
                continue
            lat = sorted(r["latency"] for r in ok)
            codes = sorted({r["code"] for r in ok})
            rows.append(
                f"| {name} | {sig_name} | {statistics.median(lat):.2f} s | "
                f"{lat[0]:.2f}-{lat[-1]:.2f} s | {', '.join(map(str, codes))} | "
                f"{'yes' if any(r['traceback'] for r in ok) else 'no'} | "
                f"{'yes' if any(r['partial'] for r in ok) else 'no'} |"
            )
        limit_rows: list[str] = []
        if not opts.no_time_limit:
            for name in ("actuation map",):
                args = todo[name][0]
                walls, stages = [], []
                last: dict = {}
                for k in range(opts.repeat):
                    last = time_limit_once(args, folder / f"limit-{k}", 1.0)
                    print(name, "--time-limit 1", last, flush=True)
                    walls.append(last["wall"])
                    stages.append(float(last.get("stages", float("nan"))))
                ran_out = sorted(
                    {str(f.get("stage")) for f in (last.get("failures") or []) if f.get("stage")}
                )
                limit_rows.append(
                    f"| {name} | {statistics.median(walls):.2f} s | "
                    f"{min(walls):.2f}-{max(walls):.2f} s | {statistics.median(stages):.2f} s | "
                    f"{last['code']} | {last.get('valid')} | {', '.join(ran_out) or '-'} |"
                )
    label = f" ({opts.label})" if opts.label else ""
    body = "\n".join(
        [
            f"## Signal latency{label}",
            "",
            f"Machine: {machine()}, shared with other jobs (medians of {opts.repeat} runs per "
            "row, the cases interleaved). Command: `python benchmarks/interrupt/"
            f"bench_interrupt.py --repeat {opts.repeat}`.",
            "",
            "| stage | signal | latency (median) | range | exit | traceback | left behind |",
            "|---|---|---|---|---|---|---|",
            *rows,
            "",
            *(
                [
                    "`--time-limit 1` when the geometry takes long:",
                    "",
                    "| input | wall (median) | range | stages (no writing) | exit | valid | "
                    "ran out in |",
                    "|---|---|---|---|---|---|---|",
                    *limit_rows,
                ]
                if limit_rows
                else []
            ),
        ]
    )
    print(body)
    if not opts.no_write:
        name = "interrupt" + ("-" + opts.label.replace(" ", "-") if opts.label else "")
        write_section(HERE / "README.md", name, body, heading="# Interrupt latency")


if __name__ == "__main__":
    os.environ.setdefault("PYTHONUNBUFFERED", "1")
    main()
