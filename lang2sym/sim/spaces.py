"""Action and observation encoding of TrustNav: the moves, tau_r levels and the flat observation layout."""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum
from functools import cached_property
from typing import Literal

import numpy as np


class Move(IntEnum):
    """The robot's choices at an event: turn left, turn right, go straight, turn back, interact (ask)."""

    L = 0
    R = 1
    U = 2
    D = 3
    I = 4  # noqa: E741 - the paper's name for "interact"


TAU_LEVELS = 10  # tau_r in 0.0, 0.1, ..., 0.9 (spec section 4)
N_ACTIONS = len(Move) * TAU_LEVELS
#: The move that executes each symbol (U* is straight on, repeated by the env while the corridor goes on).
SYMBOL_MOVE = {"L": Move.L, "R": Move.R, "U": Move.U, "D": Move.D, "U*": Move.U}
#: Symbol order of the one-hot slots and of the scalar codes (code = index + 1; 0 is "no symbol").
SYMBOL_ORDER = ("L", "R", "U", "D", "U*")
SYMBOL_INDEX = {s: i for i, s in enumerate(SYMBOL_ORDER)}
#: tau_h of a slot that holds no symbol (no guidance yet, or fewer than l_max symbols left).
TAU_FILL = -1.0
#: Memory values (ObsLayout.memory): progress over the last event, since the guidance, last outcome.
MEMORY_SIZE = 3
#: The branch bits (L, R, U, D) in a corridor: carry on or turn back.
CORRIDOR_BRANCHES = (0, 0, 1, 1)


def decode_action(action: int) -> tuple[Move, float]:
    """``action`` (0..49) -> (move, tau_r): action = move * 10 + tau level, tau_r = level / 10."""
    action = int(action)
    if not 0 <= action < N_ACTIONS:
        raise ValueError(f"action must be in 0..{N_ACTIONS - 1}, got {action}")
    move, level = divmod(action, TAU_LEVELS)
    return Move(move), level / TAU_LEVELS


#: The largest tau_r that rounds to a level (0.9); encode_action refuses anything outside [0, this].
TAU_R_MAX = (TAU_LEVELS - 0.5) / TAU_LEVELS


def encode_action(move: Move | int | str, tau_r: float = 0.0) -> int:
    """The action for ``move`` (a Move, its value or its name: L R U D I) at ``tau_r``, rounded to the
    nearest level 0.0..0.9. A tau_r outside [0, 0.95) or an unknown move is a ValueError."""
    if isinstance(move, str):
        if move not in Move.__members__:
            raise ValueError(f"move must be one of {', '.join(Move.__members__)}, got {move!r}")
        move = Move[move]
    elif not 0 <= int(move) < len(Move):
        raise ValueError(f"move must be in 0..{len(Move) - 1} ({', '.join(Move.__members__)}), got {move!r}")
    tau_r = float(tau_r)
    if not 0.0 <= tau_r < TAU_R_MAX:  # NaN fails too
        raise ValueError(f"tau_r must lie in [0, 0.9] (levels 0.0..0.9), got {tau_r!r}")
    return int(move) * TAU_LEVELS + round(tau_r * TAU_LEVELS)


@dataclass(frozen=True)
class ObsLayout:
    """Where each part of the flat observation sits. All values lie in [-1, 1]; see TrustNavEnv."""

    l_max: int = 5
    encoding: Literal["onehot", "scalar"] = "onehot"
    branches: bool = True
    memory: bool = False  # 3 more values after D_t: how earlier guidance turned out (TrustNavEnv)

    def __post_init__(self) -> None:
        if self.encoding not in ("onehot", "scalar"):
            raise ValueError(f"encoding must be 'onehot' or 'scalar', got {self.encoding!r}")
        if self.l_max < 1:
            raise ValueError(f"l_max must be >= 1, got {self.l_max}")

    @cached_property
    def symbol_width(self) -> int:
        return len(SYMBOL_ORDER) if self.encoding == "onehot" else 1

    @cached_property
    def branch_start(self) -> int:
        return self.l_max * self.symbol_width

    @cached_property
    def tau_start(self) -> int:
        return self.branch_start + (4 if self.branches else 0)

    @cached_property
    def scalar_start(self) -> int:
        """N_I, N_G, D_h, D_t, in this order."""
        return self.tau_start + self.l_max

    @cached_property
    def size(self) -> int:
        return self.scalar_start + 4 + (MEMORY_SIZE if self.memory else 0)

    def encode(
        self, symbols, tau, branches, n_i: float, n_g: float, d_h: float, d_t: float, memory=()
    ) -> np.ndarray:
        """The observation: the first l_max of the remaining ``symbols`` with their ``tau`` (the rest
        TAU_FILL), the ``branches`` bits (L, R, U, D), then N_I, N_G, D_h, D_t (already scaled; clipped to 1)
        and, with ``memory``, its MEMORY_SIZE values (clipped to [-1, 1]).
        """
        tau0, s0 = self.tau_start, self.scalar_start
        obs = np.zeros(self.size, dtype=np.float32)
        symbols = symbols[: self.l_max]
        onehot = self.encoding == "onehot"
        for k, symbol in enumerate(symbols):
            if onehot:
                obs[k * 5 + SYMBOL_INDEX[symbol]] = 1.0
            else:
                obs[k] = (SYMBOL_INDEX[symbol] + 1) / len(SYMBOL_ORDER)
            obs[tau0 + k] = tau[k]
        obs[tau0 + len(symbols) : s0] = TAU_FILL
        if self.branches:
            obs[self.branch_start : tau0] = branches
        obs[s0 : s0 + 4] = (min(1.0, n_i), min(1.0, n_g), min(1.0, d_h), min(1.0, d_t))
        if self.memory:
            obs[s0 + 4 :] = np.clip(memory, -1.0, 1.0)
        return obs

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        low = np.zeros(self.size, dtype=np.float32)
        low[self.tau_start : self.scalar_start] = TAU_FILL
        low[self.scalar_start + 4 :] = -1.0
        return low, np.ones(self.size, dtype=np.float32)

    def decode(self, obs) -> dict:
        """A readable view of one observation: symbols, tau_h (None where empty), branches, N_I... ."""
        obs = np.asarray(obs, dtype=float)
        symbols: list[str] = []
        for k in range(self.l_max):
            if self.encoding == "onehot":
                part = obs[k * 5 : k * 5 + 5]
                if part.max() < 0.5:
                    break
                symbols.append(SYMBOL_ORDER[int(part.argmax())])
            else:
                code = round(obs[k] * len(SYMBOL_ORDER))
                if code == 0:
                    break
                symbols.append(SYMBOL_ORDER[code - 1])
        tau = obs[self.tau_start : self.scalar_start]
        n_i, n_g, d_h, d_t = obs[self.scalar_start : self.scalar_start + 4]
        out = {
            "symbols": symbols,
            "tau_h": [float(v) for v in tau[: len(symbols)]],
            "n_i": float(n_i),
            "n_g": float(n_g),
            "d_h": float(d_h),
            "d_t": float(d_t),
        }
        if self.memory:
            out["memory"] = [float(v) for v in obs[self.scalar_start + 4 :]]
        if self.branches:
            bits = obs[self.branch_start : self.tau_start]
            out["branches"] = [m.name for m, b in zip(Move, bits, strict=False) if b > 0.5]
        return out
