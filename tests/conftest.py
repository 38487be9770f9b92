"""Shared pytest fixtures. Every test must leave no thread, child process or open descriptor
(socket, pty, serial port) behind: `no_leaks` checks it after each test and fails the test."""

from __future__ import annotations

import functools
import os
import signal
import subprocess
import tempfile
import threading
import time

import pytest
from hypothesis import settings
from tests.support.processes import children_of

from hilbench.config import BenchConfig, load_config
from hilbench.control import Design, design_from_config


# A shell starts a background job (`make test &`, nohup, a CI runner's job) with SIGINT ignored, and
# an ignored signal stays ignored through every exec: the twins and runs the tests Ctrl-C would
# then never see it. The suite runs as if typed at a terminal: Ctrl-C is Python's KeyboardInterrupt
# here, and so SIG_DFL in every child (a caught signal is reset at exec).
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)

# CI runs the property tests on a fixed set of examples (the same every run), so its verdict
# does not depend on the draw; developers' runs keep drawing new ones.
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")


@functools.lru_cache(maxsize=None)
def _config(overrides: tuple[str, ...]) -> BenchConfig:
    return load_config(None, overrides)


@functools.lru_cache(maxsize=None)
def _design(overrides: tuple[str, ...]) -> Design:
    return design_from_config(_config(overrides))


@pytest.fixture(scope="module")
def config(request) -> BenchConfig:
    """The packaged default bench with the test module's BENCH_OVERRIDES (`--set` items), if any:
    the real-time rig tests set transport_rigs.REALTIME_RUN. Each distinct config is made once."""
    return _config(tuple(getattr(request.module, "BENCH_OVERRIDES", ())))


@pytest.fixture(scope="module")
def design(request) -> Design:
    return _design(tuple(getattr(request.module, "BENCH_OVERRIDES", ())))


def _children() -> set[int]:
    return children_of(os.getpid())


def _fds() -> dict[int, str]:
    out = {}
    for fd in os.listdir("/proc/self/fd"):
        try:
            out[int(fd)] = os.readlink(f"/proc/self/fd/{fd}")
        except OSError:
            pass
    return out


@pytest.fixture(scope="session", autouse=True)
def rerun_imported_and_runs_elsewhere(tmp_path_factory):
    """`import rerun` opens process-wide descriptors (its runtime's epoll, eventfd, a socket pair)
    that live until exit: import it before the first leak baseline, so they are not blamed on the
    first test that records. Runs that record by default write into a temporary runs dir, not
    into the checkout."""
    import rerun  # noqa: F401

    previous = os.environ.get("HILBENCH_RUNS_DIR")
    os.environ["HILBENCH_RUNS_DIR"] = str(tmp_path_factory.mktemp("runs"))
    yield
    if previous is None:
        os.environ.pop("HILBENCH_RUNS_DIR", None)
    else:
        os.environ["HILBENCH_RUNS_DIR"] = previous


@pytest.fixture(autouse=True)
def no_leaks():
    threads, children, fds = set(threading.enumerate()), _children(), _fds()
    yield
    give_up = time.monotonic() + 2.0
    while True:   # a closed thread or process may need a moment to go
        extra_threads = [t for t in threading.enumerate() if t not in threads and t.is_alive()]
        extra_children = _children() - children
        now = _fds()
        extra_fds = {fd: target for fd, target in now.items() if fds.get(fd) != target
                     and (target.startswith(("socket:", "/dev/pts", "/dev/tty", "anon_inode:", "pipe:")))}
        if not (extra_threads or extra_children or extra_fds) or time.monotonic() > give_up:
            break
        time.sleep(0.05)
    assert not extra_threads, f"test leaked threads: {extra_threads}"
    assert not extra_children, f"test leaked child processes: {sorted(extra_children)}"
    assert not extra_fds, f"test leaked descriptors: {extra_fds}"


@pytest.fixture
def own_temp_dir(tmp_path_factory, monkeypatch):
    """This test's temporary folders go to a folder of its own (for this process and its
    children), so the leftovers checked are this test's, not another run's on the machine."""
    folder = tmp_path_factory.mktemp("tmpdir")
    monkeypatch.setattr(tempfile, "tempdir", str(folder))
    monkeypatch.setenv("TMPDIR", str(folder))


@pytest.fixture
def readonly_dir(tmp_path):
    """A folder not even root can write to: a read-only tmpfs (skipped where mounting is not allowed)."""
    folder = tmp_path / "ro"
    folder.mkdir()
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", "ro,size=64k", "tmpfs", str(folder)],
                          capture_output=True, text=True)
    if done.returncode != 0:
        pytest.skip(f"cannot mount a read-only tmpfs here ({done.stderr.strip()})")
    try:
        yield folder
    finally:
        subprocess.run(["umount", str(folder)], check=True)
