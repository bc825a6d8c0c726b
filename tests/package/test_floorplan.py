"""Floor plans and the spec's execution model."""

import itertools
import json

import pytest

from lang2sym import datasets
from lang2sym.floorplan import (
    HEADINGS,
    ExecutionError,
    FloorPlan,
    FloorPlanError,
    map_to_symbols,
    relative_symbol,
    turn,
)

#   e   f          a T-junction at b, a corner at c, a dead end at a
#   |   |
#   d - c - g
#       |
#   a - b
PLAN = FloorPlan.from_dict(
    {
        "name": "t",
        "nodes": {"a": [0, 0], "b": [2, 0], "c": [2, 2], "d": [0, 2], "e": [0, 4], "f": [2, 4], "g": [4, 2]},
        "edges": [["a", "b"], ["b", "c"], ["c", "d"], ["d", "e"], ["c", "f"], ["c", "g"]],
        "places": {"lab": "e", "lift": "g"},
    }
)


def test_turn_and_relative_symbol_are_inverse():
    for heading, symbol in itertools.product(HEADINGS, ("U", "L", "R", "D")):
        assert relative_symbol(heading, turn(heading, symbol)) == symbol
    assert (
        turn("N", "L") == "W" and turn("N", "R") == "E" and turn("E", "D") == "W" and turn("S", "U*") == "S"
    )


def test_map_to_symbols():
    assert map_to_symbols(["E", "N", "N", "W"], "E") == ["U", "L", "U", "L"]


def test_execute_straight_turns_and_second_left():
    route = PLAN.execute(["U", "L", "R"], "a", "E")
    assert route.nodes == ("a", "b", "c", "g") and route.moves == ("E", "N", "E") and route.heading == "E"
    # from a facing east, b has no straight branch: the error names the symbol, node and heading
    with pytest.raises(ExecutionError) as err:
        PLAN.execute(["U", "U", "L"], "a", "E")
    assert (err.value.index, err.value.node, err.value.heading) == (1, "b", "E")
    assert "symbol 1 (U) has no branch at node 'b' facing E" in str(err.value)


def test_hop_distances_count_corridors_from_a_node_or_a_place():
    assert PLAN.hop_distances("a") == {"a": 0, "b": 1, "c": 2, "d": 3, "f": 3, "g": 3, "e": 4}
    assert PLAN.hop_distances("lab") == PLAN.hop_distances("e")
    island = FloorPlan.from_dict(
        {"name": "i", "nodes": {"x": [0, 0], "y": [1, 0], "z": [5, 5]}, "edges": [["x", "y"]]}
    )
    assert island.hop_distances("x") == {"x": 0, "y": 1}  # z is unreachable: not listed


def test_u_star_runs_to_the_end_of_the_corridor_and_d_goes_back():
    assert PLAN.execute(["U*"], "b", "N").end == "f"
    assert PLAN.execute(["U*", "D"], "b", "N").nodes == ("b", "c", "f", "c")
    assert PLAN.execute(["U", "L", "R"], "b", "N").end == PLAN.node_of("lab")
    assert PLAN.node_of("lab") == "e"


def test_shortest_symbols_reach_the_target_with_fewest_symbols():
    assert PLAN.shortest_symbols("a", "E", "lab") == ["U", "L", "L", "R"]
    assert PLAN.shortest_symbols("b", "N", "f", compress=True) == ["U*"]
    assert PLAN.shortest_symbols("a", "E", "a") == []


def test_shortest_symbols_execute_to_the_target_on_every_shipped_plan():
    for name in datasets.floorplan_names():
        plan = datasets.load_floorplan(name)
        for start, target in itertools.islice(itertools.permutations(sorted(plan.nodes), 2), 0, None, 7):
            for heading in HEADINGS:
                for compress in (False, True):
                    symbols = plan.shortest_symbols(start, heading, target, compress=compress)
                    assert plan.execute(symbols, start, heading).end == target


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"name": "x", "nodes": {"a": [0, 0], "b": [1, 1]}, "edges": [["a", "b"]]}, "not along a grid axis"),
        ({"name": "x", "nodes": {"a": [0, 0]}, "edges": [["a", "z"]]}, "unknown node 'z'"),
        (
            {
                "name": "x",
                "nodes": {"a": [0, 0], "b": [0, 1], "c": [0, 2]},
                "edges": [["a", "b"], ["a", "c"]],
            },
            "two corridors to the N",
        ),
        ({"name": "x", "nodes": {"a": [0, 0]}, "edges": [], "places": {"lab": "q"}}, "unknown node 'q'"),
        ({"name": "x", "nodes": {}, "edges": [], "colour": "red"}, "unknown key"),
        ({"nodes": {}, "edges": []}, "missing key 'name'"),
    ],
)
def test_bad_floor_plans_are_refused_with_a_reason(data, message):
    with pytest.raises(FloorPlanError, match=message):
        FloorPlan.from_dict(data)


def test_load_names_the_file(tmp_path):
    path = tmp_path / "plan.json"
    path.write_text("{not json")
    with pytest.raises(FloorPlanError, match="plan.json"):
        FloorPlan.load(path)
    path.write_text(json.dumps(PLAN.to_dict()))
    assert FloorPlan.load(path).to_dict() == PLAN.to_dict()


def test_unreachable_target_and_bad_heading():
    island = FloorPlan.from_dict({"name": "i", "nodes": {"a": [0, 0], "b": [5, 5]}, "edges": []})
    with pytest.raises(ValueError, match="cannot be reached"):
        island.shortest_symbols("a", "N", "b")
    with pytest.raises(ValueError, match="heading 'X'"):
        PLAN.execute(["U"], "a", "X")
