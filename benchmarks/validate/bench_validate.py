"""Benchmark: ``actmap-validate`` on a run's own outputs, 50 to 500 robots (issue 27).

Each fleet is the scale benchmark's synthetic warehouse (benchmarks/scale: 1700 x 1000 px at
0.05 m/px) with ``N`` robots placed by ``make_scenarios.fleet``'s rule (four robot sizes,
spread over the map) and waypoints every ``--spacing`` px (23: 500 robots write a problem of
about the issue's 381 MB); ``actmap run`` writes the run's folder once (kept in ``--work``),
and then the validator judges that folder's ``domain.pddl problem.pddl plan.txt``, each time a whole
``python -m actmap.validation`` process under ``/usr/bin/time -v``: wall time from start to exit
(interpreter start, reading, checking) and peak RSS.

Two validators are compared in the same run, interleaved (before, after, before, after, ...):
the package ``actmap.validation`` of the git revision ``--before`` and the one of the worktree,
each laid over the same copy of the installed ``actmap`` package, so that nothing else differs.
A variant that exceeds ``--timeout`` s (the issue's 60 s) or ``--memory-gb`` (a ulimit on its
address space, so that the old reader cannot take the machine) is reported as such.

Writes the table into benchmarks/validate/README.md between ``<!-- validate:begin -->`` and
``<!-- validate:end -->``.

Usage: python benchmarks/validate/bench_validate.py [--robots 50 500] [--spacing 23]
       [--repeat 3] [--before REV] [--work DIR] [--no-write]
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tarfile
import tempfile
from io import BytesIO
from pathlib import Path
from typing import Any

import actmap
import actmap.scenario
import numpy as np
import yaml
from PIL import Image

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "benchmarks" / "scale"))
from bench_scale import RESOLUTION, fits, warehouse  # noqa: E402
from make_scenarios import CLEARANCE_M, SIZES  # noqa: E402

README = HERE / "README.md"
BEGIN, END = "<!-- validate:begin -->", "<!-- validate:end -->"


def fleet(occ: np.ndarray, occupancy: actmap.OccupancyMap, n: int) -> list[dict[str, Any]]:
    """``n`` robots by make_scenarios.fleet's rule (sizes in turn, each at the free pixel
    nearest to its lattice point that keeps the clearance from those before it), with each
    size's admissible pixels kept up to date as robots are placed (500 robots in seconds)."""
    rows, cols = occ.shape
    side = math.ceil(math.sqrt(n))
    lattice = [
        ((i + 0.5) * rows / side, (j + 0.5) * cols / side) for i in range(side) for j in range(side)
    ]
    order = sorted(range(len(lattice)), key=lambda k: ((k * 7) % len(lattice), k))
    clearance = actmap.scenario.metres_to_pixels(CLEARANCE_M, RESOLUTION)
    free: dict[int, np.ndarray] = {}
    for _, radius, _ in SIZES:
        px = actmap.scenario.metres_to_pixels(radius, RESOLUTION)
        free.setdefault(px, np.argwhere(fits(occ, px)))
    robots = []
    for k in range(n):
        name, radius, reach = SIZES[k % len(SIZES)]
        px = actmap.scenario.metres_to_pixels(radius, RESOLUTION)
        cand = free[px]
        if not len(cand):
            raise RuntimeError(f"no room for robot {k} ({name})")
        row, col = lattice[order[k % len(order)]]
        best = cand[int(np.argmin((cand[:, 0] - row) ** 2 + (cand[:, 1] - col) ** 2))]
        for other, c in free.items():
            far = (c[:, 0] - best[0]) ** 2 + (c[:, 1] - best[1]) ** 2 > (
                px + other + clearance
            ) ** 2
            free[other] = c[far]
        x, y = occupancy.pixel_to_world(int(best[0]), int(best[1]))
        robots.append(
            {
                "name": f"{name}{k + 1}",
                "radius": radius,
                "actuation_radius": reach,
                "start": [round(float(x), 3), round(float(y), 3)],
            }
        )
    return robots


def run_folder(work: Path, robots: int, spacing: int) -> Path:
    """The folder of one ``actmap run`` of the warehouse with ``robots`` robots (made once)."""
    out = work / f"run-{robots}-s{spacing}"
    if (out / "plan.txt").is_file():
        return out
    scenario = work / f"warehouse-{robots}-s{spacing}.yaml"
    if not scenario.is_file():
        png = work / "warehouse.png"
        occ = warehouse()
        if not png.is_file():
            grey = np.where(occ, 0, 255).astype(np.uint8)
            Image.fromarray(np.repeat(grey[..., None], 3, axis=2)).save(png, format="PNG")
        occupancy = actmap.load_map(png, resolution=RESOLUTION)
        spec = {
            "name": f"warehouse-{robots}",
            "map": png.name,
            "resolution": RESOLUTION,
            "waypoint_spacing": spacing,
            "robots": fleet(occ, occupancy, robots),
        }
        scenario.write_text(yaml.safe_dump(spec, sort_keys=False))
    print(f"actmap run {scenario.name} ...", flush=True)
    subprocess.run(
        [str(Path(sys.executable).with_name("actmap")), "run", str(scenario), "--out", str(out)],
        check=True,
        stdout=subprocess.DEVNULL,
    )
    return out


def overlay(package_dir: Path, validation: Path, into: Path) -> Path:
    """A copy of the installed ``actmap`` whose ``validation`` package is ``validation``;
    returns the folder to put on PYTHONPATH."""
    target = into / "actmap"
    shutil.copytree(package_dir, target, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.rmtree(target / "validation")
    shutil.copytree(validation, target / "validation", ignore=shutil.ignore_patterns("__pycache__"))
    return into


def validation_at(rev: str, into: Path) -> Path:
    """``python/actmap/validation`` of git revision ``rev``, extracted into ``into``."""
    archive = subprocess.run(
        ["git", "-C", str(ROOT), "archive", rev, "python/actmap/validation"],
        check=True,
        capture_output=True,
    ).stdout
    with tarfile.open(fileobj=BytesIO(archive)) as tar:
        tar.extractall(into, filter="data")
    return into / "python" / "actmap" / "validation"


def measure(path: Path, folder: Path, timeout: float, memory_gb: float) -> dict[str, Any]:
    """One validator process on ``folder``: wall s, peak RSS MiB, exit code, verdict line."""
    args = [str(folder / f) for f in ("domain.pddl", "problem.pddl", "plan.txt")]
    limit = int(memory_gb * 1024 * 1024)  # KiB for ulimit -v
    command = (
        f"ulimit -v {limit}; exec /usr/bin/time -v {sys.executable} -m actmap.validation "
        + " ".join(args)
    )
    env = dict(os.environ, PYTHONPATH=str(path))
    # A session of its own: on a timeout the whole group goes (time's child too).
    child = subprocess.Popen(
        ["bash", "-c", command],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    try:
        out, err = child.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(child.pid, signal.SIGKILL)
        child.communicate()
        return {"status": f"over {timeout:.0f} s", "wall": None, "rss": None}
    done = subprocess.CompletedProcess(child.args, child.returncode, out, err)
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", err)
    wall = re.search(
        r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", err
    )
    seconds = None
    if wall:
        seconds = int(wall.group(1) or 0) * 3600 + int(wall.group(2)) * 60 + float(wall.group(3))
    verdict = done.stdout.strip().splitlines()[-1] if done.stdout.strip() else ""
    if done.returncode == 0:
        status = re.sub(r" \(.*\)$", "", verdict)
    elif "MemoryError" in err or done.returncode in (-9, 137):
        status = f"out of memory ({memory_gb:g} GB)"
    else:
        status = f"exit {done.returncode}: " + (err.strip().splitlines() or [""])[0][:80]
    return {
        "status": status,
        "wall": seconds,
        "rss": int(rss.group(1)) / 1024 if rss else None,
    }


def baseline_rss(path: Path) -> float:
    """Peak RSS (MiB) of the interpreter that has only imported the validator (and numpy)."""
    done = subprocess.run(
        ["/usr/bin/time", "-v", sys.executable, "-c", "import actmap.validation, numpy"],
        env=dict(os.environ, PYTHONPATH=str(path)),
        capture_output=True,
        text=True,
        check=True,
    )
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", done.stderr)
    assert rss is not None
    return int(rss.group(1)) / 1024


def init_facts(problem: Path) -> int:
    """Lines of the problem's ``(:init`` section that hold a fact (the writer puts one a line)."""
    count, inside = 0, False
    with open(problem, encoding="utf-8") as handle:
        for line in handle:
            stripped = line.strip()
            if stripped.startswith("(:init"):
                inside = True
            elif inside and stripped.startswith("(:goal"):
                break
            elif inside and stripped.startswith("("):
                count += stripped.count("(")
    return count


def median(values: list[float | None]) -> float | None:
    known = [v for v in values if v is not None]
    return statistics.median(known) if len(known) == len(values) and known else None


def table(rows: list[dict[str, Any]], before: str, repeat: int) -> str:
    lines = [
        f"Machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores "
        f"(shared with other jobs), Linux, Python {platform.python_version()}. "
        f"Median of {repeat} runs of each, interleaved; *before* is `actmap.validation` at "
        f"`{before}`, *after* this tree's.",
        "",
        "| robots | problem MB | init facts | plan steps | before | before wall s "
        "| before peak RSS MiB | after | after wall s | after peak RSS MiB "
        "| after: RSS over the bare import, bytes / fact |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:

        def num(x: float | None, fmt: str) -> str:
            return "-" if x is None else format(x, fmt)

        per_fact = None
        if r["after_rss"]:
            per_fact = (r["after_rss"] - r["baseline"]) * 1024 * 1024 / r["facts"]
        cells = [f"{r['robots']}", f"{r['mb']:.0f}", f"{r['facts']:,}", f"{r['steps']:,}"]
        for name in ("before", "after"):
            cells.append(r[f"{name}_status"])
            cells.append(num(r[f"{name}_wall"], ".1f"))
            cells.append(num(r[f"{name}_rss"], ",.0f"))
        cells.append(num(per_fact, ".0f"))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def shipped_lap(path: Path, scenario: Path, out: Path) -> tuple[float, float]:
    """One ``actmap run`` of a shipped scenario with the validator at ``path``: the run's own
    ``validation`` lap (the merged plan judged on the task model, as in every run) and the
    text path ``validate(domain.pddl, problem.pddl, plan.txt)`` on the folder it wrote, both
    in seconds, in one child process."""
    code = (
        "import json, subprocess, sys, time\n"
        "from actmap.cli import main\n"
        "from actmap.validation import validate\n"
        "try:\n"
        "    main(['run', sys.argv[1], '--out', sys.argv[2], '--force', '--quiet'])\n"
        "except SystemExit:\n"
        "    pass\n"
        "lap = json.load(open(sys.argv[2] + '/report.json'))['times']['validation']\n"
        "d = sys.argv[2]\n"
        "t = time.perf_counter()\n"
        "assert validate(d + '/domain.pddl', d + '/problem.pddl', d + '/plan.txt').valid\n"
        "print(lap, time.perf_counter() - t)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code, str(scenario), str(out)],
        env=dict(os.environ, PYTHONPATH=str(path)),
        capture_output=True,
        text=True,
        check=True,
    )
    lap, text = done.stdout.split()[-2:]
    return float(lap), float(text)


def shipped_table(names: list[str], paths: dict[str, Path], repeat: int) -> str:
    lines = [
        "In-run validation on shipped scenarios: the run's `validation` lap (the task model, "
        "no text) and `validate()` on the folder's PDDL files, each the median of "
        f"{repeat} runs, before and after interleaved.",
        "",
        "| scenario | lap before ms | lap after ms | files before ms | files after ms |",
        "|---|---|---|---|---|",
    ]
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            laps: dict[str, list[tuple[float, float]]] = {"before": [], "after": []}
            for _ in range(repeat):
                for variant, path in paths.items():
                    out = Path(tmp) / f"{name}-{variant}"
                    laps[variant].append(
                        shipped_lap(path, ROOT / "data" / "scenarios" / f"{name}.yaml", out)
                    )
            cells = [name]
            for index in (0, 1):
                for variant in ("before", "after"):
                    value = statistics.median(lap[index] for lap in laps[variant])
                    cells.append(f"{value * 1000:.1f}")
            lines.append("| " + " | ".join(cells) + " |")
            print(lines[-1], flush=True)
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--robots", type=int, nargs="+", default=[50, 500])
    parser.add_argument("--spacing", type=int, default=23, help="waypoint spacing, px")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--before", default="c97e05b", help="git revision of the old validator")
    parser.add_argument(
        "--work", type=Path, default=Path(tempfile.gettempdir()) / "actmap-bench-validate"
    )
    parser.add_argument("--timeout", type=float, default=90.0)
    parser.add_argument("--memory-gb", type=float, default=6.0)
    parser.add_argument(
        "--shipped",
        nargs="*",
        default=["corridor-low", "depot", "depot-fleet", "lab-low"],
    )
    parser.add_argument("--no-write", action="store_true")
    args = parser.parse_args()
    args.work.mkdir(parents=True, exist_ok=True)
    package_dir = Path(actmap.__file__).resolve().parent
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        before_path = overlay(
            package_dir, validation_at(args.before, Path(tmp) / "src"), Path(tmp) / "before"
        )
        after_path = overlay(
            package_dir, ROOT / "python" / "actmap" / "validation", Path(tmp) / "after"
        )
        for robots in args.robots:
            folder = run_folder(args.work, robots, args.spacing)
            problem = folder / "problem.pddl"
            steps = sum(1 for line in open(folder / "plan.txt") if line.startswith("("))
            runs: dict[str, list[dict[str, Any]]] = {"before": [], "after": []}
            for _ in range(args.repeat):
                for name, path in (("before", before_path), ("after", after_path)):
                    result = measure(path, folder, args.timeout, args.memory_gb)
                    print(robots, name, result, flush=True)
                    runs[name].append(result)
            row: dict[str, Any] = {
                "robots": robots,
                "mb": problem.stat().st_size / 1e6,
                "facts": init_facts(problem),
                "steps": steps,
                "baseline": baseline_rss(after_path),
            }
            for name, results in runs.items():
                statuses = {r["status"] for r in results}
                row[f"{name}_status"] = " / ".join(sorted(statuses))
                row[f"{name}_wall"] = median([r["wall"] for r in results])
                row[f"{name}_rss"] = median([r["rss"] for r in results])
            rows.append(row)
        shipped = shipped_table(
            args.shipped, {"before": before_path, "after": after_path}, args.repeat
        )
    text = table(rows, args.before, args.repeat) + "\n\n" + shipped
    print(text)
    if not args.no_write:
        readme = README.read_text()
        start, end = readme.index(BEGIN) + len(BEGIN), readme.index(END)
        README.write_text(readme[:start] + "\n" + text + "\n" + readme[end:])


if __name__ == "__main__":
    main()
