"""The ``actmap`` command line: ``actmap run``, ``actmap bench``, ``actmap actuation``.

Progress goes to stderr; results go to the output folder (and a one-line summary to stdout).
Bad input exits with status 2 and a one-line message naming the file or key.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from ._errors import InputError

__all__ = ["main"]


class _Progress:
    """Stage-by-stage progress on stderr (silent with --quiet)."""

    def __init__(self, quiet: bool) -> None:
        self.quiet = quiet
        self.start = time.perf_counter()

    def __call__(self, stage: str, detail: str = "") -> None:
        if not self.quiet:
            elapsed = time.perf_counter() - self.start
            print(f"[{elapsed:7.2f} s] {stage}{': ' + detail if detail else ''}", file=sys.stderr,
                  flush=True)


def _cmd_run(args: argparse.Namespace) -> int:
    from .mapm import MapmConfig, plan_scenario
    from .scenario import load_scenario

    progress = _Progress(args.quiet)
    scenario = load_scenario(args.scenario)
    out = Path(args.out) if args.out else Path("out") / scenario.name
    config = MapmConfig(strategy=args.strategy, costs=args.costs, centralized=args.centralized,
                        time_limit=args.time_limit, improve=not args.no_improve)
    result = plan_scenario(scenario, config=config, progress=progress, out_dir=out)
    summary = {k: result.report[k] for k in ("valid", "plan_length", "makespan", "goals")}
    summary["total_time_s"] = round(result.report["times"]["total"], 3)
    summary["out"] = str(out)
    print(json.dumps(summary))
    return 0 if result.report["valid"] else 1


def _cmd_actuation(args: argparse.Namespace) -> int:
    from .mapm import write_actuation_summary
    from .scenario import load_scenario

    scenario = load_scenario(args.scenario)
    out = Path(args.out) if args.out else Path("out") / f"{scenario.name}-actuation"
    summary = write_actuation_summary(scenario, out)
    print(json.dumps({"out": str(out), "goals": summary["goals"],
                      "unfeasible_goals": len(summary["unfeasible_goals"])}))
    return 0


def _cmd_bench(args: argparse.Namespace) -> int:
    from .bench import CONFIGS, run_bench

    configs = args.configs or list(CONFIGS)
    unknown = [c for c in configs if c not in CONFIGS]
    if unknown:
        raise InputError(f"--configs: unknown configuration(s) {unknown}; known: {list(CONFIGS)}")
    scenarios = args.scenarios or sorted(
        str(p) for p in (Path(__file__).resolve().parent / "data" / "scenarios").glob("*.yaml")
    )
    run_bench(scenarios, configs, out_dir=Path(args.out), time_limit=args.time_limit,
              progress=_Progress(args.quiet))
    return 0


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="actmap",
        description="Heterogeneous multi-robot coverage planning with actuation maps (MAPM).",
    )
    sub = parser.add_subparsers(dest="command", required=True)

    run = sub.add_parser("run", help="plan one scenario: assignment, planning, merge, "
                         "validation, parallelisation; writes PDDL, plans, report.json, map.png")
    run.add_argument("scenario", help="scenario YAML file")
    run.add_argument("--strategy", choices=["lb", "bc", "makespan"], default="lb",
                     help="goal assignment: Load-Balance (default), Best-Cost, or makespan "
                     "(goals, stops and their order chosen for the fewest parallel steps)")
    run.add_argument("--costs", choices=["am", "task", "relaxed", "hadd"], default="am",
                     help="cost source: actuation-map estimates (default, the paper's EC), the "
                     "exact cell-graph cost of each goal (task), a relaxed plan per robot-goal "
                     "pair (the paper without EC), or h_add")
    run.add_argument("--centralized", action="store_true",
                     help="plan the full task with one search instead (the paper's LAMA column)")
    run.add_argument("--no-improve", action="store_true",
                     help="keep each robot's search plan as found (the paper's pipeline), "
                     "without re-ordering its stops on the cell graph")
    run.add_argument("--time-limit", type=float, default=None, metavar="S",
                     help="wall-clock limit in seconds for each search")
    run.add_argument("--out", metavar="DIR", help="output folder (default: out/<scenario name>)")
    run.add_argument("--quiet", action="store_true", help="no progress on stderr")
    run.set_defaults(func=_cmd_run)

    act = sub.add_parser("actuation", help="actuation maps and estimated costs only: "
                         "writes map.png and summary.json")
    act.add_argument("scenario", help="scenario YAML file")
    act.add_argument("--out", metavar="DIR", help="output folder")
    act.set_defaults(func=_cmd_actuation)

    bench = sub.add_parser("bench", help="run the paper's configurations and write its Tables "
                           "I-IV as Markdown, CSV and JSON")
    bench.add_argument("scenarios", nargs="*", help="scenario files (default: the shipped ones)")
    bench.add_argument("--configs", nargs="+", metavar="NAME",
                       help="configurations (default: all: LB-EC BC-EC LB BC centralized)")
    bench.add_argument("--time-limit", type=float, default=300.0, metavar="S",
                       help="wall-clock limit per run (default 300)")
    bench.add_argument("--out", default="out/bench", metavar="DIR", help="output folder")
    bench.add_argument("--quiet", action="store_true", help="no progress on stderr")
    bench.set_defaults(func=_cmd_bench)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``actmap`` console script."""
    args = _parser().parse_args(argv)
    try:
        return int(args.func(args))
    except InputError as err:
        print(f"actmap {args.command}: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
