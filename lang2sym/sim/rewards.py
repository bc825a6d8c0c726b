"""The reward r = r_i + r_t + r_g + r_s and every constant in it (:class:`RewardConfig`).

The terms follow the paper's structure as the issue states it; the paper's text and constants were not
available to us, so the exact conditions and every value below are **our decision** (docs/sim.md):

- r_i, interaction: ``r_wronginter`` for asking with nobody at hand or for the interactions beyond ``i_min``
  in an episode; ``r_nointer`` for passing up a bystander at hand while having no guidance.
- r_t, target: ``r_reached`` when the robot reaches the target.
- r_g, gateways, on reaching the target: ``r_gmin`` if it crossed the fewest gateways possible
  (N_G == N_Gmin, N_Gmin from ``FloorPlan.shortest_symbols``), else ``-w_n * (N_G - N_Gmin)``.
- r_s, symbols, at a gateway where the robot has guidance: following S[t] earns ``r_follow + r_trust`` with
  ``r_trust = -w_o * |tau_h[t] - tau_r|``; not following it but taking a move on a shortest path to the
  target earns ``r_optimal`` (distrust that was right).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class RewardConfig:
    """Every constant of the reward (our values; the paper's were not available). ``w_o = 0`` removes the
    trust term r_trust (the "without trust reward" runs of docs/results.md)."""

    r_reached: float = 10.0  # r_t: the target is reached
    r_gmin: float = 2.0  # r_g: reached through the fewest gateways
    w_n: float = 0.5  # r_g: -w_n per gateway beyond N_Gmin
    r_follow: float = 0.2  # r_s: the executed move is the guidance's S[t]
    w_o: float = 0.5  # r_s: r_trust = -w_o |tau_h[t] - tau_r| when following
    r_optimal: float = 0.2  # r_s: guidance not followed, but the move is on a shortest path
    r_nointer: float = -0.2  # r_i: a bystander at hand, no guidance, and the robot does not ask
    r_wronginter: float = -0.2  # r_i: asking with nobody at hand, or beyond i_min interactions
    i_min: int = 2  # interactions per episode before each further one costs r_wronginter

    def to_dict(self) -> dict:
        return asdict(self)


def interaction_reward(
    cfg: RewardConfig, asked: bool, at_hand: bool, guided: bool, n_i: int
) -> tuple[float, str]:
    """r_i and why. ``n_i`` counts interactions including this one."""
    if asked:
        if not at_hand:
            return cfg.r_wronginter, "wronginter: asked with nobody at hand"
        if n_i > cfg.i_min:
            return cfg.r_wronginter, "wronginter: interaction beyond I_min"
        return 0.0, "asked within I_min"
    if at_hand and not guided:
        return cfg.r_nointer, "nointer: a bystander at hand, no guidance, did not ask"
    return 0.0, ""


def arrival_rewards(cfg: RewardConfig, n_g: int, n_gmin: int) -> tuple[float, float, str]:
    """(r_t, r_g, why) when the target is reached after crossing ``n_g`` gateways."""
    if n_g <= n_gmin:
        return cfg.r_reached, cfg.r_gmin, "gmin: fewest gateways"
    return cfg.r_reached, -cfg.w_n * (n_g - n_gmin), f"{n_g - n_gmin} gateway(s) beyond N_Gmin"


def symbol_reward(
    cfg: RewardConfig, followed: bool, optimal: bool, tau_h: float, tau_r: float
) -> tuple[float, str]:
    """r_s and why, at a gateway where the robot had guidance."""
    if followed:
        return cfg.r_follow - cfg.w_o * abs(tau_h - tau_r), "follow + trust: -w_o |tau_h[t] - tau_r|"
    if optimal:
        return cfg.r_optimal, "optimal: did not follow, took a shortest-path move"
    return 0.0, "did not follow, not a shortest-path move"
