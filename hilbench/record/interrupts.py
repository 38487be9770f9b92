"""Record layer: what a Ctrl-C or SIGTERM does to a run, and the sections it must not cut.

While the loop runs, both signals raise `Interrupted` (a KeyboardInterrupt that knows which
signal it was), except inside `uninterrupted` sections (a block half delivered to the
recorders, a file half closed), where the signal is held and raised when the section ends.
Once the run is ending (`run_ending`: the stop phase, the verdict, closing the recorders,
printing the verdict), a signal is only noted: the run finishes its shutdown, its verdict is
still printed and its exit code stands. `noted_signal` says which signal came then.
"""

from __future__ import annotations

import signal
from contextlib import contextmanager
from typing import Iterator


class Interrupted(KeyboardInterrupt):
    """Ctrl-C (SIGINT) or SIGTERM during a run."""

    def __init__(self, signum: int = signal.SIGINT) -> None:
        super().__init__(signal_name(signum))
        self.signum = signum


def signal_name(signum: int) -> str:
    try:
        return signal.Signals(signum).name
    except ValueError:
        return f"signal {signum}"


def interrupt_reason(exc: BaseException) -> str:
    """Why an interrupt ended the run, naming the signal: SIGTERM is not a Ctrl-C."""
    signum = getattr(exc, "signum", signal.SIGINT)
    return "interrupted (Ctrl-C)" if signum == signal.SIGINT else f"terminated ({signal_name(signum)})"


class _State:
    depth = 0                      # nested `uninterrupted` sections
    pending: int | None = None     # a signal held inside one
    scopes = 0                     # nested `run_scope`s
    ending = False                 # the run is ending: signals are noted, not raised
    noted: int | None = None       # the first signal that came while it was ending


@contextmanager
def uninterrupted() -> Iterator[None]:
    """A section a Ctrl-C or SIGTERM must not cut. With `interrupt_handler` installed, a signal
    arriving inside is raised as `Interrupted` when the outermost section ends (unless the run is
    ending by then); without it, this changes nothing."""
    _State.depth += 1
    try:
        yield
    finally:
        _State.depth -= 1
        if _State.depth == 0 and _State.pending is not None:
            signum, _State.pending = _State.pending, None
            if not _State.ending:
                raise Interrupted(signum)


@contextmanager
def run_scope() -> Iterator[None]:
    """One run, from its start to its last output. Once `run_ending` was called inside it, signals
    stay noted (not raised) until the outermost scope ends; then the next run starts afresh."""
    _State.scopes += 1
    try:
        yield
    finally:
        _State.scopes -= 1
        if _State.scopes == 0:
            _State.ending, _State.noted = False, None


def run_ending() -> None:
    """The loop is over: from now until the run scope ends a signal is noted, not raised."""
    _State.ending = True


def noted_signal() -> int | None:
    """The signal that came while the run was ending, if one did."""
    return _State.noted


def interrupt_handler(signum: int, frame: object) -> None:
    """SIGINT/SIGTERM handler: `Interrupted` now, at the end of an `uninterrupted` section, or (the
    run ending) not at all but noted."""
    if _State.ending:
        if _State.noted is None:
            _State.noted = signum
        return
    if _State.depth:
        _State.pending = signum
        return
    raise Interrupted(signum)
