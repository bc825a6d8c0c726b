"""Training-time logging as a stable-baselines3 ``BaseCallback`` (no logging code in the training loop)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from stable_baselines3.common.callbacks import BaseCallback

from lang2sym.sim.runs import append_log


def log_row(timesteps: int, episode: int, summary: dict[str, Any]) -> dict[str, Any]:
    """One training-log row from an episode summary (``TrustNavEnv.summary``)."""
    return {
        "timesteps": timesteps,
        "episode": episode,
        "reward": round(summary["reward"], 4),
        "success": int(summary["success"]),
        "n_g": summary["n_g"],
        "n_gmin": summary["n_gmin"],
        "interactions": summary["interactions"],
        "mean_tau_r": None if summary["mean_tau_r"] is None else round(summary["mean_tau_r"], 4),
        "mean_tau_h": None if summary["mean_tau_h"] is None else round(summary["mean_tau_h"], 4),
    }


class TrustLogCallback(BaseCallback):
    """Logs every finished episode's reward, success and mean tau_r / tau_h (over its guided decisions).

    Rows go to ``self.rows`` and, at the end of each rollout and of training, are appended to the CSV
    ``log_path`` (inside the run's temporary folder: see :func:`lang2sym.sim.runs.new_run`); rollout means
    go to the SB3 logger as ``trust/*``.
    """

    def __init__(self, log_path: str | Path | None = None, verbose: int = 0):
        super().__init__(verbose)
        self.log_path = log_path
        self.rows: list[dict[str, Any]] = []
        self._rollout_start = 0
        self._saved = 0  # rows already in the log file

    def _on_step(self) -> bool:
        for done, info in zip(self.locals["dones"], self.locals["infos"], strict=True):
            if done and "summary" in info:
                self.rows.append(log_row(self.num_timesteps, len(self.rows), info["summary"]))
        return True

    def _on_rollout_end(self) -> None:
        rows = self.rows[self._rollout_start :]
        self._rollout_start = len(self.rows)
        if rows:
            self.logger.record("trust/episode_reward", sum(r["reward"] for r in rows) / len(rows))
            self.logger.record("trust/success_rate", sum(r["success"] for r in rows) / len(rows))
            taus = [r["mean_tau_r"] for r in rows if r["mean_tau_r"] is not None]
            if taus:
                self.logger.record("trust/mean_tau_r", sum(taus) / len(taus))
        self._save()

    def _on_training_end(self) -> None:
        self._save()

    def _save(self) -> None:
        if self.log_path is not None:
            append_log(self.log_path, self.rows[self._saved :])
            self._saved = len(self.rows)
