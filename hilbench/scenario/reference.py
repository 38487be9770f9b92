"""Scenario layer: the cart velocity reference of eq. 18 as piecewise-constant steps."""

from __future__ import annotations

import bisect
from typing import Sequence

import numpy as np

Steps = Sequence[Sequence[float]]


class StepReference:
    """v*(t) = value of the last step whose start time is <= t (0 before the first)."""

    def __init__(self, steps: Steps) -> None:
        self.steps = steps
        self.times = [float(s[0]) for s in steps]
        self.values = [float(s[1]) for s in steps]

    def at(self, t_s: float) -> float:
        i = bisect.bisect_right(self.times, t_s + 1e-9) - 1
        return self.values[i] if i >= 0 else 0.0

    def sample(self, t_s: np.ndarray) -> np.ndarray:
        i = np.searchsorted(np.asarray(self.times), np.asarray(t_s) + 1e-9, side="right") - 1
        values = np.concatenate([[0.0], self.values])
        return values[i + 1]
