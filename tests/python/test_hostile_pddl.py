"""Hostile input to the planner and the validator: typed errors naming the file, line or
argument, never a crash, a hang, a wrapped integer or a silently ignored limit (issue 7)."""

from __future__ import annotations

import math
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

import pytest
from actmap import InputError, PddlError, PlanningError, _core, validation
from actmap.coverage import coverage_problem, single_robot_problem
from actmap.mapm import plan_scenario
from actmap.planning import Task, relaxed_costs, solve, solve_many
from actmap.validation.cli import EXIT_BAD_INPUT, EXIT_INVALID
from hostile_tasks import (
    BLOWUP_DOMAIN,
    SMALL_DOMAIN,
    blowup_problem,
    nested_and,
    small_problem,
)

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
ACTMAP_PLAN = BIN / "actmap-plan"
ACTMAP_VALIDATE = BIN / "actmap-validate"
SCENARIO = ROOT / "data" / "scenarios" / "corridor-low.yaml"

DEEP_GOAL = small_problem(nested_and(100_000, "(q a)"))
DEEP_PRECONDITION = (
    "(define (domain d) (:predicates (p ?x) (q ?x))\n(:action act :parameters (?x) "
    f":precondition {nested_and(100_000, '(p ?x)')} :effect (q ?x)))"
)


def on_small_stack(fn, stack_bytes: int = 512 * 1024):
    """Runs ``fn`` in a Python thread with a small stack and returns (value, exception)."""
    out: dict[str, object] = {}

    def body() -> None:
        try:
            out["value"] = fn()
        except BaseException as exc:  # noqa: BLE001 - handed back to the test
            out["error"] = exc

    old = threading.stack_size(stack_bytes)
    try:
        thread = threading.Thread(target=body)
        thread.start()
    finally:
        threading.stack_size(old)
    thread.join()
    return out.get("value"), out.get("error")


def plan_cli(*args: str, timeout: float = 60) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(ACTMAP_PLAN), *args], capture_output=True, text=True, timeout=timeout, check=False
    )


def write(tmp_path: Path, name: str, text: str) -> str:
    path = tmp_path / name
    path.write_text(text)
    return str(path)


# ---- deep nesting ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    "domain, problem, where",
    [
        (SMALL_DOMAIN, DEEP_GOAL, "<problem>:2:"),
        (DEEP_PRECONDITION, small_problem(), "<domain>:2:"),
    ],
)
def test_deep_nesting_is_a_pddl_error_in_a_small_thread(
    domain: str, problem: str, where: str
) -> None:
    _, error = on_small_stack(lambda: Task.from_pddl(domain, problem))
    assert isinstance(error, PddlError), error
    assert str(error).startswith(where)
    assert "nested deeper than 1000 levels" in str(error)


@pytest.mark.parametrize(
    "domain, problem", [(SMALL_DOMAIN, DEEP_GOAL), (DEEP_PRECONDITION, small_problem())]
)
def test_validator_refuses_deep_nesting_in_a_small_thread(domain: str, problem: str) -> None:
    def read() -> object:
        return validation.parse_problem(problem, validation.parse_domain(domain))

    _, error = on_small_stack(read)
    assert isinstance(error, PddlError), error
    assert "nested deeper than 1000 levels" in str(error)


def test_nesting_under_the_limit_works_in_both_readers() -> None:
    problem = small_problem(nested_and(990, "(q a)"))
    task, error = on_small_stack(lambda: Task.from_pddl(SMALL_DOMAIN, problem))
    assert error is None and task.goal_names == ["(q a)"]
    model, error = on_small_stack(
        lambda: validation.parse_problem(problem, validation.parse_domain(SMALL_DOMAIN))
    )
    assert error is None and [str(g) for g in model.goal] == ["(q a)"]


def test_actmap_validate_exits_bad_input_not_invalid_on_deep_nesting(tmp_path: Path) -> None:
    d = write(tmp_path, "d.pddl", SMALL_DOMAIN)
    p = write(tmp_path, "p.pddl", DEEP_GOAL)
    plan = write(tmp_path, "plan.txt", "(act a)\n")
    run = subprocess.run(
        [str(ACTMAP_VALIDATE), d, p, plan], capture_output=True, text=True, timeout=60, check=False
    )
    assert run.returncode == EXIT_BAD_INPUT != EXIT_INVALID, run.stderr
    assert "p.pddl:2: parentheses nested deeper than 1000 levels" in run.stderr
    helped = subprocess.run(
        [str(ACTMAP_VALIDATE), "--help"], capture_output=True, text=True, timeout=60, check=True
    )
    for line in (
        "0  the plan is valid",
        "1  the plan is invalid",
        "2  bad input",
        "3  internal error",
    ):
        assert line in helped.stdout


def test_actmap_plan_refuses_deep_nesting(tmp_path: Path) -> None:
    run = plan_cli(write(tmp_path, "d.pddl", SMALL_DOMAIN), write(tmp_path, "p.pddl", DEEP_GOAL))
    assert run.returncode == 2, run.stderr
    assert "p.pddl:2:4999: parentheses nested deeper than 1000 levels" in run.stderr


# ---- silently wrong problems -----------------------------------------------------------------

BAD_PROBLEMS = [
    (small_problem(domain="other"), "for domain 'other'", 1),
    (small_problem(objects="a b a"), "object 'a'", 1),
    ("(define (problem pr) (:domain d) (:objects a) (:init (p a)))", "no (:goal", 1),
    (
        "(define (problem pr) (:domain d) (:objects a) (:init (p a)) (:goal (q a)) (:goal (p a)))",
        "twice",
        1,
    ),
]


@pytest.mark.parametrize("problem, words, line", BAD_PROBLEMS)
def test_native_reader_refuses(problem: str, words: str, line: int) -> None:
    with pytest.raises(PddlError, match=rf"^<problem>:{line}:\d+: .*" + words.replace("(", r"\(")):
        Task.from_pddl(SMALL_DOMAIN, problem)


@pytest.mark.parametrize("problem, words, line", BAD_PROBLEMS)
def test_validator_reader_refuses(problem: str, words: str, line: int) -> None:
    domain = validation.parse_domain(SMALL_DOMAIN)
    with pytest.raises(
        PddlError,
        match=rf"^<problem>:{line}: .*"
        + words.replace("(", r"\(").replace("no \\(:goal", "no '\\(:goal"),
    ):
        validation.parse_problem(problem, domain)


def test_constant_redeclared_as_object_is_refused_by_both_readers() -> None:
    domain = SMALL_DOMAIN.replace("(:predicates", "(:constants a) (:predicates")
    problem = small_problem(objects="b a")
    with pytest.raises(PddlError, match=r"<problem>:1:\d+: object 'a' declared twice"):
        Task.from_pddl(domain, problem)
    with pytest.raises(PddlError, match=r"<problem>:1: object 'a' is declared twice"):
        validation.parse_problem(problem, validation.parse_domain(domain))


def test_actmap_plan_refuses_a_problem_of_another_domain(tmp_path: Path) -> None:
    run = plan_cli(
        write(tmp_path, "d.pddl", SMALL_DOMAIN),
        write(tmp_path, "p.pddl", small_problem(domain="other")),
    )
    assert run.returncode == 2
    assert (
        "p.pddl:1:31: the problem is for domain 'other' but the domain given is 'd'" in run.stderr
    ), run.stderr


# ---- messages --------------------------------------------------------------------------------


def test_a_huge_token_is_cut_in_every_message(tmp_path: Path) -> None:
    token = "x" * 5_000_000
    problem = small_problem(f"({token} a)")
    with pytest.raises(PddlError) as native:
        Task.from_pddl(SMALL_DOMAIN, problem)
    with pytest.raises(PddlError) as ours:
        validation.parse_problem(problem, validation.parse_domain(SMALL_DOMAIN))
    run = plan_cli(write(tmp_path, "d.pddl", SMALL_DOMAIN), write(tmp_path, "p.pddl", problem))
    for message in (str(native.value), str(ours.value), run.stderr):
        assert "x" * 60 + "..." in message and "x" * 61 not in message
        assert len(message) < 400


# ---- limits and argument types of the planning API -------------------------------------------


@pytest.fixture(scope="module")
def small_task() -> Task:
    return Task.from_pddl(SMALL_DOMAIN, small_problem())


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"time_limit": math.nan}, "time_limit"),
        ({"time_limit": math.inf}, "time_limit"),
        ({"time_limit": -1}, "time_limit"),
        ({"time_limit": "5"}, "time_limit"),
        ({"time_limit": True}, "time_limit"),
        ({"max_expansions": 2.7}, "max_expansions"),
        ({"max_expansions": 2**70}, "max_expansions"),
        ({"max_expansions": "3"}, "max_expansions"),
        ({"max_expansions": 0}, "max_expansions"),
        ({"memory_limit_mb": 2**50}, "memory_limit_mb"),
        ({"memory_limit_mb": 1.5}, "memory_limit_mb"),
        ({"landmarks": "many"}, "landmarks"),
        ({"preferred_operators": "yes"}, "preferred_operators"),
        ({"stop": object()}, "stop"),
    ],
)
def test_bad_limits_and_options_name_the_argument(
    small_task: Task, kwargs: dict, name: str
) -> None:
    with pytest.raises(InputError, match=name):
        solve(small_task, **kwargs)
    with pytest.raises(InputError, match=name):
        solve_many([small_task], **kwargs)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda t: solve("task"), "task"),
        (lambda t: solve(t._core_task), "task"),
        (lambda t: solve_many([t, 3]), r"tasks\[1\]"),
        (lambda t: solve_many(5), "tasks"),
        (lambda t: Task.from_pddl(3, small_problem()), "domain"),
        (lambda t: Task.from_pddl(SMALL_DOMAIN, None), "problem"),
        (
            lambda t: Task.from_pddl(SMALL_DOMAIN, small_problem(), time_limit=math.nan),
            "time_limit",
        ),
        (lambda t: Task.from_pddl(SMALL_DOMAIN, small_problem(), stop="now"), "stop"),
        (lambda t: relaxed_costs(t, kind="hsum"), "kind"),
        (lambda t: t.fact_index(5), "name"),
        (lambda t: Task.from_strips(["(a)"], [0.5], [], []), "fact id"),
        (lambda t: Task.from_strips("(a)", [0], [], []), "facts"),
        (lambda t: coverage_problem(None), "grid"),
    ],
)
def test_wrong_argument_types_are_typed_errors(small_task: Task, call, name: str) -> None:
    with pytest.raises(InputError, match=name):
        call(small_task)


@pytest.mark.parametrize("index", [10**12, 2**40, -1, 99])
def test_index_arguments_are_range_checked(small_task: Task, index: int) -> None:
    for method in ("fact_name", "operator_name", "operator"):
        with pytest.raises(IndexError):
            getattr(small_task, method)(index)
    core = small_task._core_task
    for method in (
        "fact_name",
        "operator_name",
        "preconditions",
        "negative_preconditions",
        "add_effects",
        "delete_effects",
    ):
        with pytest.raises((IndexError, TypeError)):  # TypeError: beyond a C++ long long
            getattr(core, method)(index)
    with pytest.raises(IndexError):
        _core.relaxed_costs(core, "hadd", [index])


def test_index_arguments_of_other_types_are_input_errors(small_task: Task) -> None:
    for bad in (1.5, True, "0", None):
        with pytest.raises(InputError, match="id must be an integer"):
            small_task.fact_name(bad)


def test_single_robot_problem_argument_types() -> None:
    import numpy as np  # noqa: PLC0415
    from actmap import actuation_map, waypoint_grid  # noqa: PLC0415 - only this test

    occupied = np.zeros((20, 20), dtype=bool)
    grid = waypoint_grid(occupied, [actuation_map(occupied, 1, (5, 5))], 5, names=["r1"])
    for robot, error in ((1.5, InputError), (True, InputError), (7, Exception)):
        with pytest.raises(error, match="robot"):
            single_robot_problem(grid, robot)
    goal = int(np.asarray(grid.goals)[0])
    with pytest.raises(InputError, match="goals"):
        single_robot_problem(grid, 0, [goal + 0.7])
    with pytest.raises(Exception, match="goal waypoint"):
        single_robot_problem(grid, 0, [2**70])
    with pytest.raises(InputError, match="require_feasible"):
        single_robot_problem(grid, 0, require_feasible="no")


# ---- limits that must hold -------------------------------------------------------------------


def test_from_pddl_time_limit_stops_a_grounding_blow_up() -> None:
    start = time.monotonic()
    with pytest.raises(PlanningError, match="time limit"):
        Task.from_pddl(BLOWUP_DOMAIN, blowup_problem(), time_limit=0.2)
    assert time.monotonic() - start < 10  # bounded: it stopped (not a speed test)


def test_actmap_plan_options_are_parsed_strictly(tmp_path: Path) -> None:
    d, p = write(tmp_path, "d.pddl", SMALL_DOMAIN), write(tmp_path, "p.pddl", small_problem())
    for args in (
        ["--time-limit", "nan"],
        ["--time-limit", "inf"],
        ["--max-expansions", "2.7"],
        ["--max-expansions", "1e30"],
        ["--memory-limit-mb", "-5"],
        ["--memory-limit-mb", str(2**41)],
    ):
        run = plan_cli(d, p, *args)
        assert run.returncode == 2, (args, run.stderr)
        assert args[0] in run.stderr


def run_timed(args: list[str], timeout: float = 60) -> tuple[int, float, str]:
    """Runs actmap-plan; returns (exit code, wall seconds, stderr)."""
    start = time.monotonic()
    run = plan_cli(*args, timeout=timeout)
    return run.returncode, time.monotonic() - start, run.stderr


def test_actmap_plan_time_limit_holds_through_grounding(tmp_path: Path) -> None:
    d, p = write(tmp_path, "d.pddl", BLOWUP_DOMAIN), write(tmp_path, "p.pddl", blowup_problem())
    code, wall, stderr = run_timed([d, p, "--time-limit", "1"])
    assert code == 11, stderr
    assert "limit: time" in stderr
    assert wall < 1 + 1.5  # within a second of the limit (plus process start), bounded


def test_actmap_plan_memory_limit_holds_through_grounding(tmp_path: Path) -> None:
    d, p = write(tmp_path, "d.pddl", BLOWUP_DOMAIN), write(tmp_path, "p.pddl", blowup_problem())
    limit_mb = 120
    # The native command the wheel installs beside the interpreter; it reports its own peak
    # (VmHWM), since ru_maxrss seen from here would also count this process.
    binary = Path(sys.executable).parent / "actmap-plan"
    run = subprocess.run(
        [str(binary), d, p, "--memory-limit-mb", str(limit_mb)],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert run.returncode == 11, run.stderr
    assert "limit: memory" in run.stderr
    peak = [
        int(line.split()[1]) for line in run.stderr.splitlines() if line.startswith("peak_rss_kb:")
    ]
    assert peak and 0 < peak[0] <= limit_mb * 1024 * 1.10, run.stderr  # within 10 %


# ---- actmap run: the planning wall clock -----------------------------------------------------


@pytest.mark.parametrize("centralized", [False, True])
def test_a_run_that_hits_its_time_limit_names_it(centralized: bool, tmp_path: Path) -> None:
    result = plan_scenario(
        SCENARIO, centralized=centralized, time_limit=0.0001, out_dir=tmp_path / "o"
    )
    # Its folder is an actmap output the next run replaces (an empty agents/ made it foreign).
    assert (
        plan_scenario(SCENARIO, time_limit=0.0001, out_dir=tmp_path / "o").out_dir == tmp_path / "o"
    )
    assert result.report["valid"] is False
    reason = result.report["reason"]
    assert "time limit of 0.0001 s reached" in reason
    assert "the run's whole wall clock" in reason
    assert all(f["limit"] == "time" for f in result.report["failures"])
    # The clock starts with the run: 0.1 ms are spent before the geometry is done (reading the
    # map alone takes milliseconds; 10 ms was not always enough on a fast machine, whose CI run
    # reached grounding), and nothing runs past it (no assignment, no search, no validation).
    assert result.report["failures"] == [
        {
            "robot": None,
            "status": "limit_reached",
            "limit": "time",
            "stage": "geometry",
            "time_limit": 0.0001,
        }
    ]
    assert reason.startswith("planning failed: run: time limit of 0.0001 s reached during geometry")
    assert result.report["robots"] == {} or all(
        "expansions" not in entry for entry in result.report["robots"].values()
    )


def test_a_stage_after_planning_that_overruns_the_limit_makes_the_run_invalid(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # The plans come in time; validation does not (it is made slow here): the limit bounds the
    # whole run, so the run is not valid, and the failure names the stage.
    import actmap.mapm as mapm

    real = mapm.validate_plans

    def slow(*args: object, **kwargs: object) -> object:
        time.sleep(3.0)
        return real(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(mapm, "validate_plans", slow)
    result = plan_scenario(SCENARIO, time_limit=2.5)
    assert result.report["valid"] is False
    (failure,) = result.report["failures"]
    assert failure == {
        "robot": None,
        "status": "limit_reached",
        "limit": "time",
        "stage": "validation",
        "time_limit": 2.5,
    }
    assert "reached during validation" in result.report["reason"]


def _run_with_a_30_s_lp(monkeypatch: pytest.MonkeyPatch) -> Any:
    """plan_scenario(SCENARIO) with an LP bound that takes 30 s; asserts the run did not wait
    for it (bounded, not a speed test)."""
    import actmap.bounds as bounds

    real = bounds._lp_bound
    release = threading.Event()

    def slow_lp(*args: object) -> object:
        release.wait(30.0)
        return real(*args)  # type: ignore[arg-type]

    monkeypatch.setattr(bounds, "_lp_bound", slow_lp)
    start = time.monotonic()
    try:
        result = plan_scenario(SCENARIO)
    finally:
        release.set()
    assert time.monotonic() - start < 20  # not the LP's 30 s
    return result


def test_the_lp_bound_never_holds_a_run_up(monkeypatch: pytest.MonkeyPatch) -> None:
    # An LP that would take 30 s: the run reports the cheap bounds and says so, instead of
    # waiting for it (it waited for the LP's whole time before).
    import actmap.run_bounds as run_bounds

    # This LP is small, which a run waits for (the same bound on any machine): as a large one.
    monkeypatch.setattr(run_bounds, "WAITED_LP_PAIRS", 0)
    result = _run_with_a_30_s_lp(monkeypatch)
    assert result.report["valid"] is True
    assert "LP left out: the run ended before it" in result.report["bounds"]["method"]
    assert result.report["bounds"]["makespan"] > 0  # the cheap bounds, still proven


def test_a_small_but_slow_lp_does_not_hold_a_run_up(monkeypatch: pytest.MonkeyPatch) -> None:
    # A small LP (waited for, so that its bound does not depend on the load) that is slow to
    # solve, as a maze's deep layers make it: waited for SMALL_LP_WAIT, not its 30 s.
    import actmap.run_bounds as run_bounds

    monkeypatch.setattr(run_bounds, "SMALL_LP_WAIT", 1.0)
    result = _run_with_a_30_s_lp(monkeypatch)
    assert "LP left out: the run ended before it" in result.report["bounds"]["method"]


def test_a_time_limit_of_centuries_is_no_limit() -> None:
    # 1e308 s overflowed the native deadline: every search "reached" it at once (valid: false),
    # and the run's timer raised OverflowError in its thread.
    task = Task.from_pddl(SMALL_DOMAIN, small_problem(), time_limit=1e308)
    assert solve(task, time_limit=1e308).status == "solved"
    assert plan_scenario(SCENARIO, time_limit=1e308).report["valid"] is True


def test_from_pddl_time_limit_counts_parsing() -> None:
    # A problem of a few hundred thousand init facts takes seconds to parse: the limit stops
    # the parser itself (it used to start counting at grounding).
    objects = " ".join(f"o{i}" for i in range(200_000))
    facts = " ".join(f"(p o{i})" for i in range(200_000))
    problem = f"(define (problem big) (:domain d) (:objects {objects}) (:init {facts}) (:goal (q)))"
    domain = (
        "(define (domain d) (:predicates (p ?x) (q))"
        " (:action a :parameters (?x) :precondition (p ?x) :effect (q)))"
    )
    start = time.monotonic()
    Task.from_pddl(domain, problem)
    parse_and_ground = time.monotonic() - start
    with pytest.raises(PlanningError, match="parsing stopped: time limit"):
        Task.from_pddl(domain, problem, time_limit=min(0.02, parse_and_ground / 10))


# ---- input that is not PDDL text or a regular file -------------------------------------------


def test_a_fifo_is_refused_before_it_is_opened(tmp_path: Path) -> None:
    import os

    fifo = tmp_path / "domain.pddl"
    os.mkfifo(fifo)
    with pytest.raises(PddlError, match="not a regular file"):
        Task.from_pddl(str(fifo), small_problem())
    with pytest.raises(InputError, match="not a regular file"):
        validation.validate(str(fifo), small_problem(), "(act a)")
    run = plan_cli(str(fifo), str(fifo), timeout=20)  # it blocked forever
    assert run.returncode == 2
    assert "not a regular file" in run.stderr


def test_a_nul_byte_in_a_domain_is_a_pddl_error(tmp_path: Path) -> None:
    text = SMALL_DOMAIN.replace(":predicates", ":predi\0cates", 1)
    with pytest.raises(PddlError, match="NUL byte"):
        Task.from_pddl(text, small_problem())
    run = plan_cli(write(tmp_path, "d.pddl", text), write(tmp_path, "p.pddl", small_problem()))
    assert run.returncode == 2
    assert "NUL byte" in run.stderr


def test_a_missing_path_with_a_parenthesis_is_not_read_as_text(tmp_path: Path) -> None:
    missing = str(tmp_path / "plan (1).txt")
    with pytest.raises(PddlError, match="no such PDDL file"):
        Task.from_pddl(missing, small_problem())
    with pytest.raises(InputError, match="plan \\(1\\).txt: cannot read"):
        validation.validate(SMALL_DOMAIN, small_problem(), missing)


@pytest.mark.parametrize("to_file", [False, True])
def test_actmap_plan_fails_when_the_plan_cannot_be_written(tmp_path: Path, to_file: bool) -> None:
    d, p = write(tmp_path, "d.pddl", SMALL_DOMAIN), write(tmp_path, "p.pddl", small_problem())
    with open("/dev/full", "w") as full:
        run = subprocess.run(
            [str(ACTMAP_PLAN), d, p, *(["--plan-file", "/dev/full"] if to_file else [])],
            stdout=subprocess.DEVNULL if to_file else full,
            stderr=subprocess.PIPE,
            text=True,
            timeout=60,
            check=False,
        )
    assert run.returncode == 2, run.stderr
    assert "No space left on device" in run.stderr


def test_a_cut_non_ascii_token_gives_a_readable_message() -> None:
    # Found by fuzz_pddl.py: cutting a token inside a UTF-8 character made the message bytes
    # undecodable, and a UnicodeDecodeError replaced the PddlError.
    token = "x" * 59 + "\u20ac" * 10
    with pytest.raises(PddlError, match="'" + "x" * 59 + r"\.\.\.'"):
        Task.from_pddl(SMALL_DOMAIN, small_problem(f"({token} a)"))
