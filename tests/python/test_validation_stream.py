"""The validator's streamed problem reader (issue 27): a run's own problem of hundreds of MB is
read piece by piece, its init facts kept as packed integers, and the verdicts, problems and
error messages are those of the reader that holds the whole text (``ProblemReader.read``).

The speed and memory targets are in benchmarks/validate, not here."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from actmap import InputError, PddlError
from actmap.validation import (
    atom_store,
    init_stream,
    parse_domain,
    parse_problem,
    text_stream,
    validate,
)
from actmap.validation.atom_store import CompactAtoms
from actmap.validation.problem_reader import ProblemReader
from coverage_task import coverage_problem_text, snake_plan
from hostile_tasks import SMALL_DOMAIN

ROOT = Path(__file__).resolve().parents[2]
COVERAGE = ROOT / "data" / "domains" / "coverage.pddl"
TYPED_DOMAIN = Path(__file__).parent / "fixtures" / "depot_typed_domain.pddl"
TYPED_PROBLEM = Path(__file__).parent / "fixtures" / "depot_typed_problem.pddl"
SIDE = 120  # 14,400 waypoints, 187,000 init facts, 6 MB of text: over COMPACT_MIN_ATOMS


@pytest.fixture(scope="module")
def large(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    folder = tmp_path_factory.mktemp("large")
    problem = folder / "problem.pddl"
    problem.write_text(coverage_problem_text(SIDE, SIDE))
    plan = folder / "plan.txt"
    plan.write_text("\n".join(snake_plan(SIDE, SIDE)) + "\n")
    return problem, plan


def in_memory(domain: Path | str, problem: Path | str):  # type: ignore[no-untyped-def]
    """The problem read by the reader that holds the whole text (the reference)."""
    d = parse_domain(domain)
    text = problem.read_text() if isinstance(problem, Path) else problem
    name = str(problem) if isinstance(problem, Path) else "<problem>"
    return ProblemReader(name).read(text, d)


def test_a_large_problem_is_streamed_into_packed_facts(large: tuple[Path, Path]) -> None:
    problem, plan = large
    streamed = parse_problem(problem, parse_domain(COVERAGE))
    assert isinstance(streamed.init, CompactAtoms)
    reference = in_memory(COVERAGE, problem)
    assert isinstance(reference.init, frozenset)
    # (at r1 wp_0_0), 4 W (W - 1) connected pairs, (3 W - 2)^2 reachable ones
    assert (
        len(streamed.init) == len(reference.init) == 1 + 4 * SIDE * (SIDE - 1) + (3 * SIDE - 2) ** 2
    )
    assert streamed.init == reference.init  # every fact, both ways (Set equality)
    assert streamed.objects == reference.objects and streamed.goal == reference.goal
    assert ("connected", "r1", "wp_0_0", "wp_1_0") in streamed.init
    assert ("connected", "r1", "wp_0_0", "wp_2_0") not in streamed.init
    assert ("connected", "r1", "wp_0_0") not in streamed.init
    assert ("connected", "nobody", "wp_0_0", "wp_1_0") not in streamed.init
    assert ("unknown",) not in streamed.init and "text" not in streamed.init
    result = validate(COVERAGE, problem, plan)
    assert result.valid, result.reason
    assert result.steps == 2 * SIDE * SIDE - 1


def _rejections(plan: list[str]) -> list[tuple[list[str], str]]:
    """Corrupted copies of the snake plan and the words their rejection must hold."""
    jump = plan.copy()
    jump[3] = f"(navigate r1 wp_1_0 wp_{SIDE - 1}_5)"  # not connected
    far = plan.copy()
    far[4] = f"(actuate r1 wp_2_0 wp_{SIDE - 1}_{SIDE - 1})"  # not reachable from there
    typed = plan.copy()
    typed[1] = "(navigate wp_0_0 wp_0_0 wp_1_0)"  # a waypoint as the robot
    ghost = plan.copy()
    ghost[1] = "(navigate r2 wp_0_0 wp_1_0)"
    return [
        (
            jump,
            f"step 3 (0-based), plan line 4, (navigate r1 wp_1_0 wp_{SIDE - 1}_5): "
            f"precondition (connected r1 wp_1_0 wp_{SIDE - 1}_5) is false",
        ),
        (far, f"precondition (reachable r1 wp_2_0 wp_{SIDE - 1}_{SIDE - 1}) is false"),
        (typed, "type mismatch: argument 1 'wp_0_0' is of type waypoint, but ?r wants robot"),
        (ghost, "unknown object 'r2'"),
        (plan[:-1], "goals unsatisfied: (actuated wp_0_"),
        (
            plan[:5] + plan[6:],
            "step 5 (0-based), plan line 6, (actuate r1 wp_3_0 wp_3_0): "
            "precondition (at r1 wp_3_0) is false",
        ),
    ]


def test_invalid_plans_on_a_streamed_problem_are_rejected_as_before(
    large: tuple[Path, Path], tmp_path: Path
) -> None:
    problem, _ = large
    reference = in_memory(COVERAGE, problem)
    domain = parse_domain(COVERAGE)
    for i, (plan, words) in enumerate(_rejections(snake_plan(SIDE, SIDE))):
        path = tmp_path / f"plan{i}.txt"
        path.write_text("\n".join(plan) + "\n")
        streamed = validate(COVERAGE, problem, path)
        held = validate(domain, reference, path)
        assert not streamed.valid and words in streamed.reason, streamed.reason
        assert (streamed.reason, streamed.failed_step) == (held.reason, held.failed_step)
        if streamed.failed_step is not None:  # the state before the failed step, the same
            assert streamed.final_state == held.final_state


def test_the_cli_judges_a_streamed_problem(large: tuple[Path, Path], tmp_path: Path) -> None:
    problem, plan = large
    run = _cli(COVERAGE, problem, plan)
    assert run.returncode == 0 and run.stdout.startswith(f"valid: {2 * SIDE * SIDE - 1} steps")
    bad = tmp_path / "bad.txt"
    bad.write_text("\n".join(snake_plan(SIDE, SIDE)[:-2]) + "\n")
    run = _cli(COVERAGE, problem, bad)
    assert run.returncode == 1 and "goals unsatisfied" in run.stdout


def _cli(*args: Path | str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "actmap.validation", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


# ---- the same problems and the same errors as the in-memory reader ---------------------------

_OBJ = "(:objects a b - t c - u)"
_DOMAIN = """(define (domain dd) (:requirements :typing :action-costs)
  (:types t u - object) (:constants k - t)
  (:predicates (p ?x - t) (q ?x - t ?y - u) (r ?x ?y ?z) (z))
  (:functions (total-cost))
  (:action go :parameters (?x - t ?y - u) :precondition (q ?x ?y) :effect (p ?x)))"""


def _problem(init: str, objects: str = _OBJ, after: str = "(:goal (p a))") -> str:
    return f"(define (problem pp) (:domain dd)\n {objects}\n (:init\n {init})\n {after})\n"


# Each: a problem text; both readers must give the same problem or the same error.
CASES = {
    "flat": _problem("(p a) (q a c)\n(q k c) (r a b c) (z)"),
    "duplicates": _problem("(p a) (p a) (p a)"),
    "comments": _problem("(p a) ; (p zz)\n ; ((((\n(q a c)"),
    "split atom": _problem("(q\n a\n c) (p\n\n b)"),
    "cost and negation": _problem("(= (total-cost) 0) (not (p b)) (p a) (= a a)"),
    "unknown predicate": _problem("(p a)\n(p b)\n\n  (pp a)"),
    "wrong arity": _problem("(p a)\n (q a)"),
    "undeclared": _problem("(p a) (q a\n zz)"),
    "type mismatch": _problem("(p a) (q c a)"),
    "variable": _problem("(p a) (p ?x)"),
    "function term": _problem("(p a) (q a (f c))"),
    "empty atom": _problem("(p a) ()"),
    "bare name": _problem("(p a) b"),
    "bad not": _problem("(p a) (not a)"),
    "numeric fluent": _problem("(= (f a) 3)"),
    "timed literal": _problem("(at 10 (p a))"),
    "not of nothing": _problem("(not ())"),
    "section error after a bad fact": _problem("(pp a)", after="(:goal (p a)) (:frobnicate)"),
    "goal twice after a bad fact": _problem("(pp a)", after="(:goal (p a)) (:goal (p b))"),
    "missing goal after a bad fact": _problem("(pp a)", after=""),
    "bad objects then bad fact": _problem("(pp a)", objects="(:objects a - nosuchtype)"),
    "paren error after a bad fact": _problem("(pp a)", after="(:goal (p a))) )"),
    "text after define": _problem("(pp a)") + "(extra)",
    "objects after init": (
        "(define (problem pp) (:domain dd) (:objects a - t)\n (:init (p a) (p b) (q b c))\n"
        " (:objects b - t c - u) (:goal (p b)))"
    ),
    "objects after init, bad": (
        "(define (problem pp) (:domain dd) (:objects a - t)\n (:init (p a) (p zz))\n"
        " (:objects b - t) (:goal (p b)))"
    ),
    "init before objects": "(define (problem pp) (:domain dd) (:init (p k)) (:goal (p k)))",
    "init twice": _problem("(p a)", after="(:init (pp b)) (:goal (p a))"),
    "goal error": _problem("(p a)", after="(:goal (p zz))"),
    "a domain as problem": _DOMAIN,
    "unclosed": _problem("(p a) (q a c")[:-4],
    "unmatched": _problem("(p a)) (q a c)"),
    "nul": _problem("(p a)\n(p \0b)"),
    "upper case": _problem("(P A) (Q a C)"),
    "deep": _problem("(p a) " + "(" * 1100 + ")" * 1100),
    "wrong domain": _problem("(p a)").replace("(:domain dd)", "(:domain other)"),
    "an object named as a predicate": _problem(
        "(p p) (q p c) (r p p c)", objects="(:objects p a b - t c - u)"
    ),
    "non-ascii names": _problem("(p \u00e4) (q \u00e4 c)", objects="(:objects \u00e4 b - t c - u)"),
    "spaces inside": _problem("( p a ) (\tq a\tc\t)\n(\np\nb\n)"),
    "mixed widths": _problem("(p a) (q a c) (p b) (r a b c) (q b c) (z) (p a)"),
    "constant as argument": _problem("(p k) (q k c)"),
    "type mismatch in a long run": _problem("(p a) (p b) (q a c) (q b c) (p c) (p a)"),
}

# A long run of good facts around each case's init, so that the facts go the numpy way.
_FILLER = "(q a c) (p b) (r a b c)\n" * 400


def _outcome(read) -> tuple[str, object]:  # type: ignore[no-untyped-def]
    try:
        problem = read()
    except PddlError as exc:
        return "error", str(exc)
    return "problem", (problem.name, problem.objects, frozenset(problem.init), problem.goal)


@pytest.mark.parametrize("layout", ["as written", "numpy", "long runs"])
@pytest.mark.parametrize("piece", [None, 7, 64])
@pytest.mark.parametrize("name", list(CASES))
def test_streamed_reading_gives_what_reading_the_whole_text_gives(
    name: str, piece: int | None, layout: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    text = CASES[name]
    if layout == "numpy":  # every run of facts, however short, by fact_vectors
        monkeypatch.setattr(init_stream, "_PROBE", 0)
    elif layout == "long runs":
        # before the case's facts, and after them inside the same (:init
        text = text.replace("(:init\n", "(:init\n" + _FILLER, 1)
        text = text.replace(")\n (:goal", " " + _FILLER + ")\n (:goal", 1)
        if piece is not None:
            piece *= 97  # pieces of 679 and 6208 characters: cuts inside the long runs
    path = tmp_path / "problem.pddl"
    path.write_text(text)
    domain = parse_domain(_DOMAIN)
    if piece is not None:  # pieces cut inside names, comments and atoms
        monkeypatch.setattr(text_stream, "PIECE_CHARS", piece)
    expected = _outcome(lambda: ProblemReader(str(path)).read(text, domain))
    if name == "nul" and layout != "long runs":  # the in-memory reader refuses it too
        assert expected == ("error", f"{path}:5: NUL byte in the text (not a PDDL text file)")
    assert _outcome(lambda: parse_problem(path, domain)) == expected
    assert _outcome(lambda: parse_problem(text, domain)) == (
        expected[0],
        expected[1].replace(str(path), "<problem>")
        if isinstance(expected[1], str)
        else expected[1],
    )


def test_the_compact_store_gives_the_same_problems(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(atom_store, "COMPACT_MIN_ATOMS", 0)
    domain = parse_domain(_DOMAIN)
    for name in ("flat", "duplicates", "cost and negation", "split atom", "objects after init"):
        streamed = parse_problem(CASES[name], domain)
        reference = ProblemReader("<problem>").read(CASES[name], domain)
        assert streamed.init == reference.init and len(streamed.init) == len(reference.init)
        assert sorted(streamed.init) == sorted(reference.init)
    compact = parse_problem(CASES["flat"], domain).init
    assert isinstance(compact, CompactAtoms)
    assert ("z",) in compact and ("r", "a", "b", "c") in compact and ("r", "a", "b") not in compact


def test_typed_problems_read_the_same(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(atom_store, "COMPACT_MIN_ATOMS", 0)
    streamed = parse_problem(TYPED_PROBLEM, parse_domain(TYPED_DOMAIN))
    reference = in_memory(TYPED_DOMAIN, TYPED_PROBLEM)
    assert isinstance(streamed.init, CompactAtoms) and streamed.init == reference.init


# ---- hostile streams: one typed line each ----------------------------------------------------


def test_a_truncated_problem_is_a_one_line_error(large: tuple[Path, Path], tmp_path: Path) -> None:
    problem, plan = large
    cut = tmp_path / "cut.pddl"
    cut.write_bytes(problem.read_bytes()[: problem.stat().st_size // 2])
    with pytest.raises(PddlError, match=r"cut.pddl:\d+: unbalanced parentheses: '\(' opened here"):
        parse_problem(cut, parse_domain(COVERAGE))
    run = _cli(COVERAGE, cut, plan)
    assert run.returncode == 2 and run.stdout == ""
    assert len(run.stderr.strip().splitlines()) == 1 and "never closed" in run.stderr


def test_unbalanced_parentheses_deep_in_init(large: tuple[Path, Path], tmp_path: Path) -> None:
    problem, plan = large
    lines = problem.read_text().split("\n")
    middle = len(lines) // 2
    extra = tmp_path / "extra.pddl"
    extra.write_text("\n".join(lines[:middle] + [lines[middle] + ")"] + lines[middle + 1 :]))
    run = _cli(COVERAGE, extra, plan)
    assert run.returncode == 2 and len(run.stderr.strip().splitlines()) == 1
    assert "unbalanced parentheses: unmatched ')'" in run.stderr
    missing = tmp_path / "missing.pddl"
    missing.write_text("\n".join(lines[:middle] + [lines[middle][:-1]] + lines[middle + 1 :]))
    run = _cli(COVERAGE, missing, plan)
    assert run.returncode == 2 and len(run.stderr.strip().splitlines()) == 1
    assert "never closed" in run.stderr


def test_a_nul_byte_deep_in_init_names_its_line(large: tuple[Path, Path], tmp_path: Path) -> None:
    problem, plan = large
    lines = problem.read_text().split("\n")
    lines[5000] = lines[5000].replace("wp", "w\0p", 1)
    nul = tmp_path / "nul.pddl"
    nul.write_text("\n".join(lines))
    run = _cli(COVERAGE, nul, plan)
    assert run.returncode == 2
    assert run.stderr.strip() == (
        f"actmap-validate: error: {nul}:5001: NUL byte in the text (not a PDDL text file)"
    )


def test_a_nul_byte_in_a_plan_is_refused(tmp_path: Path) -> None:
    plan = tmp_path / "plan.txt"
    plan.write_text("(act a)\n(act \0b)\n")
    problem = "(define (problem pr) (:domain d) (:objects a b) (:init (p a)) (:goal (q a)))"
    with pytest.raises(PddlError, match=r"plan.txt:2: NUL byte"):
        validate(SMALL_DOMAIN, problem, plan)


def test_an_overlong_token_is_a_typed_error(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(text_stream, "MAX_TOKEN_CHARS", 1000)
    monkeypatch.setattr(text_stream, "PIECE_CHARS", 256)
    path = tmp_path / "long.pddl"
    path.write_text(_problem("(p a)\n(p " + "x" * 5000 + ")"))
    with pytest.raises(PddlError, match=r"long.pddl:5: a token longer than 1000 characters"):
        parse_problem(path, parse_domain(_DOMAIN))
    # A long comment line is no token: dropped as it streams by.
    path.write_text(_problem("(p a) ; " + "x" * 5000 + "\n(p b)"))
    assert ("p", "b") in parse_problem(path, parse_domain(_DOMAIN)).init


def test_a_token_under_the_limit_on_one_long_line_is_read(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(text_stream, "PIECE_CHARS", 100)
    path = tmp_path / "oneline.pddl"
    objects = " ".join(f"o{i}" for i in range(2000))
    init = " ".join(f"(p o{i})" for i in range(2000))
    path.write_text(
        f"(define (problem pp) (:domain dd) (:objects {objects} - t) (:init {init}) (:goal (p o7)))"
    )
    problem = parse_problem(path, parse_domain(_DOMAIN))
    assert len(problem.init) == 2000 and ("p", "o1999") in problem.init


def test_an_unreadable_problem_is_an_input_error(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="cannot read"):
        parse_problem(tmp_path / "nothing.pddl", parse_domain(_DOMAIN))
    with pytest.raises(InputError, match="is a folder"):
        parse_problem(tmp_path, parse_domain(_DOMAIN))
    with pytest.raises(InputError, match="expected a path or PDDL text"):
        parse_problem(42, parse_domain(_DOMAIN))  # type: ignore[arg-type]
