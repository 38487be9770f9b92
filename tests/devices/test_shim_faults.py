"""Faults and bad input on the serial shim: each names the port; during a run the bench makes
its outputs safe, releases the trigger, closes the recording and ends non-zero. The stand-in
board misbehaves on purpose (StandInFaults) from a thread in this process."""

from __future__ import annotations

import contextlib
import re

import pytest
from tests.support.transport_rigs import CONTROLLER, REALTIME_RUN, SHIM_RIG, socat_pty_pair

BENCH_OVERRIDES = REALTIME_RUN   # the `config` and `design` fixtures (conftest.py)

from hilbench.front.assemble import run_scenario
from hilbench.front.cli import main
from hilbench.core.errors import TransportError
from hilbench.devices.transports.serial_shim import SerialShimTransport
from hilbench.twins.shim import ShimStandIn, StandInFaults, StandInThread
from hilbench.devices.rig import load_rig


@contextlib.contextmanager
def board(config, design, link="tcp", **faults):
    standin = ShimStandIn(config, CONTROLLER, design, faults=StandInFaults(**faults))
    if link == "tcp":
        with StandInThread.tcp(standin) as thread:
            yield thread
    else:
        with socat_pty_pair() as (board_end, bench_end):
            with StandInThread.device(standin, board_end, bench_end) as thread:
                yield thread


def test_port_that_cannot_be_opened(config, capsys):
    with pytest.raises(TransportError, match="/dev/hilbench-no-such-port: cannot open serial port"):
        SerialShimTransport("/dev/hilbench-no-such-port", config.sensors)
    rc = main(["run", "--rig", str(SHIM_RIG), "--port", "/dev/hilbench-no-such-port", "--duration", "1"])
    assert rc == 2   # found before the run starts: bad input, like a wrong key
    err = capsys.readouterr().err
    assert "/dev/hilbench-no-such-port" in err and "Traceback" not in err


def test_refused_connection_exits_2_before_the_run(capsys):
    import socket

    with socket.create_server(("127.0.0.1", 0)) as s:
        port = s.getsockname()[1]   # bound, then closed: nothing listens there any more
    rc = main(["run", "--rig", str(SHIM_RIG), "--port", f"socket://127.0.0.1:{port}", "--duration", "1", "--no-log"])
    assert rc == 2
    err = capsys.readouterr().err
    assert f"socket://127.0.0.1:{port}: cannot open serial port" in err and "Traceback" not in err


def test_no_hello_answer(config, design):
    with board(config, design, no_hello=True) as b:
        with pytest.raises(TransportError, match=re.escape(b.url) + ".*no answer to the shim hello"):
            SerialShimTransport(b.url, config.sensors, hello_timeout_s=0.3)


def test_loopback_is_not_a_shim(config):
    with pytest.raises(TransportError, match="loop://: no answer to the shim hello"):
        SerialShimTransport("loop://", config.sensors, hello_timeout_s=0.2)


def test_other_protocol_version(config, design):
    with board(config, design, version=(2, 0)) as b:
        with pytest.raises(TransportError, match=re.escape(b.url) + ".*speaks protocol 2.0, hilbench speaks 1.0"):
            SerialShimTransport(b.url, config.sensors)


def _rig_run(config, design, b, **kw):
    rig = load_rig(SHIM_RIG, port=b.url)
    return run_scenario(config, design=design, rig=rig, **kw)


@pytest.mark.parametrize("link", ["tcp", "pty"])
def test_board_unplugged_mid_run(config, design, link):
    with board(config, design, link, unplug_after=300) as b:
        result = _rig_run(config, design, b)
    assert result.outcome.status == "fault"
    assert b.url in result.outcome.reason and "unplugged" in result.outcome.reason
    assert result.memory.status == "fault"   # the recording was closed with the fault
    assert not result.verdict.passed
    assert any(e.kind in ("stop", "fault") for e in result.memory.events)


def test_reply_that_never_comes(config, design):
    with board(config, design, silent_after=300) as b:
        result = _rig_run(config, design, b)
        assert result.outcome.status == "fault"
        assert re.search(re.escape(b.url) + r": no reply from the shim to \d+ consecutive ticks", result.outcome.reason)
        assert b.standin._bench_drives is False   # SAFE reached the shim: trigger released


@pytest.mark.parametrize("fault,counter", [("corrupt_every", r"(\d+) corrupt frames dropped"),
                                           ("stale_every", r"(\d+) stale")])
def test_corrupt_and_out_of_order_frames_are_counted_not_fatal(config, design, fault, counter):
    with board(config, design, **{fault: 25}) as b:
        result = _rig_run(config, design, b)
    assert result.outcome.status == "completed", result.outcome.reason
    summary = next(line for line in result.outcome.details if b.url in line)
    assert int(re.search(counter, summary).group(1)) >= 10
    assert result.verdict.metrics["theta_max_abs_rad"] <= config.verdict.theta_max_abs_rad


def test_cli_fault_exits_non_zero_naming_the_port(config, design, capsys):
    # Unplugged 20 ticks in: a loaded machine's real-time loop skips ticks, and a 1 s run may
    # send far fewer than its 1000, so the fault must come early enough to land whatever the load.
    with board(config, design, unplug_after=20) as b:
        rc = main(["run", "--rig", str(SHIM_RIG), "--port", b.url, "--duration", "1"])
    out = capsys.readouterr().out
    assert rc == 1
    assert "FAIL (run fault" in out and b.url in out


def test_board_releasing_pa12_stops_the_run(config, design):
    with board(config, design, stop_after=400) as b:
        result = _rig_run(config, design, b)
    assert result.outcome.status == "aborted" and "released PA12" in result.outcome.reason
    assert 0.2 < result.outcome.end_t_s < 1.0 and not result.verdict.passed


def test_shim_reset_mid_run_is_a_fault_naming_the_port(config, design):
    with board(config, design, reset_after=300) as b:
        result = _rig_run(config, design, b)
    assert result.outcome.status == "fault"
    assert b.url in result.outcome.reason and "restarted mid-run" in result.outcome.reason


def test_board_without_telemetry_is_judged_on_what_the_bench_sees(config, design):
    from hilbench.devices.protocol import shim as sp

    with board(config, design, caps=sp.CAP_CONSOLE | sp.CAP_TRIGGER_DRIVE) as b:
        result = _rig_run(config, design, b)
    names = {c.name for c in result.verdict.checks}
    assert result.outcome.status == "completed", result.outcome.reason
    assert result.memory.columns("mcu")["t"].size == 0
    assert "controller_ran" not in names and "theta_bounded" in names
    assert result.verdict.extra["not_observable"] == ["controller_ran", "compute_in_period", "qp_converged"]
    assert "not observable on this rig" in result.verdict.report()


def test_bench_drive_needs_the_capability(config, design):
    import dataclasses

    from hilbench.devices.protocol import shim as sp
    from hilbench.config.rig_schema import TriggerConfig

    with board(config, design, caps=sp.CAP_CONSOLE | sp.CAP_TELEMETRY) as b:
        rig = dataclasses.replace(load_rig(SHIM_RIG, port=b.url), trigger=TriggerConfig(driver="bench"))
        result = run_scenario(config, design=design, rig=rig, duration_s=0.5)
    assert result.outcome.status == "fault" and "cannot drive PA12" in result.outcome.reason


def test_bench_driven_trigger_is_released_at_the_end(config, design):
    import dataclasses

    from hilbench.config.rig_schema import TriggerConfig

    with board(config, design) as b:
        rig = dataclasses.replace(load_rig(SHIM_RIG, port=b.url), trigger=TriggerConfig(driver="bench"))
        result = run_scenario(config, design=design, rig=rig, duration_s=0.5)
        assert result.outcome.status == "completed", result.outcome.reason
        assert b.standin._bench_drives is False
