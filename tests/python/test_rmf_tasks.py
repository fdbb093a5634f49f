"""rmf/tasks.json (issue 25): one Open-RMF task request per robot, validated against the
Open-RMF JSON schemas vendored unmodified in tests/data/rmf_schemas (SOURCES.md there names
their repositories and commits), and checked against the run's schedule.json."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from actmap import plan_scenario
from jsonschema import Draft202012Validator
from referencing import Registry, Resource

REPO = Path(__file__).resolve().parents[2]
SCHEMAS = REPO / "tests" / "data" / "rmf_schemas"
SCENARIOS = [
    REPO / "data" / "scenarios" / "depot-fleet.yaml",
    REPO / "data" / "scenarios" / "corridor-high.yaml",
]


def _schemas() -> dict[str, dict]:
    out = {p.name: json.loads(p.read_text()) for p in sorted(SCHEMAS.glob("*.json"))}
    assert set(out) == {
        "task_request.json",
        "robot_task_request.json",
        "task_description__compose.json",
        "event_description__go_to_place.json",
        "event_description__perform_action.json",
        "place.json",
    }
    return out


def _validator(name: str) -> Draft202012Validator:
    schemas = _schemas()
    registry = Registry().with_resources(
        (s["$id"], Resource.from_contents(s)) for s in schemas.values()
    )
    schema = schemas[name]
    Draft202012Validator.check_schema(schema)
    return Draft202012Validator(schema, registry=registry)


ACTIVITY = {
    "go_to_place": "event_description__go_to_place.json",
    "perform_action": "event_description__perform_action.json",
}


def check_tasks(tasks: dict, schedule: dict) -> None:
    robot_request = _validator("robot_task_request.json")
    compose = _validator("task_description__compose.json")
    activities = {k: _validator(v) for k, v in ACTIVITY.items()}
    place = _validator("place.json")
    with_stops = {
        r for r, segs in schedule["robots"].items() if any(s["kind"] == "actuate" for s in segs)
    }
    assert sorted(r["robot"] for r in tasks["requests"]) == sorted(with_stops)
    for request in tasks["requests"]:
        robot_request.validate(request)
        assert request["type"] == "robot_task_request"
        task = request["request"]
        assert task["category"] == "compose"
        compose.validate(task["description"])
        phases = task["description"]["phases"]
        for phase in phases:
            activity = phase["activity"]
            activities[activity["category"]].validate(activity["description"])
        stops = [s for s in schedule["robots"][request["robot"]] if s["kind"] == "actuate"]
        actions = [
            p["activity"]["description"]
            for p in phases
            if p["activity"]["category"] == "perform_action"
        ]
        assert len(actions) == len(stops)
        for action, seg in zip(actions, stops):
            assert action["category"] == "clean"
            assert action["unix_millis_action_duration_estimate"] == round(
                (seg["t1"] - seg["t0"]) * 1000
            )
            assert action["description"]["goals"] == seg["goals"]
            place.validate(action["expected_finish_location"])
            assert tasks["places"][action["expected_finish_location"]] == pytest.approx(
                seg["path"][0]
            )
        # Each action is preceded by going to where it is performed.
        for before, phase in zip(phases, phases[1:]):
            if phase["activity"]["category"] == "perform_action":
                assert before["activity"]["category"] == "go_to_place"
                assert (
                    before["activity"]["description"]
                    == phase["activity"]["description"]["expected_finish_location"]
                )


@pytest.mark.parametrize("scenario", SCENARIOS, ids=lambda p: p.stem)
def test_tasks_validate_against_the_rmf_schemas(scenario, tmp_path):
    result = plan_scenario(scenario, out_dir=tmp_path / "run")
    assert result.valid
    tasks = json.loads((tmp_path / "run" / "rmf" / "tasks.json").read_text())
    schedule = json.loads((tmp_path / "run" / "schedule.json").read_text())
    assert tasks["frame"] == "map"
    check_tasks(tasks, schedule)


def test_the_validator_rejects_a_broken_request():
    """The schemas do bite: a compose task without phases, an action without its category."""
    compose = _validator("task_description__compose.json")
    assert not compose.is_valid({"category": "clean"})
    action = _validator("event_description__perform_action.json")
    assert not action.is_valid({"description": {}})
    assert not action.is_valid(
        {"category": "clean", "description": {}, "unix_millis_action_duration_estimate": 1.5}
    )
