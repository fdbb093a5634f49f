"""Atheris fuzz target of the two PDDL readers, run by test_fuzz_pddl.py for a bounded time.

    python fuzz_pddl.py native|validator CORPUS_DIR [libFuzzer options]

An input is one byte choosing a fixture task (domain, problem) and which of the two to replace,
then the replacing text. ``native`` reads the pair through the Python API of the C++ reader
(``Task.from_pddl``, then a short ``solve`` when it grounds); ``validator`` through the
independent validator's reader. Typed errors (ValueError subclasses: PddlError, InputError;
PlanningError for a grounding time limit) are the expected outcome of bad input; anything
else (another exception, a crash of the native code) ends the fuzzer with a non-zero status.
The native reader gets mutation without coverage feedback (it is not built with libFuzzer
instrumentation); the validator's reader is instrumented by atheris.
"""

from __future__ import annotations

import sys
from pathlib import Path

import atheris

with atheris.instrument_imports(include=["actmap.validation"]):
    from actmap import InputError, PddlError, PlanningError, validation
    from actmap.planning import Task, solve
    from actmap.validation.source import is_inline_text

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
FIXTURES = HERE / "fixtures"
IPC = ROOT / "tests" / "fixtures" / "ipc"  # shared with the C++ suite
# (domain, problem) pairs the corpus is seeded with (all in the repository).
PAIRS = [
    (ROOT / "data" / "domains" / "coverage.pddl", FIXTURES / "coverage_tiny.pddl"),
    (FIXTURES / "depot_typed_domain.pddl", FIXTURES / "depot_typed_problem.pddl"),
    (IPC / "gripper" / "domain.pddl", IPC / "gripper" / "prob01.pddl"),
    (IPC / "blocks" / "domain.pddl", IPC / "blocks" / "probBLOCKS-4-0.pddl"),
]
TEXTS = [(d.read_text(), p.read_text()) for d, p in PAIRS]
EXPECTED = (PddlError, InputError, PlanningError)


def seed_corpus(folder: Path) -> None:
    """One seed per fixture file: its selector byte, then the file's text."""
    folder.mkdir(parents=True, exist_ok=True)
    for i, (domain, problem) in enumerate(TEXTS):
        (folder / f"seed-{i}-domain").write_bytes(bytes([2 * i]) + domain.encode())
        (folder / f"seed-{i}-problem").write_bytes(bytes([2 * i + 1]) + problem.encode())


def task_texts(data: bytes) -> tuple[str, str] | None:
    if not data:
        return None
    domain, problem = TEXTS[(data[0] // 2) % len(TEXTS)]
    text = data[1:].decode("utf-8", errors="replace")
    if not is_inline_text(text):
        return None  # not PDDL text: the readers take it for a file path (their one rule)
    return (text, problem) if data[0] % 2 == 0 else (domain, text)


def native(data: bytes) -> None:
    texts = task_texts(data)
    if texts is None:
        return
    try:
        task = Task.from_pddl(*texts, time_limit=1.0)
    except EXPECTED:
        return
    result = solve(task, time_limit=0.5, max_expansions=500)
    assert result.status in ("solved", "unsolvable", "limit_reached"), result.status


def validator(data: bytes) -> None:
    texts = task_texts(data)
    if texts is None:
        return
    try:
        domain = validation.parse_domain(texts[0])
        validation.parse_problem(texts[1], domain)
    except EXPECTED:
        return


if __name__ == "__main__":
    target = {"native": native, "validator": validator}[sys.argv[1]]
    corpus = Path(sys.argv[2])
    seed_corpus(corpus)
    atheris.Setup([sys.argv[0], *sys.argv[2:]], target)
    atheris.Fuzz()
