"""A picture of an analysed recording: waveform and level, the heard words, the pauses, and the symbols.

Each symbol is drawn under the words it came from, coloured by its confidence; an arrow runs from each
pause to the symbols it made hesitant, so the picture answers "why is this symbol at 0.5?".
"""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import numpy as np

from lang2sym.io.atomic import save_figure

from .pauses import HOP_S, WINDOW_S, energy
from .reading import RATE

_PAUSE_COLOURS = {"silent": "#4c72b0", "filled": "#dd8452"}


def symbol_times(guidance) -> list[tuple[float, float]]:
    """Each symbol's stretch of time: its phrase's words, shared out evenly among the phrase's symbols."""
    words = guidance.audio.words
    phrases: dict[tuple[int, int], list[int]] = defaultdict(list)
    for i, s in enumerate(guidance.symbols):
        phrases[(s.start, s.end)].append(i)
    times: list[tuple[float, float]] = [(0.0, 0.0)] * len(guidance.symbols)
    for (start, end), indices in phrases.items():
        inside = [w for w in words if w.span and w.span[0] < end and w.span[1] > start]
        t0, t1 = (inside[0].start, inside[-1].end) if inside else (0.0, guidance.audio.duration_s)
        step = (t1 - t0) / len(indices)
        for k, i in enumerate(indices):
            times[i] = (t0 + k * step, t0 + (k + 1) * step)
    return times


def plot_guidance(guidance, samples: np.ndarray, path: str | Path) -> None:
    """Draw ``guidance`` (from :func:`lang2sym.analyze_audio`) over its 16 kHz ``samples`` into ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    audio = guidance.audio
    fig, (wave, track) = plt.subplots(
        2, 1, figsize=(12, 5.2), sharex=True, gridspec_kw={"height_ratios": [3, 1.4]}, layout="constrained"
    )
    t = np.arange(len(samples)) / RATE
    wave.plot(t, samples, color="#b0b0b0", linewidth=0.4)
    level = energy(samples)
    frames = np.arange(len(level.db)) * HOP_S + WINDOW_S / 2
    db = wave.twinx()
    db.plot(frames, level.db, color="#444444", linewidth=0.8, label="level (dB)")
    db.axhline(level.threshold, color="#444444", linestyle=":", linewidth=0.8)
    db.set_ylabel("level, dB (dotted: quiet threshold)")
    peak = float(np.max(np.abs(samples))) or 1.0
    wave.set_ylim(-1.25 * peak, 1.6 * peak)
    for k, word in enumerate(audio.words):
        wave.text(word.start, peak * (1.12 + 0.22 * (k % 2)), word.word, fontsize=8, va="bottom")
        wave.axvline(word.start, color="#dddddd", linewidth=0.5)
    for p in audio.pauses:
        colour = _PAUSE_COLOURS[p.kind]
        wave.axvspan(p.start, p.end, color=colour, alpha=0.25)
        wave.text(
            (p.start + p.end) / 2,
            -1.15 * peak,
            f"{p.kind} pause\n{p.duration:.2f} s",
            ha="center",
            fontsize=8,
            color=colour,
            va="bottom",
        )
    wave.set_ylabel("waveform")
    wave.set_title(
        f"heard: {guidance.text}\ntau_h = {'none' if guidance.tau_h is None else f'{guidance.tau_h:.3f}'}",
        fontsize=9,
        loc="left",
    )

    cmap = plt.get_cmap("RdYlGn")
    times = symbol_times(guidance)
    for s, (t0, t1) in zip(guidance.symbols, times, strict=True):
        track.add_patch(
            plt.Rectangle((t0 + 0.01, 0.1), max(t1 - t0 - 0.02, 0.02), 0.5, color=cmap(s.confidence))
        )
        track.text(
            (t0 + t1) / 2, 0.35, f"{s.direction}\n{s.confidence:.2f}", ha="center", va="center", fontsize=9
        )
    for cue in guidance.cues:
        if cue.start_s is None:
            continue
        mid = (cue.start_s + cue.end_s) / 2
        for i in cue.symbols:
            track.annotate(
                "",
                xy=((times[i][0] + times[i][1]) / 2, 0.62),
                xytext=(mid, 0.98),
                arrowprops={"arrowstyle": "->", "color": _PAUSE_COLOURS[_kind(cue.rule)]},
            )
        track.text(
            mid,
            1.0,
            f"hesitation ({cue.rule})",
            ha="center",
            va="bottom",
            fontsize=7,
            color=_PAUSE_COLOURS[_kind(cue.rule)],
        )
    track.set_ylim(0, 1.3)
    track.set_yticks([])
    track.set_ylabel("symbols\n(confidence)")
    track.set_xlabel("time (s)")
    track.set_xlim(0, audio.duration_s)
    save_figure(fig, path, dpi=110)
    plt.close(fig)


def _kind(rule: str) -> str:
    return "filled" if rule == "audio.filled" else "silent"
