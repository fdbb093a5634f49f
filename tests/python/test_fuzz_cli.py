"""Fuzzing the ``actmap`` command line's options (issue 27): random combinations of the options
of ``actmap run``, ``actmap actuation`` and ``actmap bench``, with values from the valid, the
edge (0, nan, inf, 1e308, negative) and the nonsense (words, huge integers), given in-process to
``actmap.cli.main``. Every outcome must be a documented exit status with at most one-line
errors: 0, 1 (no valid plan), 2 (bad input, argparse's usage errors included), 3 (a picture not
drawn); never an exception out of ``main`` or a traceback on stderr.

Bounded: derandomized hypothesis, 100 examples, each in a fresh folder, on a scenario whose run
takes a fraction of a second (a bench runs one configuration with a limit of seconds); about
35 s on a 2-core machine.

Found while writing it and fixed: ``--time-limit 1e308`` overflowed the native deadlines (a
run "out of time" at once), the run's deadline timer (an OverflowError traceback in its thread)
and bench's wait for its runs (a traceback): a limit past ``planning.NO_LIMIT_PAST`` is none.
"""

from __future__ import annotations

import contextlib
import io
import tempfile
from pathlib import Path

import pytest
from actmap.cli import main
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parents[2]
MAP = ROOT / "data" / "maps" / "mutually_exclusive.png"
SCENARIO = """\
name: fuzz
map: mutually_exclusive.png
resolution: 0.1
waypoint_spacing: 40
robots:
  - name: r1
    radius: 1.5
    start: [4.6, 4.4]
"""
EXIT_CODES = {0, 1, 2, 3}

# Valid values (drawn more often, so that runs happen), edge values and nonsense.
NUMBERS = st.sampled_from(
    ["0.5", "2", "30", "1e-3", "0", "-1", "nan", "inf", "-inf", "1e308", "1e-9", "x", ""]
)
INTEGERS = st.sampled_from(["0", "2000000", "0", "-5", "1", "100", "99999999999999999999", "1.5"])
OUT = st.sampled_from(["o", "o", "o", "p/q", ".", "..", "/", "o.failed", "s.yaml", ""])
STRATEGIES = st.sampled_from(["lb", "bc", "makespan", "lb", "LB", "x", ""])
COSTS = st.sampled_from(["am", "task", "relaxed", "hadd", "am", "AM", "lb", ""])
OBJECTIVES = st.sampled_from(["seconds", "steps", "seconds", "Steps", "x"])


def _options(command: str) -> st.SearchStrategy[list[str]]:
    common: dict[str, st.SearchStrategy[list[str]]] = {
        "--out": OUT.map(lambda v: ["--out", v]),
        "--force": st.just(["--force"]),
        "--quiet": st.just(["--quiet"]),
    }
    if command in ("run", "actuation"):
        common["--strict"] = st.just(["--strict"])
        common["--max-map-pixels"] = INTEGERS.map(lambda v: ["--max-map-pixels", v])
    if command == "run":
        common |= {
            "--strategy": STRATEGIES.map(lambda v: ["--strategy", v]),
            "--costs": COSTS.map(lambda v: ["--costs", v]),
            "--objective": OBJECTIVES.map(lambda v: ["--objective", v]),
            "--time-limit": NUMBERS.map(lambda v: ["--time-limit", v]),
            "--no-improve": st.just(["--no-improve"]),
            "--centralized": st.just(["--centralized"]),
        }
    if command == "bench":
        common |= {
            "--time-limit": NUMBERS.map(lambda v: ["--time-limit", v]),
            "--configs": st.sampled_from(["LB-EC", "makespan", "nope"]).map(
                lambda v: ["--configs", v]
            ),
        }
    if command == "actuation":
        del common["--quiet"]  # actuation has no --quiet: an argparse error, also fine
    names = sorted(common)
    return st.lists(st.sampled_from(names), unique=True, max_size=5).flatmap(
        lambda chosen: st.tuples(*(common[n] for n in chosen)).map(
            lambda parts: [a for part in parts for a in part]
        )
    )


ARGV = st.sampled_from(["run", "actuation", "bench"]).flatmap(
    lambda command: st.tuples(
        st.just(command),
        st.sampled_from(["s.yaml"] * 6 + ["missing.yaml", "mutually_exclusive.png"]),
        _options(command),
    )
)


def _workdir(parent: Path) -> Path:
    """A fresh folder with the scenario and its map (each example its own: an earlier
    example's bench folder would make every later run into it a refusal)."""
    folder = Path(tempfile.mkdtemp(dir=parent))
    (folder / "mutually_exclusive.png").write_bytes(MAP.read_bytes())
    (folder / "s.yaml").write_text(SCENARIO)
    return folder


def _bench_is_bounded(command: str, options: list[str]) -> bool:
    """A bench of one configuration, whose runs (separate processes) stop within seconds."""
    if command != "bench":
        return True
    if "--configs" not in options:
        return False  # all twelve configurations: a minute each, not a fuzz case
    if "--time-limit" not in options:
        return False  # 300 s per run by default
    value = options[options.index("--time-limit") + 1]
    try:
        return float(value) <= 3 or not float(value) > 0
    except ValueError:
        return True


@settings(
    max_examples=100,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(case=ARGV)
def test_cli_options_give_a_documented_exit_and_no_traceback(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, case: tuple[str, str, list[str]]
) -> None:
    command, scenario, options = case
    if not _bench_is_bounded(command, options):
        options = [o for o in options if o not in ("--configs", "--time-limit")]
        options += ["--configs", "LB-EC", "--time-limit", "2"]
    if command in ("run", "actuation") and "--out" not in options:
        options += ["--out", "o"]  # not out/<name> under the repository
    if command == "bench" and "--out" not in options:
        options += ["--out", "b"]
    monkeypatch.chdir(_workdir(tmp_path))
    stdout, stderr = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
        try:
            code = main([command, scenario, *options])
        except SystemExit as exit_:  # argparse's usage errors
            code = exit_.code if isinstance(exit_.code, int) else 2
    err = stderr.getvalue()
    assert code in EXIT_CODES, (command, scenario, options, code, err)
    assert "Traceback" not in err, (command, scenario, options, err)
    if code == 2:
        errors = [line for line in err.splitlines() if "error:" in line]
        assert len(errors) == 1, (command, scenario, options, err)
