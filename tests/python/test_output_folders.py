"""Output folders: a run never destroys what it did not write (actmap.output_dir).

Each test is a way a file was once lost, or could be: ``--out .`` deleting the current folder
with the scenario in it, a failed run replacing a good one, a scenario name leading the output
elsewhere, two writers, a SIGTERM leaving a hidden staging folder behind.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import actmap
import pytest
from actmap import MapmConfig, plan_scenario
from actmap.mapm import write_actuation_summary
from actmap.output_dir import (
    MARKER,
    OutputBusyError,
    OutputError,
    StagedOutput,
    is_actmap_output,
)
from actmap.scenario import Scenario, ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[2]
MAPS = ROOT / "data" / "maps"
MUTEX = (ROOT / "data" / "scenarios" / "mutex-low.yaml").read_text()
FAIL = MapmConfig(max_expansions=1)  # every robot's search stops at once: an invalid run


def scenario(
    folder: Path, *, robots: int = 3, name: str = "mutex-low", file: str = "s.yaml"
) -> Path:
    """mutex-low (0.1 s to plan) with its first ``robots`` robots, map copied beside it."""
    (folder / "mutually_exclusive.png").write_bytes((MAPS / "mutually_exclusive.png").read_bytes())
    head, *entries = (
        MUTEX.replace("../maps/", "").replace("name: mutex-low", f"name: {name}").split("  - name:")
    )
    path = folder / file
    path.write_text(head + "".join("  - name:" + e for e in entries[:robots]))
    return path


def actmap_cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "actmap", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
    )


def snapshot(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder`` (hidden ones too) with its bytes."""
    return {
        p.relative_to(folder).as_posix(): p.read_bytes()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def debris(folder: Path) -> list[str]:
    """Staging, swap and lock files a writer may leave in ``folder``."""
    return sorted(
        p.name
        for p in folder.iterdir()
        if p.name.endswith((".partial", ".old", ".lock")) or ".unplaced-" in p.name
    )


def test_out_dot_is_refused_and_deletes_nothing(tmp_path):
    path = scenario(tmp_path)
    (tmp_path / "notes.txt").write_text("mine")
    before = snapshot(tmp_path)
    proc = actmap_cli("run", path.name, "--out", ".", "--quiet", cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert "not an earlier actmap output" in proc.stderr and "--force" in proc.stderr
    assert snapshot(tmp_path) == before and debris(tmp_path) == []


def test_out_dot_with_force_writes_into_the_current_folder_and_keeps_it(tmp_path):
    path = scenario(tmp_path)
    (tmp_path / "notes.txt").write_text("mine")
    mine = snapshot(tmp_path)
    for _ in range(2):  # the second run replaces the first one's files, in place
        proc = actmap_cli("run", path.name, "--out", ".", "--quiet", "--force", cwd=tmp_path)
        assert proc.returncode == 0, proc.stderr
        assert json.loads(proc.stdout)["out"] == str(tmp_path)
    after = snapshot(tmp_path)
    assert all(after[name] == data for name, data in mine.items())
    assert {"plan.txt", "report.json", "agents/robot1.pddl", MARKER} <= set(after)
    assert debris(tmp_path) == [] and not list(tmp_path.glob(".actmap-staging*"))
    # An empty current folder is simply filled (its own lock and staging do not make it
    # someone else's).
    empty = tmp_path / "empty"
    empty.mkdir()
    proc = actmap_cli("run", str(path), "--out", ".", "--quiet", cwd=empty)
    assert proc.returncode == 0, proc.stderr
    assert (empty / "plan.txt").is_file() and debris(empty) == []
    # Run from inside an earlier output (its own folder is the current one): updated in place.
    out = tmp_path / "o"
    plan_scenario(path, out_dir=out)
    proc = actmap_cli("run", str(path), "--out", ".", "--quiet", cwd=out)
    assert proc.returncode == 0, proc.stderr
    assert out.is_dir() and (out / "plan.txt").is_file()


def test_someone_elses_folder_is_refused_before_any_work_unless_forced(tmp_path):
    path = scenario(tmp_path)
    out = tmp_path / "results"
    (out / "sub").mkdir(parents=True)
    (out / "thesis.tex").write_text("years of work")
    (out / "report.json").write_text('{"mine": true}')
    (out / "sub" / "data.csv").write_text("1,2\n")
    before = snapshot(out)
    stages: list[str] = []
    with pytest.raises(OutputError, match="thesis.tex") as err:
        plan_scenario(path, out_dir=out, progress=lambda stage, detail: stages.append(stage))
    assert isinstance(err.value, actmap.InputError) and str(out) in str(err.value)
    assert stages == [] and snapshot(out) == before and debris(tmp_path) == []

    result = plan_scenario(path, out_dir=out, force=True)
    after = snapshot(out)
    assert result.valid and result.out_dir == out
    # Same-named files are actmap's to replace under force; all others stay as they were.
    assert after["thesis.tex"] == before["thesis.tex"]
    assert after["sub/data.csv"] == before["sub/data.csv"]
    assert json.loads(after["report.json"])["valid"] is True
    # Forced again: the earlier run's files (per its marker) go, the user's stay.
    plan_scenario(scenario(tmp_path, robots=1), out_dir=out, force=True)
    after = snapshot(out)
    assert "agents/robot2.pddl" not in after and "agents/robot1.pddl" in after
    assert after["thesis.tex"] == before["thesis.tex"]


def test_an_earlier_output_is_replaced_whole_and_a_user_file_in_it_stops_that(tmp_path):
    out = tmp_path / "o"
    plan_scenario(scenario(tmp_path, robots=3), out_dir=out)
    assert (out / "agents" / "robot3.pddl").is_file()
    plan_scenario(scenario(tmp_path, robots=2), out_dir=out)
    assert not (out / "agents" / "robot3.pddl").exists()  # replaced whole: no stale robot
    marker = json.loads((out / MARKER).read_text())
    assert marker["valid"] is True and "agents/robot2.pddl" in marker["files"]

    (out / "agents" / "notes.txt").write_text("mine")
    with pytest.raises(OutputError, match="agents/notes.txt"):
        plan_scenario(scenario(tmp_path, robots=1), out_dir=out)
    plan_scenario(scenario(tmp_path, robots=1), out_dir=out, force=True)
    assert (out / "agents" / "notes.txt").read_text() == "mine"
    assert not (out / "agents" / "robot2.pddl").exists()


@pytest.mark.parametrize("files", [["../../outside.txt"], ["/etc/passwd"], "report.json", [3]])
def test_a_forged_or_broken_marker_does_not_make_a_folder_ours(tmp_path, files):
    out = tmp_path / "o"
    out.mkdir()
    (out / "report.json").write_text("{}")
    (out / MARKER).write_text(json.dumps({"files": files}))
    before = snapshot(out)
    with pytest.raises(OutputError, match="not an earlier actmap output"):
        StagedOutput(out)
    assert snapshot(out) == before


def test_an_output_of_a_version_before_the_marker_is_recognised(tmp_path):
    out = tmp_path / "o"
    (out / "agents").mkdir(parents=True)
    for name in (
        "domain.pddl",
        "problem.pddl",
        "report.json",
        "plan.txt",
        "map.png",
        "agents/r1.pddl",
    ):
        (out / name).write_text("old")
    plan_scenario(scenario(tmp_path), out_dir=out)
    assert (out / MARKER).is_file() and not (out / "agents" / "r1.pddl").exists()


def test_a_failed_run_never_replaces_a_valid_output(tmp_path):
    path = scenario(tmp_path)
    out = tmp_path / "o"
    plan_scenario(path, out_dir=out)
    good = snapshot(out)
    messages: list[str] = []
    failed = plan_scenario(
        path, config=FAIL, out_dir=out, progress=lambda stage, detail: messages.append(detail)
    )
    assert not failed.valid
    assert snapshot(out) == good
    assert failed.out_dir == tmp_path / "o.failed"
    report = json.loads((tmp_path / "o.failed" / "report.json").read_text())
    assert report["valid"] is False and not (tmp_path / "o.failed" / "plan.txt").exists()
    assert any("o.failed" in m and "kept" in m for m in messages)
    # A failed run over a failed one replaces it; a valid run replaces either.
    again = plan_scenario(path, config=FAIL, out_dir=tmp_path / "o.failed")
    assert again.out_dir == tmp_path / "o.failed"
    assert plan_scenario(path, out_dir=tmp_path / "o.failed").out_dir == tmp_path / "o.failed"
    assert (tmp_path / "o.failed" / "plan.txt").is_file()
    # Into an empty place, a failed run's report goes where it was asked to.
    assert plan_scenario(path, config=FAIL, out_dir=tmp_path / "new").out_dir == tmp_path / "new"
    assert debris(tmp_path) == []


def test_a_failed_command_line_run_says_where_its_report_went(tmp_path):
    path = scenario(tmp_path)
    assert actmap_cli("run", path.name, "--out", "o", "--quiet", cwd=tmp_path).returncode == 0
    good = snapshot(tmp_path / "o")
    proc = actmap_cli(
        "run", path.name, "--out", "o", "--quiet", "--time-limit", "1e-9", cwd=tmp_path
    )
    assert proc.returncode == 1, proc.stderr
    assert json.loads(proc.stdout)["out"] == str(tmp_path / "o.failed")
    assert "o.failed" in proc.stderr and "kept" in proc.stderr
    assert snapshot(tmp_path / "o") == good


def test_a_failed_report_is_not_forced_into_someone_elses_failed_folder(tmp_path):
    path = scenario(tmp_path)
    out = tmp_path / "o"
    plan_scenario(path, out_dir=out)
    (tmp_path / "o.failed").mkdir()
    (tmp_path / "o.failed" / "mine.txt").write_text("mine")
    with pytest.raises(OutputError, match="earlier valid output there is kept") as err:
        plan_scenario(path, config=FAIL, out_dir=out)
    assert (tmp_path / "o.failed" / "mine.txt").read_text() == "mine"
    assert (out / "plan.txt").is_file()
    # Nor is the failed run's report thrown away: it is kept, and the message says where.
    kept = tmp_path / f"o.unplaced-{os.getpid()}"
    assert f"kept in {kept}" in str(err.value)
    assert json.loads((kept / "report.json").read_text())["valid"] is False
    assert debris(tmp_path) == [kept.name]


@pytest.mark.parametrize(
    "name", ["../../escaped", "/tmp/absolute", "a/b", "..", ".", "a\\b", "x" * 129, ""]
)
def test_scenario_names_that_would_leave_the_output_root_are_refused(tmp_path, name):
    work = tmp_path / "deep" / "work"
    work.mkdir(parents=True)
    path = scenario(work, name=json.dumps(name))
    with pytest.raises(ScenarioError, match="key 'name'"):
        load_scenario(path)
    proc = actmap_cli("actuation", path.name, cwd=work)
    assert proc.returncode == 2 and "key 'name'" in proc.stderr
    assert sorted(p.name for p in tmp_path.rglob("*")) == sorted(
        ["deep", "work", "s.yaml", "mutually_exclusive.png"]
    )
    # The API's own Scenario objects are held to the same rule.
    good = load_scenario(scenario(tmp_path, file="good.yaml"))
    with pytest.raises(ScenarioError, match="key 'name'"):
        Scenario(name, good.map_path, good.resolution, good.waypoint_spacing, good.robots)


def test_actuation_writes_under_out_and_follows_the_same_rules(tmp_path):
    path = scenario(tmp_path)
    proc = actmap_cli("actuation", path.name, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    out = tmp_path / "out" / "mutex-low-actuation"
    assert json.loads(proc.stdout)["out"] == "out/mutex-low-actuation"
    assert {"summary.json", "map.png", MARKER} == set(snapshot(out))
    assert json.loads((out / MARKER).read_text())["kind"] == "actuation"
    assert actmap_cli("actuation", path.name, cwd=tmp_path).returncode == 0  # ours: replaced
    (out / "mine.txt").write_text("mine")
    proc = actmap_cli("actuation", path.name, cwd=tmp_path)
    assert proc.returncode == 2 and "mine.txt" in proc.stderr
    assert actmap_cli("actuation", path.name, "--force", cwd=tmp_path).returncode == 0
    assert (out / "mine.txt").read_text() == "mine"
    with pytest.raises(OutputError):
        write_actuation_summary(path, out)
    write_actuation_summary(path, out, force=True)


def test_a_second_writer_gets_a_typed_error_at_once(tmp_path):
    path = scenario(tmp_path)
    out = tmp_path / "o"
    with StagedOutput(out) as first:
        with pytest.raises(OutputBusyError, match="another actmap run is writing it") as err:
            plan_scenario(path, out_dir=out)
        assert f"process {os.getpid()}" in str(err.value)
        proc = actmap_cli("run", path.name, "--out", "o", "--quiet", cwd=tmp_path)
        assert proc.returncode == 2 and "another actmap run" in proc.stderr
        (first.path / "report.json").write_text("{}")
        first.commit()
    assert debris(tmp_path) == []
    assert plan_scenario(path, out_dir=out).valid  # the lock is gone with its holder


def test_concurrent_command_line_writers_never_crash_and_leave_one_whole_output(tmp_path):
    path = scenario(tmp_path)
    for _ in range(2):
        procs = [
            subprocess.Popen(
                [sys.executable, "-m", "actmap", "run", path.name, "--out", "o", "--quiet"],
                cwd=tmp_path,
                stdout=subprocess.PIPE,
                stderr=subprocess.PIPE,
                text=True,
            )
            for _ in range(3)
        ]
        outcomes = [(p.wait(timeout=300), p.stderr.read()) for p in procs]
        for p in procs:
            p.stdout.close()
            p.stderr.close()
        assert all(
            code == 0 or (code == 2 and "another actmap run" in err) for code, err in outcomes
        ), outcomes
        assert any(code == 0 for code, _ in outcomes)
        assert json.loads((tmp_path / "o" / "report.json").read_text())["valid"] is True
        assert debris(tmp_path) == []


_WAIT_THEN_SLEEP = textwrap.dedent("""
    import sys, time
    from actmap import plan_scenario
    def progress(stage, detail):
        if stage == "validation":  # mid-run, the staging folder made
            print("ready", flush=True)
            time.sleep(60)
    plan_scenario(sys.argv[1], out_dir=sys.argv[2], progress=progress)
""")


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP])
def test_a_signal_mid_run_leaves_no_staging_folder(tmp_path, signum):
    path = scenario(tmp_path)

    def default_signals() -> None:
        # A run leaves a signal its parent ignored ignored (nohup's SIGHUP stays ignored), so
        # the child must not inherit an ignored one from whatever started the tests.
        for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
            signal.signal(s, signal.SIG_DFL)

    child = subprocess.Popen(
        [sys.executable, "-c", _WAIT_THEN_SLEEP, str(path), str(tmp_path / "o")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=default_signals,
    )
    try:
        assert child.stdout.readline().strip() == "ready"
        assert [p for p in debris(tmp_path) if p.endswith(".partial")]  # staging exists now
        child.send_signal(signum)
        code = child.wait(timeout=60)
    finally:
        if child.poll() is None:  # a failure above: no child left running into the next test
            child.kill()
            child.wait()
        child.stdout.close()
        child.stderr.close()
    # SIGTERM, SIGHUP (a closed terminal): SystemExit(128 + signal) from the handler; SIGINT:
    # Python's own KeyboardInterrupt exit.
    assert code in ((-signal.SIGINT, 130) if signum == signal.SIGINT else (128 + signum,))
    assert not (tmp_path / "o").exists() and debris(tmp_path) == []


# The console script with a lower bound that never finishes (an LP HiGHS cannot be stopped
# in): the cheap bounds are handed over, then the detached thread sleeps on.
_SLOW_BOUND_RUN = textwrap.dedent("""
    import sys, time
    import actmap.run_bounds as run_bounds
    from actmap.cli import run

    real = run_bounds.lower_bounds

    def endless(*args, on_cheap=None, **kwargs):
        cheap = real(*args, solve_lp=False, **kwargs)
        on_cheap(cheap)
        time.sleep(600)

    run_bounds.lower_bounds = endless
    sys.argv = ["actmap", *sys.argv[1:]]
    run()
""")


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_a_signal_does_not_wait_for_a_bound_still_solving(tmp_path, signum):
    # SIGTERM's SystemExit used to leave the console script by the interpreter's own exit,
    # which joins the detached bound thread: 29 s after the signal on an 8-robot maze.
    path = scenario(tmp_path)
    child = subprocess.Popen(
        [sys.executable, "-c", _SLOW_BOUND_RUN, "run", str(path), "--out", str(tmp_path / "o")],
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: [signal.signal(s, signal.SIG_DFL) for s in (signum, signal.SIGHUP)],
    )
    try:
        for line in child.stderr:
            if "validation" in line:  # mid-run, the bound's thread sleeping
                break
        child.send_signal(signum)
        code = child.wait(timeout=120)  # not a latency check: without the fix it takes 600 s
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
        child.stderr.close()
    assert code in ((130, -signal.SIGINT) if signum == signal.SIGINT else (128 + signum,))
    assert debris(tmp_path) == []


def test_staging_of_a_killed_run_is_removed_by_the_next_one(tmp_path):
    path = scenario(tmp_path)
    child = subprocess.Popen(
        [sys.executable, "-c", _WAIT_THEN_SLEEP, str(path), str(tmp_path / "o")],
        stdout=subprocess.PIPE,
        text=True,
    )
    assert child.stdout.readline().strip() == "ready"
    child.kill()  # SIGKILL: no handler runs, the staging folder stays
    child.wait(timeout=60)
    child.stdout.close()
    left = [p for p in debris(tmp_path) if p.endswith(".partial")]
    assert left and str(child.pid) in left[0]
    assert plan_scenario(path, out_dir=tmp_path / "o").valid
    assert debris(tmp_path) == []


def test_a_swap_cut_short_is_rolled_back(tmp_path):
    path = scenario(tmp_path)
    out = tmp_path / "o"
    plan_scenario(path, out_dir=out)
    good = snapshot(out)
    dead = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"],
        capture_output=True,
        text=True,
        check=True,
    )
    pid = int(dead.stdout)
    # What a writer killed between its two renames leaves: the old output renamed away.
    os.rename(out, tmp_path / f".o.{pid}.old")
    with StagedOutput(out):
        assert snapshot(out) == good  # restored before anything else
    assert snapshot(out) == good and debris(tmp_path) == []


def test_report_times_include_writing_and_say_so(tmp_path):
    path = scenario(tmp_path)
    proc = actmap_cli("run", path.name, "--out", "o", "--quiet", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    report = json.loads((tmp_path / "o" / "report.json").read_text())
    times = report["times"]
    assert times["write"] > 0
    # The stages and the writing are disjoint laps inside the total (the bounds, the PDDL
    # writer and the schedule run in threads beside them, and say so).
    beside = ("bounds", "pddl_write", "schedule")
    assert times["total"] >= sum(v for k, v in times.items() if k not in ("total", *beside))
    assert all("overlap" in report["times_include"][k] for k in beside)
    assert json.loads(proc.stdout)["total_time_s"] == round(times["total"], 3)
    assert "writing" in report["times_include"]["total"]
    # Written later through MapmResult.write, the writing is added likewise.
    result = plan_scenario(path)
    total = result.report["times"]["total"]
    result.write(tmp_path / "later")
    written = json.loads((tmp_path / "later" / "report.json").read_text())["times"]
    assert written["write"] > 0 and written["total"] > total


def test_output_arguments_of_the_wrong_type_are_typed_errors(tmp_path):
    path = scenario(tmp_path)
    for kwargs in ({"out_dir": 3}, {"out_dir": b"o"}, {"force": "yes"}):
        with pytest.raises(actmap.InputError):
            plan_scenario(path, **kwargs)
    with pytest.raises(OutputError, match="not a folder"):
        (tmp_path / "f").write_text("x")
        StagedOutput(tmp_path / "f")


# ---- issue 27: faults while writing, and folders that are not actmap's ----------------------

# A run whose folder writing meets a file-size limit (RLIMIT_FSIZE, EFBIG) once the PDDL files
# are written (problem.pddl is a run's largest file, so a plain limit would stop it first).
_LIMITED_WRITE = textwrap.dedent("""
    import resource, sys
    import actmap.mapm as mapm
    from actmap.cli import main

    real = mapm.write_run_folder

    def limited(*args):
        resource.setrlimit(resource.RLIMIT_FSIZE, (1000, 1000))
        real(*args)

    mapm.write_run_folder = limited
    sys.exit(main(sys.argv[1:]))
""")


def _fsize_limit(limit: int):
    import resource

    return lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))


def test_a_file_size_limit_while_writing_is_one_line_and_keeps_the_earlier_output(tmp_path):
    path = scenario(tmp_path)
    assert plan_scenario(path, out_dir=tmp_path / "o").valid
    before = snapshot(tmp_path / "o")
    for cmd, preexec in (
        ([sys.executable, "-c", _LIMITED_WRITE, "run"], None),  # the Python writers
        ([sys.executable, "-m", "actmap", "run"], _fsize_limit(20_000)),  # the native writer
    ):
        proc = subprocess.run(
            [*cmd, path.name, "--out", "o", "--quiet"],
            capture_output=True,
            text=True,
            cwd=tmp_path,
            timeout=300,
            preexec_fn=preexec,
        )
        assert proc.returncode == 2, proc.stderr
        assert "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
        # The file is named as in the target, not by the staging folder's hidden name.
        assert "File too large" in proc.stderr and ".partial" not in proc.stderr
        assert proc.stderr.startswith("actmap run: error: output folder ")
        assert snapshot(tmp_path / "o") == before and debris(tmp_path) == []


def test_actuation_under_a_file_size_limit_is_one_line_and_keeps_the_earlier_output(tmp_path):
    path = scenario(tmp_path)
    write_actuation_summary(path, tmp_path / "a")
    before = snapshot(tmp_path / "a")
    proc = subprocess.run(
        [sys.executable, "-m", "actmap", "actuation", path.name, "--out", "a"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        timeout=300,
        preexec_fn=_fsize_limit(2_000),
    )
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.startswith("actmap actuation: error: output folder ")
    assert "File too large" in proc.stderr and "Traceback" not in proc.stderr
    assert snapshot(tmp_path / "a") == before and debris(tmp_path) == []


@pytest.mark.parametrize("stdout", ["closed pipe", "/dev/full"])
def test_a_stdout_that_cannot_be_written_is_one_line_and_the_folder_stays(tmp_path, stdout):
    path = scenario(tmp_path)
    if stdout == "closed pipe":
        read, sink = os.pipe()
        os.close(read)  # `| head -c0`: the reader is gone
    else:
        sink = os.open("/dev/full", os.O_WRONLY)
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "actmap", "run", path.name, "--out", "o", "--quiet"],
            stdout=sink,
            stderr=subprocess.PIPE,
            text=True,
            cwd=tmp_path,
            timeout=300,
        )
    finally:
        os.close(sink)
    assert proc.returncode == (141 if stdout == "closed pipe" else 2), proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and "the output folder is written" in (
        proc.stderr
    )
    assert is_actmap_output(tmp_path / "o")
    assert (tmp_path / "o" / "report.json").is_file()


def test_a_deleted_current_folder_is_a_typed_error(tmp_path):
    path = scenario(tmp_path)
    gone = tmp_path / "gone"
    gone.mkdir()
    code = (
        "import os, sys\n"
        f"os.chdir({str(gone)!r}); os.rmdir({str(gone)!r})\n"
        "from actmap.cli import main\n"
        f"sys.exit(main(['run', {str(path)!r}, '--quiet']))\n"  # the default out/<name>
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2, proc.stderr
    assert "the current folder no longer exists" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_a_users_file_named_like_the_lock_is_never_deleted(tmp_path):
    path = scenario(tmp_path)
    mine = tmp_path / ".o.lock"
    mine.write_text("my notes, not a lock\n")
    with pytest.raises(OutputError, match="is in the way of actmap's lock"):
        plan_scenario(path, out_dir=tmp_path / "o")
    assert mine.read_text() == "my notes, not a lock\n"
    mine.write_text("12345\n")  # a lock a killed actmap left: taken over and removed
    assert plan_scenario(path, out_dir=tmp_path / "o").valid
    assert not mine.exists()


@pytest.mark.parametrize("umask", [0o022, 0o027, 0o077])
def test_the_output_folder_gets_the_mode_the_umask_gives(tmp_path, umask):
    path = scenario(tmp_path)
    old = os.umask(umask)
    try:
        assert plan_scenario(path, out_dir=tmp_path / "o").valid
    finally:
        os.umask(old)
    assert (tmp_path / "o").stat().st_mode & 0o777 == 0o777 & ~umask


def test_a_foreign_folder_is_refused_from_its_top_level(tmp_path, monkeypatch):
    # A folder of 200,000 files (or `--out /`) took seconds to minutes to refuse: the tree was
    # walked first. One name at the top that actmap never writes decides it.
    import actmap.output_dir as output_dir

    foreign = tmp_path / "f"
    (foreign / "deep" / "deeper").mkdir(parents=True)
    (foreign / "deep" / "deeper" / "x.txt").write_text("mine")
    (foreign / "notes.txt").write_text("mine")

    def no_walk(folder):
        raise AssertionError(f"walked {folder}")

    monkeypatch.setattr(output_dir, "_files_in", no_walk)
    with pytest.raises(OutputError, match="not an earlier actmap output.*notes.txt"):
        StagedOutput(foreign)
    with pytest.raises(OutputError, match="not an earlier actmap output"):
        StagedOutput("/")
