"""Loop layer: clocks, and the bench loop that ties plant, sensors, transport and recorders."""

from hilbench.loop.bench import Bench, RunOutcome
from hilbench.loop.clock import Clock, VirtualClock

__all__ = ["Bench", "Clock", "RunOutcome", "VirtualClock"]
