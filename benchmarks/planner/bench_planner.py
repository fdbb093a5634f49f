"""actmap-plan against Fast Downward's lama-first on the same PDDL files.

Both planners run as subprocesses on the same domain/problem files; wall time is each process
end to end (process start, parsing, translation/grounding, search, writing the plan). The IPC
tasks are the in-repo copies in tests/fixtures/ipc (the first five problems per domain), the
authors' tasks those in benchmarks/reference. Results: a Markdown table written into
benchmarks/README.md between ``<!-- planner:begin -->`` and ``<!-- planner:end -->``.

Fast Downward comes from the optional ``peers`` extra (``pip install up-fast-downward``);
without it only actmap-plan runs.

    python benchmarks/planner/bench_planner.py [--per-domain N<=5] [--time-limit 60]
        [--coverage 20x20r2,40x40r3,60x60r3] [--no-fd] [--no-readme]
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))
from actmap_plan import PlannerRun, run_actmap_plan  # noqa: E402
from peers import fd_driver, run_fast_downward  # noqa: E402
from reference import problems_dir  # noqa: E402
from report import write_section  # noqa: E402

# In-repo copies only: the tests' IPC fixtures (each domain's first five problems, source in
# tests/fixtures/ipc/README.md) and the authors' generated tasks (benchmarks/reference).
IPC = ROOT / "tests" / "fixtures" / "ipc"
IPC_PER_DOMAIN = 5
COVERAGE_DOMAIN = ROOT / "data" / "domains" / "coverage.pddl"
# The paper's coverage domain under the authors' names, to read their problem files as they are.
AUTHORS_DOMAIN = """(define (domain robot-building)
  (:requirements :strips :typing)
  (:types robot waypoint)
  (:predicates (at ?r - robot ?w - waypoint) (available ?r - robot)
    (connected ?r - robot ?from ?to - waypoint) (visible ?r - robot ?from ?to - waypoint)
    (visited ?w - waypoint))
  (:action navigate :parameters (?r - robot ?from ?to - waypoint)
    :precondition (and (available ?r) (at ?r ?from) (connected ?r ?from ?to))
    :effect (and (not (at ?r ?from)) (at ?r ?to)))
  (:action look-at-point :parameters (?r - robot ?at ?w - waypoint)
    :precondition (and (available ?r) (at ?r ?at) (visible ?r ?at ?w))
    :effect (visited ?w)))
"""
README = ROOT / "benchmarks" / "README.md"


def run_fd(driver: Path, domain: Path, problem: Path, time_limit: float) -> PlannerRun:
    peer = run_fast_downward(driver, domain, problem, time_limit)
    return PlannerRun(peer.solved, peer.wall, len(peer.plan) if peer.solved else None,
                      peer.expansions)


def coverage_problem(rows: int, cols: int, radius: int) -> str:
    """One robot on a rows x cols waypoint grid with walls (every 10 rows and columns, with
    2-waypoint doors); 8-connected navigation between free waypoints; a waypoint actuates the
    free waypoints within `radius` (Euclidean, in waypoints); every free waypoint is a goal."""

    def free(i: int, j: int) -> bool:
        wall_row = i % 10 == 9 and j % 10 not in (4, 5)
        wall_col = j % 10 == 9 and i % 10 not in (4, 5)
        return not (wall_row or wall_col)

    cells = [(i, j) for i in range(rows) for j in range(cols) if free(i, j)]
    name = {c: f"wp_{c[0]}_{c[1]}" for c in cells}
    lines = [
        "(define (problem coverage-grid) (:domain coverage)",
        "(:objects r1 - robot " + " ".join(name.values()) + " - waypoint)",
        f"(:init (at r1 {name[cells[0]]})",
    ]
    cellset = set(cells)
    for i, j in cells:
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                n = (i + di, j + dj)
                if (di or dj) and n in cellset:
                    lines.append(f"(connected r1 {name[(i, j)]} {name[n]})")
        for a in range(i - radius, i + radius + 1):
            for b in range(j - radius, j + radius + 1):
                if (a, b) in cellset and (a - i) ** 2 + (b - j) ** 2 <= radius * radius:
                    lines.append(f"(reachable r1 {name[(i, j)]} {name[(a, b)]})")
    lines.append(")")
    lines.append("(:goal (and " + " ".join(f"(actuated {name[c]})" for c in cells) + ")))")
    return "\n".join(lines)


def paper_cases(tmp: Path, per_robot: bool) -> list[tuple[str, Path, Path]]:
    """The paper's scenarios (authors' problem files): the full multi-robot task restricted to
    its achievable goals (as shipped, unreachable goals make it unsolvable), and, with
    `per_robot`, each robot's own task (the others unavailable, its achievable goals)."""
    from actmap.planning import Task, relaxed_costs

    domain = tmp / "robot-building.pddl"
    domain.write_text(AUTHORS_DOMAIN)
    cases = []
    for scenario in sorted(problems_dir().iterdir()):
        text = (scenario / "problem.pddl").read_text()
        # Known defect (reference README): robot2 starts on an undeclared waypoint.
        text = text.replace("waypoint3729_0", "waypoint3_7")
        head = text[: text.index("(:goal")]
        robots = re.findall(r"\(available (\S+)\)", head)
        variants = [("all", head)]
        if per_robot:
            for r in robots:
                others = [o for o in robots if o != r]
                variants.append(
                    (
                        r,
                        re.sub(
                            r"\(available (\S+)\)",
                            lambda m, others=others: "" if m.group(1) in others else m.group(0),
                            head,
                        ),
                    )
                )
        for name, init in variants:
            goals = re.findall(r"\(visited \S+\)", text[text.index("(:goal") :])
            probe = Task.from_pddl(domain, init + "(:goal (and " + " ".join(goals) + ")))")
            hmax = relaxed_costs(probe, "hmax")
            ok = [n for n, c in zip(probe.goal_names, hmax) if c >= 0]
            path = tmp / f"{scenario.name}-{name}.pddl"
            path.write_text(init + "(:goal (and " + " ".join(ok) + ")))")
            cases.append((f"paper/{scenario.name}/{name}", domain, path))
    return cases


def scenario_cases(tmp: Path) -> list[tuple[str, Path, Path]]:
    """The per-robot tasks that MAPM-LB-EC plans on the paper's six problems as actmap generates
    them (data/scenarios/*.yaml): each robot alone with the goals Load-Balance gave it, exactly
    the agents/<robot>.pddl files of an ``actmap run``."""
    from actmap.mapm import DOMAIN_PATH, plan_scenario

    cases = []
    for name in (f"{s}-{d}" for s in ("corridor", "extremities", "mutex") for d in ("high", "low")):
        result = plan_scenario(ROOT / "data" / "scenarios" / f"{name}.yaml", "lb", "am",
                               improve=False)
        for robot, text in result.agent_problems.items():
            path = tmp / f"{name}-{robot}.pddl"
            path.write_text(text)
            cases.append((f"ours/{name}/{robot}", DOMAIN_PATH, path))
    return cases


def _natural(p: Path) -> list[object]:
    return [int(x) if x.isdigit() else x for x in re.split(r"(\d+)", p.name)]


def ipc_cases(per_domain: int) -> list[tuple[str, Path, Path]]:
    if not 0 <= per_domain <= IPC_PER_DOMAIN:
        raise SystemExit(f"--per-domain: the copied IPC set ({IPC}) holds {IPC_PER_DOMAIN} "
                         f"problems per domain, got {per_domain}")
    cases = []
    for d in sorted(p for p in IPC.iterdir() if p.is_dir()):
        problems = sorted((p for p in d.glob("*.pddl") if "domain" not in p.name), key=_natural)
        for p in problems[:per_domain]:
            domain = next(
                c
                for c in (d / f"domain_{p.name}", d / f"{p.stem}-domain.pddl", d / "domain.pddl")
                if c.exists()
            )
            cases.append((f"{d.name}/{p.stem}", domain, p))
    return cases


def _fmt(run: PlannerRun | None) -> tuple[str, str, str]:
    if run is None:
        return ("-", "-", "-")
    if not run.solved:
        return (f"{run.wall:.2f} (unsolved)", "-", "-")
    return (f"{run.wall:.3f}", str(run.length), str(run.expansions))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-domain", type=int, default=5)
    parser.add_argument("--time-limit", type=float, default=60.0)
    parser.add_argument("--coverage", default="20x20r2,40x40r3,50x50r4")
    parser.add_argument("--paper", choices=("none", "full", "per-robot"), default="per-robot")
    parser.add_argument("--scenarios", choices=("none", "per-robot"), default="per-robot",
                        help="per-robot tasks MAPM-LB-EC generates on the paper's six problems")
    parser.add_argument("--no-fd", action="store_true")
    parser.add_argument("--no-readme", action="store_true")
    args = parser.parse_args()
    driver = None if args.no_fd else fd_driver()

    rows: list[tuple[str, PlannerRun, PlannerRun | None]] = []
    with tempfile.TemporaryDirectory() as tmp:
        cases = ipc_cases(args.per_domain)
        for spec in filter(None, args.coverage.split(",")):
            r, c, k = map(int, re.fullmatch(r"(\d+)x(\d+)r(\d+)", spec).groups())
            path = Path(tmp) / f"coverage-{spec}.pddl"
            path.write_text(coverage_problem(r, c, k))
            cases.append((f"coverage/{spec}", COVERAGE_DOMAIN, path))
        if args.paper != "none":
            cases.extend(paper_cases(Path(tmp), per_robot=args.paper == "per-robot"))
        if args.scenarios != "none":
            cases.extend(scenario_cases(Path(tmp)))
        for name, domain, problem in cases:
            ours = run_actmap_plan(domain, problem, args.time_limit)
            fd = run_fd(driver, domain, problem, args.time_limit) if driver else None
            rows.append((name, ours, fd))
            print(name, _fmt(ours), _fmt(fd), flush=True)

    table = [
        "| task | actmap-plan s | length | expansions | FD lama-first s | length | "
        "expansions | speed-up | length ratio |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for name, ours, fd in rows:
        speed = ratio = "-"
        if fd and fd.solved and ours.solved:
            speed = f"{fd.wall / ours.wall:.1f}x"
            if fd.length:
                ratio = f"{(ours.length or 0) / fd.length:.2f}"
        table.append(f"| {name} | " + " | ".join((*_fmt(ours), *_fmt(fd), speed, ratio)) + " |")

    def solved(coverage_tasks: bool) -> str:
        sel = [
            (o, f)
            for n, o, f in rows
            if n.startswith(("coverage/", "paper/", "ours/")) == coverage_tasks
        ]
        ours = sum(o.solved for o, _ in sel)
        fds = sum(bool(f and f.solved) for _, f in sel)
        return f"{ours}/{len(sel)} (FD: {fds if driver else '-'}/{len(sel)})"

    def target(prefix: str) -> str:
        pairs = [(o, f) for n, o, f in rows if n.startswith(prefix) and o.solved and f and f.solved]
        if not pairs:
            return ""
        speeds = [f.wall / o.wall for o, f in pairs]
        ratios = [(o.length or 0) / f.length for o, f in pairs if f.length]
        return (f"`{prefix}` tasks: speed-up {min(speeds):.1f}x to {max(speeds):.1f}x "
                f"(summed walls: {sum(f.wall for _, f in pairs):.2f} s FD vs "
                f"{sum(o.wall for o, _ in pairs):.2f} s ours), length ratio "
                f"{min(ratios):.2f} to {max(ratios):.2f} over {len(pairs)} tasks.")

    summary = [
        "",
        f"Solved: IPC {solved(False)}, coverage tasks (grids and paper) {solved(True)}.",
        *(line for line in (target("ours/"), target("paper/")) if line),
        "Wall time of each planner process end to end, one process per task, the same files for "
        "both: process start (FD: its Python driver, Python translator, then the search binary; "
        "actmap-plan: one native binary), parsing, grounding/translation, search, writing the "
        f"plan. Time limit {args.time_limit:g} s, first {args.per_domain} problems per IPC domain "
        "(the copies in tests/fixtures/ipc); "
        "coverage tasks `RxCrK` = R x C waypoints with walls, actuation radius K "
        "(bench_planner.py `coverage_problem`); `paper/S/all` = the authors' multi-robot "
        "problem of scenario S restricted to its achievable goals, `paper/S/robotK` = robot K "
        "alone with its achievable goals (domain: the paper's, under the authors' names); "
        "`ours/S/robotK` = the per-robot task MAPM-LB-EC generates and plans for scenario S "
        "(data/scenarios, domain data/domains/coverage.pddl). "
        "Speed-up = FD wall / actmap-plan wall; length ratio = actmap-plan length / FD length.",
        "Command: `python benchmarks/planner/bench_planner.py " + " ".join(sys.argv[1:]) + "`",
    ]
    text = "\n".join(["### Planner: actmap-plan vs Fast Downward lama-first", "", *table, *summary])
    print(text)
    if not args.no_readme:
        write_section(README, "planner", text)


if __name__ == "__main__":
    main()
