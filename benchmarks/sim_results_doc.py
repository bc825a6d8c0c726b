"""docs/results.md from the results JSON of benchmarks/sim_results.py (``write_results``).

Every figure is on the held-out scenarios unless a table says otherwise, with its 95% interval: the
bootstrap over training seeds and episodes for learned policies, the Wilson interval for baselines (one
policy seed, independent episodes), the paired bootstrap for differences on the same episodes. Each table
row names the command that reproduces it. A block between <!-- discussion --> and <!-- /discussion --> in an
existing results.md is kept (hand-written notes).
"""

from __future__ import annotations

import statistics
from pathlib import Path

KEEP_START, KEEP_END = "<!-- discussion -->", "<!-- /discussion -->"
PROFILES = ("office", "mall", "misleading")
DEFAULT, NO_TAU_H = "gated-memory", "gated-memory-no-tau_h"
LADDER = ("paper", "gated-paper-reward", "gated", "gated-memory")
RUNS = ".sim_runs"
LAST_TURN = {  # the figures for the last turn's policies (misleading, 300 episodes, its own protocol)
    "vs_gullible": "gated +4.7, paper +1.7 (training scenarios, 2 seeds)",
    "vs_threshold": "misleading gated -3.0, paper -6.0",
    "constant": "gated 64.0 -> 60.3 (-3.7), paper 62.0 -> 61.0 (-1.0)",
    "retrain": "gated 64.0 -> 65.0 (+1.0 better without tau_h), paper 62.0 -> 64.3/65.3",
    "auc": "0.51 (tau_r), corr(tau_r, tau_h) 0.07",
    "low": "follows wrong symbols 96% of the time",
    "oracle": "99.7% (bystander meetings count toward the 15-event cap); return 11.3 vs 12.4 asking",
}


def pct(x: float | None) -> str:
    return "-" if x is None else f"{100 * x:.1f}"


def interval(values) -> str:
    return f"[{100 * values[0]:.1f}, {100 * values[1]:.1f}]"


def num(x, digits: int = 2) -> str:
    return "-" if x is None else f"{x:.{digits}f}"


def paired(cells: dict, a: str, b: str) -> tuple[float, float, float]:
    from lang2sym.sim.stats import bootstrap_difference

    return bootstrap_difference(cells[a]["success"], cells[b]["success"])


def command(cell: dict, profile: str, policy: str, kind: str, episodes: int) -> str:
    where = (
        " --split heldout"
        if kind == "heldout"
        else f" --split all --floorplan {cell['env'].get('floorplan')}"
    )
    if ":" in policy:  # a baseline: "mode:name"
        mode, name = policy.split(":", 1)
        return (
            f"lang2sym sim evaluate --policy {name} --profile {profile} --mode {mode} --episodes {episodes}"
            f"{where} --json"
        )
    dirs = " ".join(f"--policy {RUNS}/{Path(p).name}" for p in cell["policies"])
    return f"lang2sym sim evaluate {dirs} --episodes {episodes}{where} --json"


TRUST_HEADER = "follow right | follow wrong | follow tau_h<0.3 | AUC follow | AUC P(follow) | AUC tau_h | corr(tau_r, tau_h)"  # noqa: E501


def trust_cells(t: dict) -> str:
    keys = (
        "follow_rate_right",
        "follow_rate_wrong",
        "follow_rate_low_tau_h",
        "auc_follow_right",
        "auc_p_follow_right",
        "auc_tau_h_right",
        "corr_tau_r_tau_h",
    )
    return " | ".join(num(t.get(k)) for k in keys)


def policy_rows(data: dict, profile: str, kind: str, commands: list[str]) -> list[str]:
    cells, episodes = data["cells"], data["args"]["episodes"]
    mode = "gated"
    best = data["thresholds"][f"{profile}|{mode}"]
    rows = [("learned (gated, memory)", f"{profile}|{DEFAULT}|{kind}")]
    rows += [(name, f"{profile}|{mode}:{name}|{kind}") for name in ("random", "gullible", "skeptical")]
    rows += [(f"best threshold ({best})", f"{profile}|{mode}:threshold:{best}|{kind}")]
    rows += [(name, f"{profile}|{mode}:{name}|{kind}") for name in ("oracle", "asking-oracle")]
    lines = []
    for label, key in rows:
        if key not in cells:
            continue
        c = cells[key]
        commands.append(command(c, profile, key.split("|")[1], kind, episodes))
        lines.append(
            f"| {profile} | {label} | {pct(c['success_rate'])} {interval(c['success_interval'])} | "
            f"{num(c['extra_gateways'])} | {num(c['interactions'])} | {num(c['reward'])} | "
            f"{trust_cells(c['trust'])} | ({len(commands)}) |"
        )
    return lines


def targets(data: dict) -> list[str]:
    cells, ablation = data["cells"], data["ablation"].get(DEFAULT, {})
    lines = ["| target | measured (95% interval) | last turn | met? |", "|---|---|---|---|"]
    for profile in PROFILES:
        best = data["thresholds"][f"{profile}|gated"]
        mean, low, high = paired(
            cells, f"{profile}|{DEFAULT}|heldout", f"{profile}|gated:threshold:{best}|heldout"
        )
        lines.append(
            f"| learned >= best fixed threshold ({best}), {profile} | {100 * mean:+.1f} points "
            f"[{100 * low:+.1f}, {100 * high:+.1f}] | "
            f"{LAST_TURN['vs_threshold'] if profile == 'misleading' else '-'} | "
            f"{'yes' if mean >= 0 else 'no'}{' (interval excludes 0)' if low > 0 else ''} |"
        )
    mean, low, high = paired(cells, f"misleading|{DEFAULT}|heldout", "misleading|gated:gullible|heldout")
    lines.append(
        f"| learned beats gullible by >= 5, misleading, interval excludes 0 | {100 * mean:+.1f} "
        f"[{100 * low:+.1f}, {100 * high:+.1f}] | {LAST_TURN['vs_gullible']} | "
        f"{'yes' if mean >= 0.05 and low > 0 else 'no'} |"
    )
    for name, label, last in (
        ("tau_h_constant", "tau_h constant (its mean)", "constant"),
        ("retrained_without_tau_h", "retrained without tau_h", "retrain"),
    ):
        if name in ablation and "drop" in ablation[name]:
            d = ablation[name]["drop"]
            lines.append(
                f"| {label} drops success >= 5, misleading, interval excludes 0 | {100 * d['mean']:+.1f} "
                f"[{100 * d['interval'][0]:+.1f}, {100 * d['interval'][1]:+.1f}] | {LAST_TURN[last]} | "
                f"{'yes' if d['mean'] >= 0.05 and d['interval'][0] > 0 else 'no'} |"
            )
    t = cells[f"misleading|{DEFAULT}|heldout"]["trust"]
    lines.append(
        f'| ROC AUC of the follow decision for "S[t] right" >= 0.70, misleading | '
        f"{num(t['auc_follow_right'])} (of P(follow): {num(t['auc_p_follow_right'])}; of the heard tau_h "
        f"itself: {num(t['auc_tau_h_right'])}) | {LAST_TURN['auc']} | "
        f"{'yes' if t['auc_follow_right'] >= 0.7 else 'no'} |"
    )
    lines.append(
        f"| follows < half of the guidance heard below tau_h 0.3, misleading | "
        f"{pct(t['follow_rate_low_tau_h'])}% | {LAST_TURN['low']} | "
        f"{'yes' if t['follow_rate_low_tau_h'] < 0.5 else 'no'} |"
    )
    oracle = [cells[f"{p}|gated:oracle|heldout"] for p in PROFILES]
    asking = [cells[f"{p}|gated:asking-oracle|heldout"] for p in PROFILES]
    lines.append(
        "| oracle 100% (or the documented cap) | "
        + ", ".join(f"{p} {pct(c['success_rate'])}%" for p, c in zip(PROFILES, oracle, strict=True))
        + f" | {LAST_TURN['oracle']} | see the note |"
    )
    lines.append(
        "| asking oracle: the ceiling on return | "
        + ", ".join(
            f"{p} {num(a['reward'])} vs oracle {num(o['reward'])}"
            for p, a, o in zip(PROFILES, asking, oracle, strict=True)
        )
        + " | oracle only | yes |"
    )
    seconds = data["train_seconds"]
    lines.append(
        f"| one training run (150k steps) < 2 min on one core | {statistics.fmean(seconds):.0f} s mean, "
        f"{min(seconds):.0f}-{max(seconds):.0f} s, 2 runs in parallel on a shared machine | 93 s | "
        "see the note |"
    )
    return lines


def ladder(data: dict, commands: list[str]) -> list[str]:
    cells, episodes = data["cells"], data["args"]["episodes"]
    lines = [
        f"| variant | seeds | success % [95%] | reward | {TRUST_HEADER} | command |",
        "|---|---|---|---|" + "---|" * 7 + "---|",
    ]
    from lang2sym.sim.grid import VARIANTS

    for variant in (*LADDER, NO_TAU_H):
        key = f"misleading|{variant}|heldout"
        if key not in cells:
            continue
        c = cells[key]
        commands.append(command(c, "misleading", variant, "heldout", episodes))
        lines.append(
            f"| {variant}: {VARIANTS[variant].about} | {len(c['policies'])} | {pct(c['success_rate'])} "
            f"{interval(c['success_interval'])} | {num(c['reward'])} | {trust_cells(c['trust'])} | "
            f"({len(commands)}) |"
        )
    return lines


def ablation_rows(data: dict, commands: list[str]) -> list[str]:
    lines = [
        "| policy | evaluated | success % [95%] | drop from normal [95%] | " + TRUST_HEADER + " |",
        "|---|---|---|---|" + "---|" * 7,
    ]
    for variant, report in data["ablation"].items():
        runs = " ".join(f"{RUNS}/misleading-{variant}-s{s}" for s in data["args"]["seeds"])
        seeds = data["args"]["seeds"][: data["args"]["few_seeds"]]
        retrained = " ".join(f"--retrained {RUNS}/misleading-{NO_TAU_H}-s{s}" for s in seeds)
        commands.append(
            f"lang2sym sim ablate {runs} --episodes {data['args']['episodes']} {retrained} --json"
        )
        for name, entry in report.items():
            drop = entry.get("drop")
            shown = "-" if drop is None else f"{100 * drop['mean']:+.1f} {interval(drop['interval'])}"
            lines.append(
                f"| {variant} ({len(commands)}) | {name} | {pct(entry['success_rate'])} "
                f"{interval(entry['success_interval'])} | {shown} | {trust_cells(entry['trust'])} |"
            )
    return lines


def write_results(data: dict, docs: Path) -> None:
    path = docs / "results.md"
    kept = ""
    if path.is_file():
        old = path.read_text(encoding="utf-8")
        if KEEP_START in old and KEEP_END in old:
            kept = old[old.index(KEEP_START) : old.index(KEEP_END) + len(KEEP_END)]
    kept = kept or f"{KEEP_START}\n(Discussion: written by hand after a run; kept on reruns.)\n{KEEP_END}"
    a = data["args"]
    commands: list[str] = []
    header = f"| profile | policy | success % [95%] | extra gateways | interactions | reward | {TRUST_HEADER} | command |"  # noqa: E501
    rule = "|---|---|---|---|---|---|" + "---|" * 7 + "---|"
    lines = [
        "# TrustNav results (held-out scenarios)",
        "",
        f"Generated by `python benchmarks/sim_results.py --timesteps {a['timesteps']} --seeds "
        f"{' '.join(map(str, a['seeds']))} --few-seeds {a['few_seeds']} --ladder {' '.join(a['ladder'])} "
        "--ladder-seeds "
        f"{a['ladder_seeds']} --episodes {a['episodes']} --jobs {a['jobs']}"
        f" --reuse` (Dask LocalCluster, {a['jobs']} workers; the last invocation, which evaluated, took "
        f"{data['grid_seconds'] / 60:.0f} min on this shared "
        "2-core machine). Protocol: every policy is trained on the *train* scenarios and evaluated on the "
        "*held-out* ones (one (floor plan, {start, target}) pair in 5, never trained on; episodes = env seeds "  # noqa: E501
        f"0..{a['episodes'] - 1}, the same for every policy); learned figures pool the training seeds of the "
        f"row ({len(a['seeds'])} for misleading's default, {a['few_seeds']} for office, mall and the run without "  # noqa: E501
        "tau_h: the machine's CPU allowed no more), intervals are 95%: bootstrap over seeds and episodes "
        "(learned), Wilson (baselines, policy seed 0), paired bootstrap (differences). Numbers in parentheses "  # noqa: E501
        "point to the command that reproduces the row (below). "
        "See [sim.md](sim.md) for the model.",
        "",
        kept,
        "",
        "## Targets",
        "",
        *targets(data),
        "",
        "## Every profile, held-out scenarios",
        "",
        header,
        rule,
    ]
    for profile in PROFILES:
        lines += policy_rows(data, profile, "heldout", commands)
    lines += [
        "",
        "## Held-out floor plans (never trained on by any profile: "
        + ", ".join(f"{p} on {data['cells'][f'{p}|{DEFAULT}|plan']['env']['floorplan']}" for p in PROFILES)
        + ")",
        "",
        header,
        rule,
    ]
    for profile in PROFILES:
        lines += policy_rows(data, profile, "plan", commands)
    lines += [
        "",
        "## Making trust learnable, step by step (misleading, held-out scenarios)",
        "",
        *ladder(data, commands),
    ]
    lines += [
        "",
        "## Does the policy use tau_h? (misleading, held-out scenarios)",
        "",
        *ablation_rows(data, commands),
    ]
    lines += ["", "## Fixed thresholds on the tuning episodes (train scenarios)", ""]
    for key, rates in data["tuning"].items():
        lines.append(
            f"- {key.replace('|', ', mode ')}: " + ", ".join(f"{t} {100 * r:.1f}" for t, r in rates.items())
        )
    lines += ["", "## Commands", ""] + [f"{k}. `{c}`" for k, c in enumerate(commands, 1)] + [""]
    from lang2sym.sim.runs import write_bytes

    write_bytes(path, "\n".join(lines).encode("utf-8"))
