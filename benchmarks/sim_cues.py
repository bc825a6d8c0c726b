"""What the robot hears of a bystander's confidence, per cue model (Profile.cues linear | calibrated).

    python benchmarks/sim_cues.py [--episodes 150] [--seed 50000]

For every bystander at the start of each episode (as tests/sim/test_sim_policies.py does): is their route
right (S equals the true route's first l_max symbols), their meant confidence, and the tau_h heard through the
realizer and the Symbolizer. Prints the area under the ROC curve for "right" of the meant S[0] confidence,
the heard S[0] tau_h and the heard guidance tau_h (the mean over its symbols), and the mean error and bias
of the heard guidance tau_h against the meant one.
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics


def auc(pos: list[float], neg: list[float]) -> float:
    return sum((p > n) + 0.5 * (p == n) for p in pos for n in neg) / (len(pos) * len(neg))


def lines(profile, episodes: int, seed: int) -> list[tuple]:
    from lang2sym.sim.bystanders import Hearing
    from lang2sym.sim.env import TrustNavEnv

    env, hearing, out = TrustNavEnv(profile, hearing="true"), Hearing(profile, "symbolizer"), []
    for episode in range(episodes):
        env.reset(seed=seed + episode)
        route, _ = env.world.route(env.start, env.heading, env.target)
        for person in env.bystanders:
            said = person.say(env.world, env.start, env.heading, env.target, 0.0, profile, 5)
            heard = hearing.hear(said, 5)
            if said.symbols and heard.tau_h:
                meant = statistics.fmean(said.confidence)
                heard_mean = statistics.fmean(heard.tau_h)
                out.append((said.symbols == route[:5], said.confidence[0], heard.tau_h[0], heard_mean, meant))
    return out  # (right, meant S[0], heard S[0], heard guidance, meant guidance)


def main() -> None:
    from lang2sym.sim.profiles import PROFILES

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=150)
    parser.add_argument("--seed", type=int, default=50_000)
    args = parser.parse_args()
    print(
        "| profile | cues | bystanders | AUC meant S[0] | AUC heard S[0] | AUC heard guidance | error | bias"
    )
    print("|---|---|---|---|---|---|---|---|")
    for name in ("office", "mall", "misleading"):
        for cues in ("linear", "calibrated"):
            rows = lines(dataclasses.replace(PROFILES[name], cues=cues), args.episodes, args.seed)
            areas = [auc([r[i] for r in rows if r[0]], [r[i] for r in rows if not r[0]]) for i in (1, 2, 3)]
            error = statistics.fmean(abs(r[3] - r[4]) for r in rows)
            bias = statistics.fmean(r[3] - r[4] for r in rows)
            print(
                f"| {name} | {cues} | {len(rows)} | "
                + " | ".join(f"{a:.3f}" for a in areas)
                + f" | {error:.3f} | {bias:+.3f} |"
            )


if __name__ == "__main__":
    main()
