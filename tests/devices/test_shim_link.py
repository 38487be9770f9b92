"""The request/reply link (protocol/link.py) and what the bench and the shim twin do at its edges:
late console replies, HELLO validation, corrupt versus stale, the twin's
error bits, the doc's resolved contradictions, and real-time problems failing the verdict."""

from __future__ import annotations

import contextlib
import logging
import time

import numpy as np
import pytest
from tests.support.transport_rigs import CONTROLLER, SHIM_RIG

from hilbench.front.assemble import run_scenario
from hilbench.front.cli import main
from hilbench.config import load_config
from hilbench.control import design_from_config
from hilbench.core.errors import TransportError
from hilbench.devices.transports.serial_shim import SerialShimTransport
from hilbench.devices.protocol import shim as sp
from hilbench.devices.protocol.frame import encode_frame
from hilbench.devices.protocol.link import ErrorReply, RequestLink
from hilbench.devices.rig import load_rig
from hilbench.scenario.verdict import evaluate
from hilbench.twins.shim import ShimStandIn, StandInFaults, StandInThread


@pytest.fixture(scope="module")
def config():
    return load_config(None, ["scenario.duration=1.5"])


@pytest.fixture(scope="module")
def design(config):
    return design_from_config(config)


@contextlib.contextmanager
def twin(config, design, **faults):
    standin = ShimStandIn(config, CONTROLLER, design, faults=StandInFaults(**faults))
    with StandInThread.tcp(standin) as thread:
        yield thread


class FakeStream:
    """A ByteStream that hands out the bytes it was given, and keeps what was written."""

    def __init__(self, incoming: bytes = b"") -> None:
        self.incoming = bytearray(incoming)
        self.written = bytearray()

    def read(self, timeout_s: float) -> bytes:
        data, self.incoming = bytes(self.incoming), bytearray()
        if not data:
            time.sleep(min(timeout_s, 0.001))
        return data

    def write(self, data: bytes) -> None:
        self.written += data

    def close(self) -> None:
        pass


# -- 1. console --------------------------------------------------------------------------------------
def test_a_late_console_reply_to_an_earlier_poll_is_accepted(config, design):
    """The board answers 'MPC start' 30 ms late, after the bench's next poll went out: still its answer."""
    with twin(config, design, console_delay_us=30_000) as t:
        with SerialShimTransport(t.url, config.sensors, console_timeout_s=1.0) as shim:
            assert "MPC started" in shim.console("MPC start")


def test_the_console_is_polled_every_20_ms_not_at_once(config, design):
    with twin(config, design, console_mute=True) as t:
        with SerialShimTransport(t.url, config.sensors, console_timeout_s=0.3) as shim:
            with pytest.raises(TransportError, match="did not answer 'MPC start'"):
                shim.console("MPC start")
        polls = t.standin.requests.get(sp.CONSOLE, 0)
    assert 2 <= polls <= 0.3 / 0.02 + 2   # one poll per 20 ms at most (it was 20 000 a second)


# -- 2. HELLO validation --------------------------------------------------------------------------
@pytest.mark.parametrize("field,value", [("vref_mv", 0), ("adc_bits", 0), ("dac_bits", 64), ("adc_bits", 255),
                                         ("dac_bits", 0), ("max_edge_rate_hz", 0)])
def test_a_hello_reply_out_of_range_is_refused_after_safe(config, design, field, value):
    with twin(config, design, hello_fields=((field, value),)) as t:
        with pytest.raises(TransportError, match=rf"{t.url}: the shim's hello reply says {field} = {value}, "
                                                 r"expected \d+\.\.\d+"):
            SerialShimTransport(t.url, config.sensors, hello_timeout_s=0.5)
        assert t.standin.requests.get(sp.SAFE, 0) == 1   # SAFE went out before the error


def test_a_nonsense_hello_is_a_wrong_rig_one_line_and_exit_2(config, design, capsys):
    # README's exit codes: a rig that is wrong or missing is 2, found before the run starts.
    with twin(config, design, hello_fields=(("vref_mv", 0),)) as t:
        rc = main(["run", "--rig", str(SHIM_RIG), "--port", t.url, "--duration", "1", "--no-log"])
    captured = capsys.readouterr()
    assert rc == 2 and "vref_mv = 0" in captured.err and "Traceback" not in captured.err
    assert captured.err.count("\n") == 1 and "verdict:" not in captured.out   # refused before the run


# -- 3. corrupt versus stale ----------------------------------------------------------------------
def test_malformed_tick_replies_are_corrupt_not_stale_and_not_unplugged(config, design):
    with twin(config, design, truncate_every=1) as t:
        with SerialShimTransport(t.url, config.sensors, max_missed_replies=5) as shim:
            from hilbench.devices.transport import SensorFrame

            with pytest.raises(TransportError, match="frames kept arriving") as caught:
                for i in range(10):
                    shim.exchange(SensorFrame(i * 1e-3, 0, 1.65, True), timeout_s=0.05)
            assert "unplugged" not in str(caught.value)
            assert shim.counters.corrupt >= 5 and shim.counters.stale == 0


def test_a_truncated_hello_is_reported_as_malformed_not_as_no_answer(config, design):
    with twin(config, design, truncate_hello=True) as t:
        with pytest.raises(TransportError, match="hello reply is malformed"):
            SerialShimTransport(t.url, config.sensors, hello_timeout_s=0.3)


def test_the_link_counts_a_telemetry_flag_without_its_block_and_a_short_error_as_corrupt():
    reply = bytearray(sp.pack_tick_reply(1, sp.TickReply(100, sp.HAS_TELEMETRY, 0, 0, 0, 0)))
    short_error = sp.pack_empty(sp.ERROR, 1)
    good = sp.pack_tick_reply(1, sp.TickReply(7, 0, 0, 0, 0, 0))
    stream = FakeStream(encode_frame(bytes(reply)) + encode_frame(short_error) + encode_frame(good))
    link = RequestLink(stream)
    got = link.wait(sp.TICK, (1,), time.perf_counter() + 0.2, sp.unpack_tick_reply)
    assert got is not None and sp.unpack_tick_reply(got.payload).dac_code == 7
    assert link.counters.corrupt == 2 and link.counters.stale == 0


def test_an_error_reply_to_the_request_raises_and_one_to_another_is_stale():
    stream = FakeStream(encode_frame(sp.pack_error(9, sp.E_UNKNOWN_TYPE, sp.TICK))
                        + encode_frame(sp.pack_error(1, sp.E_NO_HELLO, sp.TICK)))
    link = RequestLink(stream)
    with pytest.raises(ErrorReply) as caught:
        link.wait(sp.TICK, (1,), time.perf_counter() + 0.2)
    assert caught.value.code == sp.E_NO_HELLO and link.counters.stale == 1


# -- 4. the twin implements the spec it advertises ------------------------------------------------
@pytest.fixture
def greeted(config, design):
    def make(**faults):
        standin = ShimStandIn(config, CONTROLLER, design, faults=StandInFaults(**faults))
        standin.handle(sp.pack_hello(0), 0)
        made.append(standin)
        return standin

    made: list[ShimStandIn] = []
    yield make
    for standin in made:
        standin.close()


def _tick(standin: ShimStandIn, seq: int, count: int = 0, flags: int = 0) -> sp.TickReply:
    wire = standin.receive(encode_frame(sp.pack_tick(seq, sp.TickRequest(seq * 1000, count, 2048, flags))))
    from hilbench.devices.protocol.frame import FrameDecoder

    payloads = FrameDecoder().feed(b"".join(wire))
    return sp.unpack_tick_reply(payloads[-1])


def test_twin_reports_rx_corrupt_after_a_damaged_frame(greeted):
    standin = greeted()
    assert not _tick(standin, 1).errors & sp.ERR_RX_CORRUPT
    standin.receive(b"\x05\x11\x22\x00")   # a frame whose COBS runs past its end
    assert _tick(standin, 2).errors & sp.ERR_RX_CORRUPT
    assert not _tick(standin, 3).errors & sp.ERR_RX_CORRUPT   # sticky only until the reply that carried it


def test_twin_watchdog_makes_outputs_safe_and_says_so(greeted):
    standin = greeted()
    _tick(standin, 1, flags=sp.DRIVE_PA12_LOW)
    assert standin.board.bench_drives
    ticked = standin._last_tick_s   # the twin's clock of the last TICK: the test sets the time itself
    standin.poll(ticked + 0.05)
    assert standin.board.bench_drives   # 50 ms: not yet
    standin.poll(ticked + 0.2)
    assert not standin.board.bench_drives   # trigger released by the twin itself
    assert _tick(standin, 2).errors & sp.ERR_WATCHDOG


def test_twin_encoder_lags_at_its_edge_rate_cap(greeted):
    standin = greeted(max_edge_rate_hz=1000)
    _tick(standin, 1, count=0)
    first = _tick(standin, 2, count=10_000)
    assert first.encoder_out < 10_000   # 1000 edges/s cannot jump 10 000 edges
    again = _tick(standin, 3, count=10_000)
    assert again.errors & sp.ERR_ENCODER_RATE and again.encoder_out < 10_000
    assert standin.board.encoder_count == again.encoder_out   # the board counts the edges emitted


def test_twin_reports_rx_overflow_when_its_buffer_overflows(greeted):
    standin = greeted()
    standin.receive(b"\x01" * 5000 + b"\x00")   # more than the receive buffer holds at once
    # The bytes past the buffer are lost, the delimiter with them: the next frame goes too.
    assert standin.receive(encode_frame(sp.pack_tick(1, sp.TickRequest(0, 0, 0, 0)))) == []
    assert _tick(standin, 2).errors & sp.ERR_RX_OVERFLOW


# -- 5. the doc's contradictions, resolved --------------------------------------------------------
def test_no_seq_gap_for_a_console_between_two_ticks(greeted):
    standin = greeted()
    _tick(standin, 1)
    standin.receive(encode_frame(sp.pack_console(2, b"")))
    assert not _tick(standin, 3).errors & sp.ERR_SEQ_GAP
    assert _tick(standin, 5).errors & sp.ERR_SEQ_GAP   # a request really went missing


def test_twin_refuses_bodies_longer_than_their_limit(greeted):
    standin = greeted()
    assert sp.head(standin.handle(sp.pack_empty(sp.CONSOLE, 4) + b"x" * 201, 0)[0]) == (sp.ERROR, 4)
    assert sp.unpack_error(standin.handle(sp.pack_empty(sp.SAFE, 5) + b"x", 0)[0]) == (sp.E_BAD_LENGTH, sp.SAFE)


def test_the_bench_refuses_a_hello_reply_with_a_name_too_long(config, design):
    link = RequestLink(FakeStream())
    reply = sp.pack_hello_reply(1, sp.HelloReply(1, 0, 0, 12, 12, 3300, 1000, "")) + b"n" * 33
    with pytest.raises(sp.ProtocolError):
        sp.unpack_hello_reply(reply)
    link.close()


# -- 6. real-time problems fail the verdict -------------------------------------------------------
def _columns(n: int, **flags: np.ndarray) -> dict[str, np.ndarray]:
    t = np.arange(n) * 1e-3
    zeros = np.zeros(n)
    plant = {"t": t, "theta": zeros, "v": zeros, "v_ref": zeros, "u_volts": zeros, "lateness_s": zeros + 1e-5,
             "rt_overrun": zeros, "reply_missed": zeros}
    plant.update(flags)
    return plant


def _mcu() -> dict[str, np.ndarray]:
    empty = np.zeros(0)
    return {"t": empty, "compute_s": empty, "qp_converged": empty, "qp_iterations": empty}


def test_overruns_missed_ticks_and_missed_replies_fail_the_verdict():
    config = load_config(None)
    n = 3001
    ok = evaluate(config, _columns(n), _mcu(), 3.0, mcu_observable=False)
    assert all(c.passed for c in ok.checks if c.name in ("rt_overruns", "missed_ticks", "missed_replies"))
    overrun = np.zeros(n)
    overrun[::40] = 1.0   # 2.5 % of the ticks late
    missed = np.zeros(n)
    missed[::30] = 1.0    # 3.3 % of the replies missing
    bad = evaluate(config, _columns(n, rt_overrun=overrun, reply_missed=missed), _mcu(), 3.0, mcu_observable=False)
    failed = {c.name for c in bad.checks if not c.passed}
    assert {"rt_overruns", "missed_replies"} <= failed and not bad.passed
    # 846 of 3000 ticks run: the rows of the skipped ticks are not there.
    keep = np.sort(np.random.default_rng(1).choice(np.arange(1, n - 1), 844, replace=False))
    thin = {k: v[np.r_[0, keep, n - 1]] for k, v in _columns(n).items()}
    skipped = evaluate(config, thin, _mcu(), 3.0, mcu_observable=False)
    check = next(c for c in skipped.checks if c.name == "missed_ticks")
    assert not check.passed and check.value == pytest.approx(1 - 846 / 3001)
    assert "missed ticks" in skipped.report() and skipped.report().count("lateness") == 1


def test_a_rig_run_with_3_ms_replies_fails_its_verdict(design):
    config = load_config(None, ["scenario.duration=0.5"])
    with twin(config, design, reply_delay_us=3000) as t:
        result = run_scenario(config, rig=load_rig(SHIM_RIG, port=t.url))
    assert not result.verdict.passed
    if result.outcome.status == "completed":   # (a badly stalled machine may even end it as a fault)
        failed = {c.name for c in result.verdict.checks if not c.passed}
        assert {"rt_overruns", "missed_ticks"} & failed
    # One lateness summary: the clock's line gives the loop's compute, not a second lateness.
    assert not any("lateness" in line for line in result.outcome.details)


# -- 12. the Modbus transport leaves pymodbus' logger alone ---------------------------------------
def test_modbus_does_not_silence_the_global_pymodbus_logger(config, design):
    from hilbench.devices.transports.modbus import ModbusTransport
    from hilbench.config.fieldbus import ModbusOptions, RegisterSpec
    from hilbench.twins.board import StandInBoard
    from hilbench.twins.modbus import ModbusStandIn

    options = ModbusOptions(port="127.0.0.1:1", registers={
        "potentiometer": RegisterSpec(kind="holding", address=0, type="uint16", scale=0.001),
        "dac": RegisterSpec(kind="input", address=0, type="uint16", scale=0.001)})
    logger = logging.getLogger("pymodbus.logging")
    before = (logging.getLogger("pymodbus").level, logger.level)
    board = StandInBoard(config, CONTROLLER, design)
    try:
        with ModbusStandIn(board, options) as daq:
            import dataclasses

            with ModbusTransport(dataclasses.replace(options, port=daq.url), config.sensors.vref_volts,
                                 frozenset(("potentiometer", "dac"))):
                assert (logging.getLogger("pymodbus").level, logger.level) == before
                records: list[logging.LogRecord] = []
                handler = logging.Handler()
                handler.emit = records.append   # type: ignore[method-assign]
                logger.addHandler(handler)
                old = logger.level
                logger.setLevel(logging.WARNING)
                try:
                    logger.warning("someone else's pymodbus client")
                finally:
                    logger.removeHandler(handler)
                    logger.setLevel(old)
                assert [r.getMessage() for r in records] == ["someone else's pymodbus client"]
    finally:
        board.close()


# -- the two shims against each other -------------------------------------------------------------
def _requests() -> list[tuple[bytes, int]]:
    """(payload to frame, replies expected) through every rule both shims must share."""
    tick = lambda seq, count=0: sp.pack_tick(seq, sp.TickRequest(seq * 1000, count, 100, 0))   # noqa: E731
    return [
        (tick(1), 1),                                    # ERROR 3: no hello yet
        (sp.pack_hello(2), 1),
        (tick(3), 1),
        (sp.pack_console(4, b""), 1),
        (tick(5), 1),                                    # no SEQ_GAP: seq 4 was the CONSOLE
        (tick(7), 1),                                    # SEQ_GAP: seq 6 never came
        (sp.pack_empty(sp.SAFE, 8) + b"x", 1),           # ERROR 2: SAFE has no body
        (sp.pack_empty(sp.CONSOLE, 9) + b"x" * 201, 1),  # ERROR 2: a CONSOLE body is at most 200 bytes
        (sp.pack_empty(0x42, 10), 1),                    # ERROR 1
        (sp.pack_empty(sp.TICK, 11) + b"\x01", 1),       # ERROR 2
        (b"\x02\x0c", 0),                                # shorter than the header: corrupt, no reply
        (tick(13), 1),                                   # RX_CORRUPT from the frame before
        (sp.pack_hello(14, major=2), 1),                 # answered with the shim's own version
        (tick(15), 1),                                   # ERROR 3: the last hello was of another major
    ]


def _shape(payload: bytes) -> tuple:
    kind, seq = sp.head(payload)
    if kind == sp.ERROR:
        return (kind, seq, sp.unpack_error(payload))
    if kind == sp.TICK | sp.REPLY:
        r = sp.unpack_tick_reply(payload)
        return (kind, seq, len(payload), r.errors & (sp.ERR_SEQ_GAP | sp.ERR_RX_CORRUPT))
    if kind == sp.HELLO | sp.REPLY:
        return (kind, seq, sp.unpack_hello_reply(payload).major)
    return (kind, seq)


def test_the_twin_and_the_c_shim_answer_alike(config, design, tmp_path):
    import subprocess
    from pathlib import Path

    from hilbench.devices.protocol.frame import FrameDecoder

    shim_dir = Path(__file__).resolve().parents[2] / "firmware" / "shim"
    built = subprocess.run(["make", "-s", "-C", str(shim_dir), f"BUILD={tmp_path}", "host"], capture_output=True,
                           text=True, timeout=300)
    assert built.returncode == 0, built.stdout + built.stderr
    standin = ShimStandIn(config, CONTROLLER, design, faults=StandInFaults(caps=sp.CAP_CONSOLE | sp.CAP_TRIGGER_DRIVE))
    proc = subprocess.Popen([str(tmp_path / "host" / "shim_host")], stdin=subprocess.PIPE, stdout=subprocess.PIPE)
    try:
        import os
        import select

        decoder = FrameDecoder()
        for payload, expected in _requests():
            twin_replies = FrameDecoder().feed(b"".join(standin.receive(encode_frame(payload))))
            proc.stdin.write(encode_frame(payload))
            proc.stdin.flush()
            c_replies: list[bytes] = []
            give_up = time.monotonic() + 5.0
            while len(c_replies) < expected and time.monotonic() < give_up:
                if select.select([proc.stdout], [], [], 0.1)[0]:
                    c_replies += decoder.feed(os.read(proc.stdout.fileno(), 4096))
            if not expected:
                time.sleep(0.05)
                if select.select([proc.stdout], [], [], 0)[0]:
                    c_replies += decoder.feed(os.read(proc.stdout.fileno(), 4096))
            assert [_shape(p) for p in twin_replies] == [_shape(p) for p in c_replies], payload.hex()
            assert len(twin_replies) == expected
    finally:
        proc.stdin.close()
        proc.wait(timeout=5)
        proc.stdout.close()
        standin.close()


# -- the twins run by hand, connection after connection, until Ctrl-C -------------
@pytest.mark.parametrize("where", [["--tcp", "127.0.0.1:0"], ["--pty"]])
def test_the_shim_twin_by_hand_serves_connection_after_connection_until_ctrl_c(config, where):
    import signal

    from tests.support.transport_rigs import standin_process

    with standin_process(where) as (proc, line):
        url = line.split()[1]
        for _ in range(2):
            with SerialShimTransport(url, config.sensors, hello_timeout_s=5.0, console_timeout_s=5.0) as shim:
                assert "MPC started" in shim.console("MPC start")
                assert "MPC stopped" in shim.console("MPC stop")
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=120) == 0   # a clean exit on Ctrl-C, however loaded the machine


def test_the_modbus_twin_by_hand_serves_connection_after_connection_until_ctrl_c(config):
    import signal
    import subprocess
    import sys

    from tests.support.transport_rigs import MODBUS_RIG, ROOT, _stop

    from hilbench.devices.transport import SensorFrame
    from hilbench.devices.transports.modbus import ModbusTransport

    proc = subprocess.Popen([sys.executable, "-m", "hilbench.twins.modbus", "--rig", str(MODBUS_RIG), "--controller",
                             CONTROLLER], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    try:
        line = proc.stdout.readline().split()
        assert line and line[0] == "READY", proc.stderr.read()
        name, _, url = line[1].partition("=")
        options = load_rig(MODBUS_RIG).transports[name].options
        import dataclasses

        for _ in range(2):
            with ModbusTransport(dataclasses.replace(options, port=url, timeout_s=1.0), config.sensors.vref_volts,
                                 frozenset(("potentiometer", "dac"))) as daq:
                assert 0.0 <= daq.exchange(SensorFrame(0.0, 0, 1.0, True)).dac_volts <= config.sensors.vref_volts
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=120) == 0   # a clean exit on Ctrl-C, however loaded the machine
    finally:
        _stop(proc)


def test_the_rig_twin_by_hand_serves_its_shim_again_and_stops_on_ctrl_c(config):
    import signal
    import subprocess
    import sys

    from tests.support.transport_rigs import MODBUS_RIG, ROOT, _stop

    proc = subprocess.Popen([sys.executable, "-m", "hilbench.twins.rig", "--rig", str(MODBUS_RIG), "--controller",
                             CONTROLLER], stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, cwd=ROOT)
    try:
        line = proc.stdout.readline().split()
        assert line and line[0] == "READY", proc.stderr.read()
        ports = dict(item.split("=", 1) for item in line[1:])
        for _ in range(2):   # the shim front takes connection after connection
            with SerialShimTransport(ports["shim"], config.sensors, hello_timeout_s=5.0) as shim:
                assert shim.info.name == "hilbench stand-in"
        assert proc.poll() is None   # a closed stdin does not end it: only Ctrl-C or SIGTERM
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=120) == 0   # a clean exit on Ctrl-C, however loaded the machine
    finally:
        _stop(proc)
