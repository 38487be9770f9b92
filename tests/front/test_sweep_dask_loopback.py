"""`hilbench sweep --engine dask` on the documented loopback recipe binds nothing beyond 127.0.0.1.

The test starts the scheduler and a worker exactly as docs/incoming/harden-surfaces.md says
(`dask scheduler --host 127.0.0.1 --dashboard-address 127.0.0.1:...` and `dask worker tcp://... --host
127.0.0.1 --dashboard-address 127.0.0.1:0`), runs a campaign on them, and reads every listening
socket of every process involved (the scheduler, the nanny, the worker, hilbench itself) with
psutil: each must be on 127.0.0.1. Dask's comms are unauthenticated, so a port on 0.0.0.0 would
let anyone on the network run code on the lab machine."""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("distributed")
psutil = pytest.importorskip("psutil")

LOOPBACK = "127.0.0.1"
CAMPAIGN = """
name = "loopback"
seed = 3
samples = 3
set = ["scenario.duration=2"]
[grid]
"scenario.theta0" = [0.0, 0.1]
"""


def listening(pid: int) -> list[tuple[int, str, str, int]]:
    """(pid, process name, ip, port) of every TCP socket listening in the process `pid` and its
    descendants."""
    try:
        root = psutil.Process(pid)
        procs = [root, *root.children(recursive=True)]
    except psutil.NoSuchProcess:
        return []
    found = []
    for proc in procs:
        try:
            for conn in proc.net_connections(kind="inet"):
                if conn.status == psutil.CONN_LISTEN:
                    found.append((proc.pid, proc.name(), conn.laddr.ip, conn.laddr.port))
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            continue
    return found


def beyond_loopback(sockets: list[tuple[int, str, str, int]]) -> list[tuple[int, str, str, int]]:
    return [s for s in sockets if s[2] != LOOPBACK]


def test_the_socket_inspection_sees_a_socket_that_is_not_on_127_0_0_1() -> None:
    """The check below can fail: a socket on another address (127.0.0.2, still local) is named."""
    with socket.socket() as other:
        other.bind(("127.0.0.2", 0))
        other.listen()
        port = other.getsockname()[1]
        with socket.socket() as own:
            own.bind((LOOPBACK, 0))
            own.listen()
            own_port = own.getsockname()[1]
            found = listening(os.getpid())
    assert any(s[3] == own_port and s[2] == LOOPBACK for s in found)
    assert [s[2:] for s in beyond_loopback(found) if s[3] == port] == [("127.0.0.2", port)]


def _dask(*args: str, cwd: Path) -> subprocess.Popen[bytes]:
    return subprocess.Popen([sys.executable, "-m", "dask", *args], cwd=cwd, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)


def _stop(proc: subprocess.Popen[bytes]) -> None:
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(60)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, 9)
            proc.wait()


@pytest.mark.slow
def test_dask_recipe_and_hilbench_sweep_bind_nothing_beyond_loopback(tmp_path: Path) -> None:
    scheduler_file = tmp_path / "scheduler.json"
    scheduler = _dask("scheduler", "--host", LOOPBACK, "--port", "0", "--dashboard-address", f"{LOOPBACK}:0",
                      "--scheduler-file", str(scheduler_file), cwd=tmp_path)
    worker = None
    try:
        give_up = time.monotonic() + 180
        while not scheduler_file.exists() or not scheduler_file.read_text().strip():
            assert scheduler.poll() is None and time.monotonic() < give_up, "the scheduler did not start"
            time.sleep(0.2)
        address = json.loads(scheduler_file.read_text())["address"]
        assert address.startswith(f"tcp://{LOOPBACK}:")
        worker = _dask("worker", address, "--host", LOOPBACK, "--dashboard-address", f"{LOOPBACK}:0",
                       "--nthreads", "1", cwd=tmp_path)
        waited = subprocess.run([sys.executable, "-c", "import sys; from distributed import Client\n"
                                 "with Client(sys.argv[1], timeout=120) as c: c.wait_for_workers(1, timeout=180)",
                                 address], capture_output=True, text=True, timeout=300)
        assert waited.returncode == 0, waited.stderr[-2000:]

        campaign = tmp_path / "loopback.toml"
        campaign.write_text(CAMPAIGN, encoding="utf-8")
        sweep = subprocess.Popen([sys.executable, "-m", "hilbench", "sweep", str(campaign), "--engine", "dask",
                                  "--scheduler", address, "--out", str(tmp_path / "out"), "--no-progress"],
                                 cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        seen_in_sweep: list[tuple[int, str, str, int]] = []
        while sweep.poll() is None:   # hilbench's own process, sampled while it runs
            seen_in_sweep += listening(sweep.pid)
            time.sleep(0.1)
        output = sweep.communicate()[0]
        assert sweep.returncode == 0, output
        import pyarrow.parquet as pq

        assert pq.read_table(tmp_path / "out" / "runs.parquet").num_rows == 6, output   # 2 grid points x 3 samples

        sockets = {"scheduler": listening(scheduler.pid), "worker": listening(worker.pid),
                   "hilbench sweep": seen_in_sweep}
        # The recipe's processes do listen (comms, nanny, dashboards): the check saw them.
        assert len({s[3] for s in sockets["scheduler"]}) >= 2, sockets
        assert len({s[3] for s in sockets["worker"]}) >= 2, sockets
        exposed = {who: beyond_loopback(found) for who, found in sockets.items() if beyond_loopback(found)}
        assert not exposed, f"listening beyond {LOOPBACK}: {exposed}"
    finally:
        if worker is not None:
            _stop(worker)
        _stop(scheduler)
