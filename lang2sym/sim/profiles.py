"""Profiles: who the bystanders are in a kind of place, and how right and how sure they are.

Every number here is our modelling choice (docs/sim.md explains each); the paper gives only the mall-like
model (most bystanders' targets displaced to a neighbouring node) and a Gaussian confidence.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class Profile:
    """One kind of place and its bystanders.

    A bystander is *wrong* with probability ``p_displaced`` (their mental map puts the target at a
    neighbouring node), ``p_other_place`` (they name another place altogether) or ``p_swap`` (they swap left
    and right, on top of either); otherwise right. A right bystander's familiarity is drawn uniformly from
    ``familiar``, a wrong one's from ``unfamiliar``: the ranges overlap, so tau_h says something, not all,
    about being right. Per-symbol confidence is familiarity times a Gaussian of the distance (m) from the
    bystander to the node the symbol leads to (``sigma_m``; the last symbol's node is their goal).
    """

    name: str
    description: str
    kinds: tuple[str, ...]  # floor plan kinds this profile runs on (``FloorPlan.kind``)
    bystanders: tuple[int, int]  # h_min, h_max: bystanders spawned per episode, drawn uniformly
    p_displaced: float
    p_other_place: float
    p_swap: float
    familiar: tuple[float, float]
    unfamiliar: tuple[float, float]
    sigma_m: float = 40.0
    sees_target: bool = True  # a bystander within one corridor of the target sees it: always right, sure
    voices: tuple[str, ...] = ("plain", "chatty", "terse", "confident")
    # how confidence becomes cues (bystanders.cue_plan_for): "calibrated" (expected heard = meant) or "linear"
    cues: str = "calibrated"
    # CuePlan probability per unit of unsureness (1 - mean confidence): hesitation, hedge, repair, repetition
    # (with cues="calibrated" only repair and repetition are used)
    cue_gain: tuple[float, float, float, float] = (1.2, 1.2, 0.3, 0.2)
    landmarks: float = 0.3  # CuePlan.landmarks: how often a place on the way is mentioned
    variants: int = 4  # ways one bystander type words the same route (bounds the utterance cache)
    # fixed scenarios (floor plan, start place, heading, target place), for start_target="fixed"
    scenarios: tuple[tuple[str, str, str, str], ...] = ()

    def __post_init__(self) -> None:
        lo, hi = self.bystanders
        if not 0 <= lo <= hi:
            raise ValueError(f"profile {self.name!r}: bystanders must be 0 <= h_min <= h_max, got {lo}, {hi}")
        if self.p_displaced + self.p_other_place > 1 or min(self.p_displaced, self.p_other_place) < 0:
            raise ValueError(f"profile {self.name!r}: p_displaced + p_other_place must lie in [0, 1]")
        if not 0 <= self.p_swap <= 1:
            raise ValueError(f"profile {self.name!r}: p_swap must lie in [0, 1]")
        for rng_name in ("familiar", "unfamiliar"):
            a, b = getattr(self, rng_name)
            if not 0 < a <= b <= 1:
                raise ValueError(f"profile {self.name!r}: {rng_name} must be 0 < low <= high <= 1")
        if self.cues not in ("calibrated", "linear"):
            raise ValueError(f"profile {self.name!r}: cues must be calibrated or linear, got {self.cues!r}")
        if self.sigma_m <= 0 or self.variants < 1 or not self.voices:
            raise ValueError(f"profile {self.name!r}: sigma_m > 0, variants >= 1 and some voices needed")

    def to_dict(self) -> dict:
        return asdict(self)


PROFILES: dict[str, Profile] = {
    p.name: p
    for p in (
        Profile(
            name="office",
            description="An office floor: a few people who work there; nearly all know the way and say so.",
            kinds=("office",),
            bystanders=(3, 6),
            p_displaced=0.1,
            p_other_place=0.0,
            p_swap=0.0,
            familiar=(0.8, 1.0),
            unfamiliar=(0.4, 0.8),
            voices=("plain", "confident", "terse", "chatty"),
            scenarios=(("office_tower", "stairs_west", "E", "ceo_office"),),
        ),
        Profile(
            name="mall",
            description="A shopping mall (the paper's model): most shoppers' mental maps put the target one "
            "corridor off; they are less sure than staff.",
            kinds=("mall",),
            bystanders=(4, 10),
            p_displaced=0.7,
            p_other_place=0.0,
            p_swap=0.0,
            familiar=(0.7, 1.0),
            unfamiliar=(0.4, 0.9),
            sigma_m=60.0,
            voices=("plain", "chatty", "lost", "non_native"),
            scenarios=(("shopping_mall", "west_entrance", "E", "toilets"),),
        ),
        Profile(
            name="misleading",
            description="A crowded station or airport: many travellers name a different place altogether and "
            "some swap left and right; the wrong ones tend to sound less sure.",
            kinds=("train_station", "airport"),
            bystanders=(8, 14),
            p_displaced=0.1,
            p_other_place=0.35,
            p_swap=0.15,
            familiar=(0.55, 1.0),
            unfamiliar=(0.2, 0.65),
            sigma_m=100.0,
            voices=("plain", "asr", "non_native", "chatty"),
            scenarios=(
                ("train_station", "main_entrance", "E", "waiting_room"),
                ("airport_concourse", "security", "N", "gate_7"),
            ),
        ),
    )
}


def get_profile(name: str | Profile) -> Profile:
    """A profile by name (or the profile itself); a clear error lists the known names."""
    if isinstance(name, Profile):
        return name
    try:
        return PROFILES[name]
    except KeyError:
        raise ValueError(f"unknown profile {name!r}; known: {', '.join(PROFILES)}") from None
