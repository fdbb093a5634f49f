"""Benchmark: what zones and a keepout mask add to a run, on the 40-robot warehouse fleet.

    .venv/bin/python benchmarks/zones/bench_zones.py [--fleet warehouse-40] [--repeat 3]

Three variants of benchmarks/scale/scenarios/<fleet>.yaml, each run ``--repeat`` times in turn
(`actmap run`, MAPM-LB-EC, defaults), all in one run of this script:

- ``plain``: the fleet as shipped;
- ``neutral zones``: the same problem with a zone file (a cover zone over the whole map, a skip
  zone over the outer wall, a keepout zone over a wall corner) and a Nav2 keepout mask whose
  keepout pixels are the map's own obstacles: every zone is rasterised, the mask loaded and
  resampled and both masks handed to the native grid, yet goals, L and the plans stay the
  same (checked: the assignment is identical), so the difference is the zones' overhead;
- ``zoned``: a different problem, an area selection (cover two thirds of the hall) with a skip
  zone and keepout lanes: shown for scale, not comparable;
- ``neutral capabilities``: plain with every robot a mop and every goal needing one
  (``default_require: [mop]``): the typed task with capabilities, the same assignment
  (checked), so the difference is the capabilities' overhead.

Columns: median of ``times.total`` (in-process, reading the scenario to the report), of
``times.map_load`` (where zones are rasterised and the mask resampled) and of the whole
process's wall clock. Writes benchmarks/zones/README.md and the `zones` section of
benchmarks/README.md.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml
from PIL import Image

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(REPO / "benchmarks"))
SCALE = REPO / "benchmarks" / "scale" / "scenarios"

from report import machine, write_section  # noqa: E402


def _box(x0: float, y0: float, x1: float, y1: float) -> list[list[float]]:
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]]


def _feature(name: str, kind: str, ring: list[list[float]]) -> dict:
    return {
        "type": "Feature",
        "properties": {"name": name, "kind": kind},
        "geometry": {"type": "Polygon", "coordinates": [ring]},
    }


def variants(fleet: Path, work: Path) -> dict[str, Path]:
    """The three scenario files (see the module docstring), written into ``work``."""
    spec = yaml.safe_load(fleet.read_text())
    image = fleet.parent / spec["map"]
    spec["map"] = str(image)
    res = float(spec["resolution"])
    grey = np.asarray(Image.open(image).convert("L"))
    rows, cols = grey.shape
    w, h = cols * res, rows * res
    out = {}
    plain = work / "plain.yaml"
    plain.write_text(yaml.safe_dump(spec | {"name": "plain"}))
    out["plain"] = plain
    # The mask: the map's obstacles (occupancy > 0.5 as an image map reads it), same grid.
    obstacle = (255.0 - grey) / 255.0 > 0.5
    Image.fromarray(np.where(obstacle, 0, 254).astype(np.uint8)).save(work / "mask.pgm")
    (work / "mask.yaml").write_text(
        f"image: mask.pgm\nmode: trinary\nresolution: {res}\norigin: [0.0, 0.0, 0.0]\n"
        "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
    )
    neutral = {
        "type": "FeatureCollection",
        "features": [
            _feature("all", "cover", _box(-1.0, -1.0, w + 1.0, h + 1.0)),
            _feature("wall", "skip", _box(0.0, h - 0.1, w, h)),  # the outer wall's top row
            _feature("corner", "keepout", _box(0.0, 0.0, 0.1, 0.1)),
        ],
    }
    (work / "neutral.geojson").write_text(json.dumps(neutral))
    path = work / "neutral.yaml"
    path.write_text(
        yaml.safe_dump(
            spec | {"name": "neutral", "zones": "neutral.geojson", "keepout_mask": "mask.yaml"}
        )
    )
    out["neutral zones"] = path
    # Two keepout lanes 0.6 m wide, where no robot starts within 1.5 m.
    starts_x = [float(r["start"][0]) for r in spec["robots"]]
    lanes = [
        x
        for x in np.arange(w * 0.25, w * 0.65, 0.5)
        if all(abs(x + 0.3 - sx) > 1.5 for sx in starts_x)
    ]
    lanes = [lanes[0], lanes[-1]]
    zoned = {
        "type": "FeatureCollection",
        "features": [
            _feature("hall", "cover", _box(0.5, 0.5, w * 2 / 3, h - 0.5)),
            _feature("office", "skip", _box(w * 0.1, h * 0.1, w * 0.25, h * 0.25)),
            *(
                _feature(f"lane-{k}", "keepout", _box(x, h * 0.2, x + 0.6, h * 0.8))
                for k, x in enumerate(lanes)
            ),
        ],
    }
    (work / "zoned.geojson").write_text(json.dumps(zoned))
    path = work / "zoned.yaml"
    path.write_text(yaml.safe_dump(spec | {"name": "zoned", "zones": "zoned.geojson"}))
    out["zoned"] = path
    # Every robot a mop and every goal needing one: the typed task with capabilities (one unit
    # per goal, every robot capable), the same problem as plain (checked).
    mops = [r | {"capabilities": ["mop"]} for r in spec["robots"]]
    path = work / "capable.yaml"
    path.write_text(
        yaml.safe_dump(spec | {"name": "capable", "robots": mops, "default_require": ["mop"]})
    )
    out["neutral capabilities"] = path
    return out


def run(scenario: Path, out: Path) -> tuple[dict, float]:
    """The run's report and the process's wall seconds."""
    t0 = time.perf_counter()
    subprocess.run(
        [
            sys.executable,
            "-m",
            "actmap",
            "run",
            str(scenario),
            "--out",
            str(out),
            "--quiet",
            "--force",
        ],
        check=True,
        stdout=subprocess.DEVNULL,
    )
    return json.loads((out / "report.json").read_text()), time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--fleet", default="warehouse-40")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        files = variants(SCALE / f"{args.fleet}.yaml", work)
        results: dict[str, list[tuple[dict, float]]] = {name: [] for name in files}
        for k in range(args.repeat):
            for name, path in files.items():  # interleaved: like with like in one run
                results[name].append(run(path, work / f"{name.replace(' ', '-')}-{k}"))
                print(name, k, f"{results[name][-1][1]:.2f} s", flush=True)
    plain = results["plain"][0][0]
    neutral = results["neutral zones"][0][0]
    assert neutral["assignment"] == plain["assignment"], "the neutral zones changed the problem"
    capable = results["neutral capabilities"][0][0]
    assert capable["assignment"] == plain["assignment"], "the capabilities changed the problem"
    assert capable["unfeasible_units"] == [] and "unfeasible_units" not in plain

    def med(name: str, key: str | None) -> float:
        values = [w if key is None else r["times"][key] for r, w in results[name]]
        return statistics.median(values)

    base = med("plain", "total")
    rows = []
    for name in files:
        report = results[name][0][0]
        total = med(name, "total")
        share = "" if name == "plain" else f"{100.0 * (total - base) / base:+.1f} %"
        if name == "zoned":
            share = "(another problem)"
        rows.append(
            f"| {name} | {report['goals']} | {total:.2f} | {med(name, 'map_load'):.3f} | "
            f"{med(name, None):.2f} | {share} | {report['valid']} |"
        )
    body = "\n".join(
        [
            "## Zones: their overhead on the warehouse fleet",
            "",
            f"Machine: {machine()}. Command: `.venv/bin/python benchmarks/zones/bench_zones.py "
            f"--fleet {args.fleet} --repeat {args.repeat}` ({args.fleet}, MAPM-LB-EC, "
            "defaults; medians of the runs, interleaved in one run of this script). "
            "`neutral zones` is the same problem as `plain` with a zone file of three zones and "
            "a keepout mask of the whole map (same assignment, checked): its difference is "
            "what zones cost. `zoned` selects two thirds of the hall, skips an office and keeps "
            "two lanes out: another problem, for scale. `neutral capabilities` is `plain` with "
            "every robot `capabilities: [mop]` and `default_require: [mop]`: the typed task of "
            "actmap.capabilities (units, typed PDDL and plans), the same assignment (checked): "
            "its difference is what capabilities cost.",
            "",
            "| variant | goals | total s | map_load s | wall s | vs plain (total) | valid |",
            "|---|---|---|---|---|---|---|",
            *rows,
        ]
    )
    print(body)
    write_section(HERE / "README.md", "zones", body, heading="# Zones benchmark")
    write_section(REPO / "benchmarks" / "README.md", "zones", body)


if __name__ == "__main__":
    main()
