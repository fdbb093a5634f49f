"""actmap bench's faults (issue 27): its time limit, its exit status and its output folder,
which follows the rules of ``actmap run``'s (``actmap.output_dir``)."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest
from actmap.output_dir import StagedOutput
from test_output_folders import actmap_cli, debris, scenario


def bench_cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return actmap_cli("bench", *args, "--configs", "LB-EC", "--quiet", cwd=cwd)


@pytest.mark.parametrize("limit", ["nan", "inf", "-1", "0"])
def test_bench_refuses_a_time_limit_that_is_not_a_positive_number(tmp_path, limit):
    path = scenario(tmp_path)
    proc = bench_cli(path.name, "--time-limit", limit, "--out", "b", cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert "time limit must be a finite number of seconds > 0" in proc.stderr
    assert "Traceback" not in proc.stderr and not (tmp_path / "b").exists()


def test_bench_exits_non_zero_when_every_run_failed(tmp_path):
    path = scenario(tmp_path)
    proc = bench_cli(path.name, "--time-limit", "0.001", "--out", "b", cwd=tmp_path)
    assert proc.returncode == 1, proc.stderr
    rows = json.loads((tmp_path / "b" / "runs.json").read_text())
    assert rows and all(r["status"] != "solved" for r in rows)


def test_bench_keeps_a_users_tables_and_refuses_a_second_bench(tmp_path):
    path = scenario(tmp_path)
    mine = tmp_path / "b"
    mine.mkdir()
    (mine / "tables.md").write_text("my tables")
    (mine / "runs.json").write_text("[]")
    proc = bench_cli(path.name, "--out", "b", cwd=tmp_path)
    assert proc.returncode == 2 and "not an earlier actmap output" in proc.stderr, proc.stderr
    assert (mine / "tables.md").read_text() == "my tables"
    # A bench folder is actmap's: the next bench replaces it; a bench writing it is a lock.
    proc = bench_cli(path.name, "--out", "c", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    rows = json.loads((tmp_path / "c" / "runs.json").read_text())
    run = tmp_path / rows[0]["out"]  # as --out was given (relative), not the staging folder
    assert run.parent == tmp_path / "c" / "runs" and (run / "report.json").is_file()
    with StagedOutput(tmp_path / "c"):
        proc = bench_cli(path.name, "--out", "c", cwd=tmp_path)
        assert proc.returncode == 2 and "another actmap run is writing it" in proc.stderr
    assert bench_cli(path.name, "--out", "c", cwd=tmp_path).returncode == 0
    assert debris(tmp_path) == []
