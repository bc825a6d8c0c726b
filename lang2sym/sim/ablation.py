"""What the robot hears of tau_h in an ablation (``TrustNavEnv(tau_h_ablation=...)``).

- None: the heard tau_h, unchanged.
- ``"constant:V"``: every heard tau_h is V (``sim ablate`` takes V = the mean heard tau_h of the normal run).
- ``"shuffled"``: each heard tau_h is replaced by one drawn at random from every tau_h this env has heard
  so far (this one included), so the values keep their distribution and lose their link to the speaker.

The gate of mode gated and the observation both see the ablated value; ``info["decision"]`` keeps the real
one, so the trust metrics still measure the robot against the evidence it was denied.
"""

from __future__ import annotations

import numpy as np

ABLATIONS = ("constant:V", "shuffled")


def parse_ablation(spec: str | None) -> tuple[str | None, float]:
    """``tau_h_ablation`` as (kind, value): (None, 0), ("constant", V) or ("shuffled", 0)."""
    if spec is None:
        return None, 0.0
    if spec == "shuffled":
        return "shuffled", 0.0
    if isinstance(spec, str) and spec.startswith("constant:"):
        try:
            value = float(spec.split(":", 1)[1])
        except ValueError:
            value = -1.0
        if 0.0 <= value <= 1.0:
            return "constant", value
    raise ValueError(
        f"tau_h_ablation must be None, 'shuffled' or 'constant:V' with V in [0, 1], got {spec!r}"
    )


class TauHAblation:
    """Applies one ablation to each heard tau_h tuple (the "shuffled" pool lives as long as the env)."""

    def __init__(self, spec: str | None):
        self.spec = spec
        self.kind, self.value = parse_ablation(spec)
        self.pool: list[float] = []

    def apply(self, tau_h: tuple[float, ...], rng: np.random.Generator) -> tuple[float, ...]:
        if self.kind == "constant":
            return tuple(self.value for _ in tau_h)
        if self.kind == "shuffled":
            self.pool.extend(tau_h)
            return tuple(self.pool[int(rng.integers(len(self.pool)))] for _ in tau_h)
        return tau_h


def ablation_report(
    run_dirs: list[str], episodes: int, seed: int = 0, retrained: list[str] | None = None, **where
) -> dict:
    """The runs (seeds of one setting) evaluated as trained, with every heard tau_h replaced by its mean
    over the normal evaluation (``tau_h_constant``) and shuffled (``tau_h_shuffled``), and, given
    ``retrained`` runs (trained without tau_h), those as trained. Each entry: success_rate with its 95%
    ``success_interval``, the trust metrics, and (ablations) ``drop``: normal minus it, in success rate,
    with the paired bootstrap interval over seeds and episodes."""
    from lang2sym.sim.evaluate import pooled
    from lang2sym.sim.grid import evaluate_one
    from lang2sym.sim.stats import bootstrap_difference

    def run(dirs: list[str], ablation: str | None) -> dict:
        return pooled([evaluate_one(d, episodes, seed, ablation=ablation, **where) for d in dirs])

    normal = run(run_dirs, None)
    mean_tau_h = normal["mean_tau_h"] if normal["mean_tau_h"] is not None else 0.5
    parts = {
        "normal": normal,
        "tau_h_constant": run(run_dirs, f"constant:{mean_tau_h:.4f}"),
        "tau_h_shuffled": run(run_dirs, "shuffled"),
    }
    if retrained:
        parts["retrained_without_tau_h"] = run(retrained, None)

    def rows(report: dict, n_seeds: int) -> list[list[float]]:
        flags = [float(s["success"]) for s in report["per_episode"]]
        return [flags[k * episodes : (k + 1) * episodes] for k in range(n_seeds)]

    out = {}
    for name, report in parts.items():
        entry = {
            "success_rate": report["success_rate"],
            "success_interval": list(report["success_interval"]),
            "reward": report["reward"],
            "mean_tau_h": report["mean_tau_h"],
            "seeds": report.get("seeds", 1),
            "trust": report["trust"],
        }
        if name != "normal":  # the retrained runs pair with the first as many seeds of the normal ones
            n = len(retrained) if name == "retrained_without_tau_h" else len(run_dirs)
            if n <= len(run_dirs):
                mean, low, high = bootstrap_difference(rows(normal, len(run_dirs))[:n], rows(report, n))
                entry["drop"] = {"mean": mean, "interval": [low, high], "seeds": n}
        out[name] = entry
    out["tau_h_constant"]["value"] = round(mean_tau_h, 4)
    return out
