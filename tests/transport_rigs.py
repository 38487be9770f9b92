"""Test support: rigs the transport tests run against, each a context manager yielding a RigConfig.

`RIGS` maps a name to a factory; tests/test_transport_rigs.py parametrises one test class over
it. Each yields a rig whose transports talk to an emulated MCU running `controller` with its
task timer in wall time: the serial shim (pty, TCP), the example Modbus TCP DAQ rig (a pymodbus
server on 127.0.0.1 for the analog signals, the shim for the encoder and PA12, one board behind
both, in a child process) and the example CAN rig (python-can's `virtual` bus, which only works
within one process, so its stand-in runs in threads here).
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import shutil
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path
from typing import Callable, ContextManager, Iterator

from hilbench.assemble import DEFAULT_CONTROLLER
from hilbench.rig import RigConfig, load_rig

ROOT = Path(__file__).resolve().parents[1]
SHIM_RIG = ROOT / "configs" / "rigs" / "serial_shim.toml"
MODBUS_RIG = ROOT / "configs" / "rigs" / "modbus_tcp_daq.toml"
CAN_RIG = ROOT / "configs" / "rigs" / "can_node.toml"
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
    """`python -m hilbench.twins.shim` as a child process; yields (process, its ready line)."""
    args = [sys.executable, "-m", "hilbench.twins.shim", *where, "--controller", controller]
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


def with_ports(rig: RigConfig, ports: dict[str, str]) -> RigConfig:
    """The rig with transport NAME's port set to ports[NAME]."""
    transports = dict(rig.transports)
    for name, port in ports.items():
        spec = transports[name]
        transports[name] = dataclasses.replace(spec, options=dataclasses.replace(spec.options, port=port))
    return dataclasses.replace(rig, transports=transports)


def on_virtual_bus(rig: RigConfig, name: str = "node") -> RigConfig:
    """The rig with its CAN transport on a python-can virtual channel of its own (tests run in one process)."""
    spec = rig.transports[name]
    options = dataclasses.replace(spec.options, interface="virtual", channel=f"hilbench-{uuid.uuid4().hex[:12]}")
    return dataclasses.replace(rig, transports={**rig.transports, name: dataclasses.replace(spec, options=options)})


@contextlib.contextmanager
def rig_standin_process(path: Path, controller: str = CONTROLLER) -> Iterator[RigConfig]:
    """`python -m hilbench.twins.rig` for the rig at `path`; yields the rig pointed at it."""
    proc = subprocess.Popen([sys.executable, "-m", "hilbench.twins.rig", "--rig", str(path), "--controller",
                             controller], stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.PIPE,
                            text=True, cwd=ROOT)
    try:
        line = proc.stdout.readline().split()
        if not line or line[0] != "READY":
            raise RuntimeError(f"the rig stand-in did not start: {proc.stderr.read()}")
        yield with_ports(load_rig(path), dict(item.split("=", 1) for item in line[1:]))
    finally:
        _stop(proc)


@contextlib.contextmanager
def modbus_daq_over_tcp(**kw) -> Iterator[RigConfig]:
    with rig_standin_process(MODBUS_RIG, **kw) as rig:
        yield rig


@contextlib.contextmanager
def can_node_on_virtual_bus(controller: str = CONTROLLER) -> Iterator[RigConfig]:
    from hilbench.config import load_config
    from hilbench.twins.rig import RigStandIn

    with RigStandIn(on_virtual_bus(load_rig(CAN_RIG)), load_config(), controller) as stand_in:
        yield stand_in.rig


RIGS: dict[str, Callable[..., ContextManager[RigConfig]]] = {
    "serial_shim-pty": shim_over_pty,
    "serial_shim-tcp": shim_over_tcp,
    "modbus_tcp_daq+shim": modbus_daq_over_tcp,
    "can_node-virtual+shim": can_node_on_virtual_bus,
}
# Rigs none of whose ticking transports carries the board's task telemetry (the CAN node does not).
WITHOUT_TELEMETRY = {"can_node-virtual+shim"}
