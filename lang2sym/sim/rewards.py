"""The reward r = r_i + r_t + r_g + r_s and every constant in it (:class:`RewardConfig`).

The terms follow the paper's structure as the issue states it; the paper's text and constants were not
available to us, so the exact conditions and every value below are **our decision** (docs/sim.md):

- r_i, interaction: ``r_wronginter`` for asking with nobody at hand or for the interactions beyond ``i_min``
  in an episode; ``r_nointer`` for passing up a bystander at hand while having no guidance.
- r_t, target: ``r_reached`` when the robot reaches the target.
- r_g, gateways, on reaching the target: ``r_gmin`` if it crossed the fewest gateways possible
  (N_G == N_Gmin, N_Gmin from ``FloorPlan.shortest_symbols``), else ``-w_n * (N_G - N_Gmin)``.
- r_s, symbols, at a gateway where the robot has guidance, in one of two schemes:

  - ``scheme="calibrated"`` (the default): trust is paid for being *right*. S[t] is right when its move
    leads one corridor closer to the target. Following right guidance earns ``r_follow + w_c``; following
    wrong guidance costs ``w_c`` (no r_follow); not following earns ``+w_c`` if S[t] was wrong and ``-w_c``
    if it was right, plus ``r_optimal`` if the move taken is on a shortest path.
  - ``scheme="paper"`` (the reproduction of the paper's setup as the issue states it): following S[t] earns
    ``r_follow + r_trust`` with ``r_trust = -w_o * |tau_h[t] - tau_r|``, right or wrong; not following it but
    taking a move on a shortest path earns ``r_optimal``. This pays for following wrong guidance, and
    r_trust pays for copying tau_h into tau_r rather than for trusting well.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace

REWARD_SCHEMES = ("calibrated", "paper")


@dataclass(frozen=True)
class RewardConfig:
    """Every constant of the reward (our values; the paper's were not available). ``scheme`` picks r_s (the
    module docstring); ``w_o = 0`` removes the paper scheme's r_trust, ``w_c = 0`` the calibrated one's."""

    r_reached: float = 10.0  # r_t: the target is reached
    r_gmin: float = 2.0  # r_g: reached through the fewest gateways
    w_n: float = 0.5  # r_g: -w_n per gateway beyond N_Gmin
    r_follow: float = 0.2  # r_s: the executed move is the guidance's S[t]
    w_o: float = 0.5  # r_s: r_trust = -w_o |tau_h[t] - tau_r| when following
    r_optimal: float = 0.2  # r_s: guidance not followed, but the move is on a shortest path
    r_nointer: float = -0.2  # r_i: a bystander at hand, no guidance, and the robot does not ask
    r_wronginter: float = -0.2  # r_i: asking with nobody at hand, or beyond i_min interactions
    i_min: int = 2  # interactions per episode before each further one costs r_wronginter
    scheme: str = "calibrated"  # r_s: "calibrated" (trust paid for being right) or "paper"
    w_c: float = 0.5  # r_s, calibrated: +w_c for a follow decision that was right, -w_c for a wrong one

    def __post_init__(self) -> None:
        if self.scheme not in REWARD_SCHEMES:
            raise ValueError(
                f"RewardConfig.scheme must be one of {', '.join(REWARD_SCHEMES)}, got {self.scheme!r}"
            )

    @classmethod
    def paper(cls, **changes) -> RewardConfig:
        """The paper's setup (scheme "paper"), for its reproduction in mode paper."""
        return replace(cls(scheme="paper"), **changes)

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
    cfg: RewardConfig, followed: bool, right: bool, optimal: bool, tau_h: float, tau_r: float
) -> tuple[float, str]:
    """r_s and why, at a gateway where the robot had guidance. ``right``: S[t] leads one corridor closer to
    the target; ``optimal``: the executed move does (equal to ``right`` when the robot followed)."""
    if cfg.scheme == "calibrated":
        if followed:
            if right:
                return cfg.r_follow + cfg.w_c, "follow + trust: followed right guidance"
            return -cfg.w_c, "trust: followed wrong guidance"
        trust = cfg.w_c if not right else -cfg.w_c
        base = cfg.r_optimal if optimal else 0.0
        what = "refused wrong guidance" if not right else "refused right guidance"
        return base + trust, f"{'optimal + ' if optimal else ''}trust: {what}"
    if followed:
        return cfg.r_follow - cfg.w_o * abs(tau_h - tau_r), "follow + trust: -w_o |tau_h[t] - tau_r|"
    if optimal:
        return cfg.r_optimal, "optimal: did not follow, took a shortest-path move"
    return 0.0, "did not follow, not a shortest-path move"
