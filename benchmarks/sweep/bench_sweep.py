"""The sweep engines' cost: a sweep of shipped sites x teams (sweep_200.yaml: 4 sites x 50 teams
= 200 runs) on the local process pool and on a local Ray instance, with 1 and 2 workers.

Per configuration: the engine's wall time (from ``actmap.sweep`` called to its return, into a
fresh folder: worker start-up, every run, the results written after each run, pareto.png; for
Ray the ``ray.init`` before it is timed apart), the sum of the runs' own times (each run's
``wall_s``: placing the team, ``plan_scenario`` in the worker), throughput, and the engine's
overhead per run = (workers x engine wall - sum of run times) / runs, i.e. the worker-seconds
not spent inside a run, against the mean run time. Whether every configuration's rows equal the
first one's (all columns but wall_s) is checked too.

    .venv/bin/python benchmarks/sweep/bench_sweep.py              # the full 200 runs
    .venv/bin/python benchmarks/sweep/bench_sweep.py --max-runs 40 --configs pool-1 pool-2

writes the table between the markers of benchmarks/sweep/README.md and results.json beside it.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
SWEEP = HERE / "sweep_200.yaml"
CONFIGS = ("pool-1", "pool-2", "ray-1", "ray-2")
BEGIN, END = "<!-- bench_sweep: begin -->", "<!-- bench_sweep: end -->"


def measure(config: str, max_runs: int | None) -> tuple[dict[str, Any], Any]:
    import actmap

    engine, workers = config.split("-")
    count = int(workers)
    ray_init = None
    with tempfile.TemporaryDirectory() as out:
        if engine == "ray":
            import ray

            t0 = time.perf_counter()
            ray.init(num_cpus=count, include_dashboard=False, log_to_driver=False)
            ray_init = time.perf_counter() - t0
        try:
            t0 = time.perf_counter()
            frame = actmap.sweep(
                SWEEP,
                out,
                max_runs=max_runs,
                workers=count,
                ray="local" if engine == "ray" else None,
                progress=True,
            )
            wall = time.perf_counter() - t0
        finally:
            if engine == "ray":
                ray.shutdown()
    runs = len(frame)
    own = float(frame["wall_s"].sum())
    overhead = (count * wall - own) / runs
    return {
        "config": config,
        "runs": runs,
        "failed": int(frame["error"].notna().sum()),
        "engine_wall_s": wall,
        "ray_init_s": ray_init,
        "runs_own_s": own,
        "mean_run_s": own / runs,
        "runs_per_min": 60 * runs / wall,
        "overhead_per_run_s": overhead,
        "overhead_pct": 100 * overhead / (own / runs),
    }, frame


def table(rows: list[dict[str, Any]], same: dict[str, bool | None]) -> str:
    head = (
        "| engine, workers | runs | engine wall (s) | ray.init (s) | sum of runs' own time (s) "
        "| mean run (s) | runs/min | overhead per run (s) | overhead / mean run | rows equal "
        "| measured |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n"
    )
    lines = []
    for r in rows:
        init = f"{r['ray_init_s']:.1f}" if r["ray_init_s"] is not None else "-"
        lines.append(
            f"| {r['config']} | {r['runs']} | {r['engine_wall_s']:.1f} | {init} | "
            f"{r['runs_own_s']:.1f} | {r['mean_run_s']:.2f} | {r['runs_per_min']:.1f} | "
            f"{r['overhead_per_run_s']:.3f} | {r['overhead_pct']:.1f} % | "
            f"{ {True: 'yes', False: 'NO', None: '-'}[same[r['config']]] } | {r.get('date', '-')} |"
        )
    return head + "\n".join(lines) + "\n"


def _kept_rows(measured: list[str]) -> list[dict[str, Any]]:
    """The committed rows of the configurations not measured now: a run of some of them
    (``--configs``) replaces only theirs."""
    try:
        old = json.loads((HERE / "results.json").read_text())
    except (OSError, ValueError):
        return []
    return [
        {**row, "date": row.get("date", old.get("meta", {}).get("date"))}
        for row in old.get("rows", [])
        if row.get("config") not in measured
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-runs", type=int, default=None, help="a budget (default: all 200)")
    parser.add_argument("--configs", nargs="+", default=list(CONFIGS), choices=CONFIGS)
    args = parser.parse_args()
    date = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    rows, frames = [], {}
    for config in args.configs:
        row, frame = measure(config, args.max_runs)
        row["date"] = date
        rows.append(row)
        frames[config] = frame.drop(columns=["wall_s"]).sort_values("run_id").reset_index(drop=True)
        print(json.dumps(row), flush=True)
    first = frames[args.configs[0]]
    same: dict[str, bool | None] = {c: bool(f.equals(first)) for c, f in frames.items()}
    kept = _kept_rows(args.configs)
    same.update({r["config"]: None for r in kept})  # not compared: another run
    rows = sorted(rows + kept, key=lambda r: CONFIGS.index(r["config"]))
    load = os.getloadavg()
    meta = {
        "machine": f"{platform.machine()}, {os.cpu_count()} cores",
        "load_average_after": [round(v, 2) for v in load],
        "max_runs": args.max_runs,
        "date": date,
        "configs_measured": args.configs,
    }
    (HERE / "results.json").write_text(json.dumps({"meta": meta, "rows": rows}, indent=2) + "\n")
    note = (
        f"Measured {meta['date']} on {meta['machine']} (load average afterwards "
        f"{', '.join(str(v) for v in meta['load_average_after'])}: the machine is shared), "
        f"`{'--max-runs ' + str(args.max_runs) if args.max_runs else 'all runs'}`"
        + (
            f"; {', '.join(r['config'] for r in kept)} kept from an earlier run (see its date)"
            if kept
            else ""
        )
        + ".\n\n"
    )
    readme = HERE / "README.md"
    text = readme.read_text()
    before, _, rest = text.partition(BEGIN)
    _, _, after = rest.partition(END)
    readme.write_text(before + BEGIN + "\n" + note + table(rows, same) + END + after)


if __name__ == "__main__":
    main()
