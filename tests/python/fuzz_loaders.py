"""Fuzz target of the map loaders (PNG, PGM, ROS map yaml, Moving AI ``.map``, through
``actmap.load_map``) and the scenario loader (``load_scenario``, then its map and robots).

An input is one byte choosing the loader, then the file's bytes. The file is written into a
work folder laid out like ``data/`` (``maps/`` with copies of the shipped maps, ``scenarios/``),
so that the shipped files work unchanged as seeds: a ROS yaml finds its image beside it, a
scenario its ``../maps/...``. Anything but a typed error (``actmap.InputError``, a ValueError)
is a finding: an uncaught exception of another type, a crash of the native code, a hang.

Run by tests/python/test_fuzz_maps.py for a bounded number of inputs; alone, for longer::

    .venv/bin/python tests/python/fuzz_loaders.py -max_total_time=600 CORPUS_DIR
"""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
MAPS = ROOT / "data" / "maps"
FIXTURE_MAPS = Path(__file__).resolve().parent / "fixtures" / "maps"  # small PGMs (SOURCES.md)
SCENARIOS = ROOT / "data" / "scenarios"
# The loader an input's first byte chooses (its value modulo the count).
KINDS = (".png", ".pgm", ".yaml", ".map", "scenario")


def make_work_dir(base: Path) -> Path:
    """``base/maps`` holding the shipped maps and map fixtures, ``base/scenarios`` for scenario
    inputs."""
    shutil.copytree(MAPS, base / "maps", dirs_exist_ok=True)
    shutil.copytree(FIXTURE_MAPS, base / "maps", dirs_exist_ok=True)
    (base / "scenarios").mkdir(exist_ok=True)
    return base


def seeds() -> list[bytes]:
    """The shipped maps (up to 64 KB), map fixtures and scenarios, each prefixed with its
    loader's byte."""
    out = []
    for path in sorted(MAPS.iterdir()) + sorted(FIXTURE_MAPS.iterdir()):
        suffix = path.suffix.lower()
        if suffix in KINDS and path.stat().st_size <= 64 * 1024:
            out.append(bytes([KINDS.index(suffix)]) + path.read_bytes())
    for path in sorted(SCENARIOS.glob("*.yaml")):
        out.append(bytes([KINDS.index("scenario")]) + path.read_bytes())
    return out


def one_input(data: bytes, work: Path) -> None:
    """Loads ``data`` as the file its first byte chooses; typed errors are the expected
    outcome of bad input, anything else propagates."""
    import actmap
    from actmap.scenario import load_scenario

    if not data:
        return
    kind = KINDS[data[0] % len(KINDS)]
    if kind == "scenario":
        path = work / "scenarios" / "input.yaml"
    else:
        path = work / "maps" / f"input{kind}"
    path.write_bytes(data[1:])
    # A warning (an unknown ROS map key, ignored as map_server ignores it) is a result too.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        try:
            if kind == "scenario":
                scenario = load_scenario(path)
                occupancy = scenario.load_map()
                scenario.robot_pixels(occupancy)
            else:
                occupancy = actmap.load_map(path)
                assert occupancy.occupied.shape == occupancy.shape
        except actmap.InputError:
            pass


def main() -> None:
    import atheris

    with atheris.instrument_imports():
        import actmap  # noqa: F401
        import actmap.scenario  # noqa: F401
        import yaml  # noqa: F401

    # libFuzzer ends the process itself (exit(), no Python clean-up), so the caller owns the work
    # folder: ACTMAP_FUZZ_WORK, or a fresh temporary one that is left for the caller to remove.
    work = Path(os.environ.get("ACTMAP_FUZZ_WORK") or tempfile.mkdtemp(prefix="actmap-fuzz-"))
    make_work_dir(work)
    atheris.Setup(sys.argv, lambda data: one_input(data, work))
    atheris.Fuzz()


if __name__ == "__main__":
    main()
