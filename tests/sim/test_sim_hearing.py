"""The robot hears a bystander through the Symbolizer: guidance that is not complete (a motion no symbol says)
is never taken for the whole route; the robot is left unguided, to ask again."""

from __future__ import annotations

import dataclasses

import pytest

pytest.importorskip("gymnasium")

from lang2sym.floorplan import FloorPlan  # noqa: E402
from lang2sym.sim import PROFILES, TrustNavEnv  # noqa: E402
from lang2sym.sim import bystanders as hearing_module  # noqa: E402
from lang2sym.sim.bystanders import Bystander, Hearing, Said  # noqa: E402
from lang2sym.sim.spaces import encode_action  # noqa: E402
from lang2sym.sim.world import Walker  # noqa: E402

PLUS = FloorPlan(
    name="plus",
    nodes={"a": (0, 0), "b": (2, 0), "c": (4, 0), "d": (2, 2), "e": (2, -2)},
    edges=[("a", "b"), ("b", "c"), ("b", "d"), ("b", "e")],
    places={"west": "a", "east": "c", "north": "d", "south": "e"},
    kind="test",
)
NOBODY = dataclasses.replace(PROFILES["office"], bystanders=(0, 0), sigma_m=1e6)
SAID = Said(("U", "L"), (1.0, 1.0), ((), ()), 0, "plain")


def _speaking(monkeypatch, text: str) -> None:
    """The bystander says ``text`` (the realizer never says a motion no symbol says; a person may)."""
    monkeypatch.setattr(hearing_module, "_realize", lambda key: text)


def test_hearing_reports_whether_the_route_is_complete(monkeypatch):
    hearing = Hearing(NOBODY, "symbolizer", cache=False)
    _speaking(monkeypatch, "go straight and then head north")
    heard = hearing.hear(SAID, 5)
    assert heard.symbols == ("U",) and heard.complete is False
    _speaking(monkeypatch, "go straight and take the first left")
    heard = hearing.hear(SAID, 5)
    assert heard.symbols == ("U", "L") and heard.complete is True
    assert Hearing(NOBODY, "true").hear(SAID, 5).complete is True


@pytest.mark.parametrize("text, guided", [("go straight and then head north", False), ("go straight", True)])
def test_an_incomplete_answer_leaves_the_robot_unguided(monkeypatch, text, guided):
    env = TrustNavEnv(NOBODY, "paper", "symbolizer", PLUS, start="west", target="north", heading="E")
    env.reset(seed=0)
    w = env.world
    walker = Walker(w, 1, 0.8, w.index["a"], w.index["b"], 1.0)
    env.place_bystanders([Bystander(walker, "right", False, 1.0, w.index["d"], 0, "plain")])
    env.hearing.cache = False
    _speaking(monkeypatch, text)
    *_, info = env.step(encode_action("I", 0.0))
    assert info["event"] == "asked"
    assert info["heard"]["complete"] is guided
    assert info["heard"]["symbols"] == ["U"]  # what was heard is reported either way
    assert env.guided is guided  # but only a whole route is followed
    assert env.layout.decode(env._obs())["symbols"] == (["U"] if guided else [])
