"""actmap.indented_json writes the bytes of ``json.dumps(value, indent=n) + "\\n"``: judged by
Python's own json encoder (the independent checker) on generated values, on the tricky strings
(brackets, colons, commas, quotes and backslashes inside strings, non-ASCII text, empty
containers) and on a finished run's route graph; bad input is refused."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from actmap import _core
from actmap.indented_json import write_indented_json
from hypothesis import given, settings
from hypothesis import strategies as st

_scalars = (
    st.none()
    | st.booleans()
    | st.integers(min_value=-(10**30), max_value=10**30)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=12)
)
_values = st.recursive(
    _scalars,
    lambda inner: (
        st.lists(inner, max_size=5) | st.dictionaries(st.text(max_size=6), inner, max_size=5)
    ),
    max_leaves=40,
)


def _written(tmp: Path, value: object, indent: int) -> str:
    path = tmp / "x.json"
    write_indented_json(path, value, indent)
    return path.read_text(encoding="ascii")


@settings(max_examples=300, deadline=None)
@given(value=_values, indent=st.sampled_from([0, 1, 2, 4]))
def test_same_bytes_as_json_dumps(
    tmp_path_factory: pytest.TempPathFactory, value: object, indent: int
) -> None:
    tmp = tmp_path_factory.mktemp("j")
    assert _written(tmp, value, indent) == json.dumps(value, indent=indent) + "\n"


@pytest.mark.parametrize(
    "value",
    [
        {},
        [],
        {"a": [], "b": {}},
        [[], {}, [[]], [{}]],
        {'x"y:,[{': ["]}", "\\", '\\"', "é∑😀", ""]},
        {"": {"": {"": []}}},
        [math.nan, math.inf, -math.inf, 1e-300, -0.0, 10**20],
    ],
)
def test_tricky_values(tmp_path: Path, value: object) -> None:
    for indent in (0, 1, 2):
        assert _written(tmp_path, value, indent) == json.dumps(value, indent=indent) + "\n"


def test_a_route_graph_of_a_run(tmp_path: Path) -> None:
    """A graph as write_route_graphs makes it: nodes, stops, polylines of floats."""
    from actmap.nav2_route_graph import route_graph

    segments = [
        {"t0": 0.0, "t1": 1.5, "kind": "navigate", "path": [[0, 0], [0.5, 1], [1, 1]], "goals": []},
        {"t0": 1.5, "t1": 4.0, "kind": "actuate", "path": [[1, 1]], "goals": ["wp_0_1"]},
        {"t0": 4.0, "t1": 6.0, "kind": "navigate", "path": [[1, 1], [2, 3.25]], "goals": []},
    ]
    graph = route_graph("r1", segments)
    assert _written(tmp_path, graph, 1) == json.dumps(graph, indent=1) + "\n"


def test_refused(tmp_path: Path) -> None:
    with pytest.raises(TypeError):
        write_indented_json(tmp_path / "x.json", {"a": object()}, 1)
    assert not (tmp_path / "x.json").exists()
    for bad in ("[1,2", "[1]]", '"abc', "[1, 2]"):
        with pytest.raises(ValueError):
            _core.write_indented_json(str(tmp_path / "y.json"), bad, 1)
    with pytest.raises(ValueError):
        _core.write_indented_json(str(tmp_path / "y.json"), "[]", -1)
    with pytest.raises(FileNotFoundError):
        write_indented_json(tmp_path / "no" / "such" / "x.json", [1], 1)
