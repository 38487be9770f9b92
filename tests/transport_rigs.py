"""Test support: rigs the transport tests run against, each a context manager yielding a RigConfig.

`RIGS` maps a name to a factory; tests/test_transport_rigs.py parametrises one test class over
it. The Modbus and CAN transports join by adding their twins here (a pymodbus server on
127.0.0.1, python-can's `virtual` bus) under the same contract: yield a rig whose transport
talks to an emulated MCU running `controller` with its task timer in wall time.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable, ContextManager, Iterator

from hilbench.assemble import DEFAULT_CONTROLLER
from hilbench.rig import RigConfig, load_rig

ROOT = Path(__file__).resolve().parents[1]
SHIM_RIG = ROOT / "configs" / "rigs" / "serial_shim.toml"
CONTROLLER = os.environ.get("HILBENCH_TEST_CONTROLLER", DEFAULT_CONTROLLER)


def _stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    for stream in (proc.stdout, proc.stderr, proc.stdin):
        if stream is not None:
            stream.close()


@contextlib.contextmanager
def socat_pty_pair() -> Iterator[tuple[str, str]]:
    """Two linked ptys from Debian socat: (board end, bench end)."""
    if shutil.which("socat") is None:
        raise RuntimeError("socat is not installed (Debian package socat; .ci/run installs it)")
    with tempfile.TemporaryDirectory(prefix="hilbench-pty-") as tmp:
        board, bench = os.path.join(tmp, "board"), os.path.join(tmp, "bench")
        proc = subprocess.Popen(["socat", f"pty,raw,echo=0,link={board}", f"pty,raw,echo=0,link={bench}"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        try:
            give_up = time.monotonic() + 5
            while not (os.path.exists(board) and os.path.exists(bench)):
                if proc.poll() is not None or time.monotonic() > give_up:
                    raise RuntimeError(f"socat did not create the pty pair: {proc.stderr.read().decode()}")
                time.sleep(0.01)
            yield board, bench
        finally:
            _stop(proc)


@contextlib.contextmanager
def standin_process(where: list[str], controller: str = CONTROLLER, faults: tuple[str, ...] = (),
                    overrides: tuple[str, ...] = ()) -> Iterator[tuple[subprocess.Popen, str]]:
    """`python -m hilbench.io.shim_standin` as a child process; yields (process, its ready line)."""
    args = [sys.executable, "-m", "hilbench.io.shim_standin", *where, "--controller", controller]
    for f in faults:
        args += ["--fault", f]
    for o in overrides:
        args += ["--set", o]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL,
                            text=True, cwd=ROOT)
    try:
        line = proc.stdout.readline().strip()
        if not line:
            raise RuntimeError(f"the stand-in board did not start: {proc.stderr.read()}")
        yield proc, line
    finally:
        _stop(proc)


@contextlib.contextmanager
def shim_over_tcp(**kw) -> Iterator[RigConfig]:
    with standin_process(["--tcp", "127.0.0.1:0"], **kw) as (_, line):
        yield load_rig(SHIM_RIG, port=line.split()[1])


@contextlib.contextmanager
def shim_over_pty(**kw) -> Iterator[RigConfig]:
    with socat_pty_pair() as (board, bench):
        with standin_process(["--device", board], **kw):
            yield load_rig(SHIM_RIG, port=bench)


RIGS: dict[str, Callable[..., ContextManager[RigConfig]]] = {
    "serial_shim-pty": shim_over_pty,
    "serial_shim-tcp": shim_over_tcp,
}
