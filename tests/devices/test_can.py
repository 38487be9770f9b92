"""The CAN transport: frames from the DBC or inline, their checks, and its faults against the
stand-in node on python-can's virtual bus (threads in this process, the bus does not leave it):
each names the bus and the frame or signal; during a run the outputs go safe, the trigger is
released, the recording is closed and the CLI exits non-zero."""

from __future__ import annotations

import dataclasses
import re
import time

import can
from can.interfaces.virtual import VirtualBus
import pytest
from tests.support.textfiles import write
from tests.support.transport_rigs import CAN_RIG, CONTROLLER, REALTIME_RUN, on_virtual_bus

BENCH_OVERRIDES = REALTIME_RUN   # the `config` and `design` fixtures (conftest.py)

from hilbench.front.assemble import run_scenario
from hilbench.core.errors import ConfigError, TransportError
from hilbench.devices.transport import SensorFrame
from hilbench.devices.transports.can_bus import CanTransport
from hilbench.twins.can import CanFaults
from hilbench.twins.rig import RigStandIn
from hilbench.devices.rig import load_rig, open_rig_transport

DBC = CAN_RIG.parent / "can_node.dbc"

INLINE = """
    [transports.node]
    kind = "can"
    interface = "virtual"
    channel = "x"
    reply_timeout_s = 0.05
    [transports.node.signals.encoder]
    frame_id = 0x200
    start_bit = 0
    length = 32
    signed = true
    [transports.node.signals.potentiometer]
    frame_id = 0x200
    start_bit = 32
    length = 12
    scale = 0.001
    safe = 1.65
    [transports.node.signals.pa12_drive]
    frame_id = 0x201
    start_bit = 0
    length = 1
    [transports.node.signals.dac]
    frame_id = 0x1FFF0000
    extended = true
    start_bit = 8
    length = 16
    scale = 0.0001
    [transports.node.signals.pa12_level]
    frame_id = 0x1FFF0000
    extended = true
    start_bit = 0
    length = 1
"""


def eventually(condition, within_s=5.0) -> bool:
    """The node's thread handles the last frame a moment after the bench sent it."""
    give_up = time.monotonic() + within_s
    while not condition():
        if time.monotonic() > give_up:
            return False
        time.sleep(0.01)
    return True


def test_example_rig_loads():
    rig = load_rig(CAN_RIG)
    node = rig.transports["node"].options
    assert rig.transports["node"].kind == "can" and (node.interface, node.channel) == ("socketcan", "can0")
    assert node.dbc_path == str(DBC) and rig.signals.console == "shim"
    assert {getattr(rig.signals, s) for s in ("encoder", "potentiometer", "dac", "trigger")} == {"node"}


@pytest.mark.parametrize("edit,message", [
    (('signal = "PotVolts"', 'signal = "PotVolt"'),
     r"signals.potentiometer: .*can_node.dbc: message BenchToNode has no signal 'PotVolt' \(it has EncoderEdges, "
     r"PotVolts, Pa12Drive\)"),
    (('message = "NodeToBench"\nsignal = "DacVolts"', 'message = "NodeToBnch"\nsignal = "DacVolts"'),
     r"signals.dac: .*can_node.dbc has no message 'NodeToBnch' \(it has BenchToNode, NodeToBench\)"),
    (('dbc = "can_node.dbc"', 'dbc = "missing.dbc"'), r"dbc: .*missing.dbc: no such DBC file"),
])
def test_a_dbc_without_the_named_message_or_signal_is_refused(tmp_path, edit, message):
    text = CAN_RIG.read_text().replace(*edit)
    (tmp_path / "can_node.dbc").write_text(DBC.read_text())
    path = write(tmp_path, text, "can.toml")
    with pytest.raises(ConfigError, match=re.escape(str(path)) + ": transports.node." + message):
        load_rig(path)


@pytest.mark.parametrize("edit,message", [
    (("start_bit = 32\n    length = 12", "start_bit = 24\n    length = 12"), "frame 0x200 .*overlap"),
    (("frame_id = 0x201\n    start_bit = 0", "frame_id = 0x1FFF0000\n    extended = true\n    start_bit = 40"),
     "frame 0x1fff0000 would carry pa12_drive"),
    (("start_bit = 32\n    length = 12", "start_bit = 60\n    length = 12"), "do not fit in an 8-byte frame"),
])
def test_bad_inline_frames_are_refused(tmp_path, edit, message):
    path = write(tmp_path, INLINE.replace(*edit))
    with pytest.raises(ConfigError, match=re.escape(str(path)) + ".*" + message):
        load_rig(path)


def test_a_signal_too_narrow_for_the_board_range_is_refused(tmp_path, config):
    rig = load_rig(write(tmp_path, INLINE.replace("length = 12\n    scale = 0.001", "length = 8\n    scale = 0.001")))
    with pytest.raises(ConfigError, match=r"signals.potentiometer: signal potentiometer of frame 0x200 spans 0..0.255, "
                                          r"which does not fit the potentiometer's 0..3.3 V"):
        open_rig_transport(on_virtual_bus(rig), config)


def test_inline_frames_reach_the_board_and_come_back(tmp_path, config, design):
    rig = on_virtual_bus(load_rig(write(tmp_path, INLINE)))
    with RigStandIn(rig, config, CONTROLLER, design) as stand_in:
        board = stand_in.board
        with open_rig_transport(stand_in.rig, config) as node:
            assert isinstance(node, CanTransport)
            idle = node.exchange(SensorFrame(0.0, -123456, 2.5, True))
            assert (board.encoder_count, board.pot_volts) == (-123456, pytest.approx(2.5, abs=1e-3))
            assert not idle.pa12_pulled_low and idle.dac_volts == pytest.approx(board.dac_volts, abs=1e-4)
            assert node.exchange(SensorFrame(0.001, 0, 1.0, False, bench_drives_pa12_low=True)).pa12_pulled_low
            assert board.bench_drives
            assert node.counters.round_trips_s and node.missed == 0
        # closed: the safe frame went out (potentiometer at its safe value, PA12 released)
        assert eventually(lambda: stand_in.fronts["node"].cycles == 3)
        assert board.pot_volts == pytest.approx(1.65, abs=1e-3) and not board.bench_drives


def test_tx_every_sends_every_nth_tick_and_holds_between(tmp_path, config, design):
    rig = on_virtual_bus(load_rig(write(tmp_path, INLINE.replace('channel = "x"', 'channel = "x"\n    tx_every = 5'))))
    with RigStandIn(rig, config, CONTROLLER, design) as stand_in:
        with open_rig_transport(stand_in.rig, config) as node:
            for k in range(20):
                node.exchange(SensorFrame(k * 1e-3, k, 1.0, True))
            assert node.frames_sent == 4 * 2 and len(node.counters.round_trips_s) == 4


def _run(config, design, faults, **kw):
    rig = on_virtual_bus(load_rig(CAN_RIG))
    with RigStandIn(rig, config, CONTROLLER, design, faults={"node": faults}) as stand_in:
        result = run_scenario(config, design=design, rig=stand_in.rig, **kw)
        return result, stand_in


@pytest.mark.parametrize("faults,message", [
    (CanFaults(error_after=300, error_class=0x40), r"error frame on the bus \(bus-off\) while waiting for dac, pa12_level"),
    (CanFaults(error_after=300, error_class=0x88), r"error frame on the bus \(bus error, protocol violation\)"),
    (CanFaults(silent_after=300), r"no dac, pa12_level frame from the node on 20 ticks in a row \(reply timeout 3 ms\)"),
])
def test_faults_during_a_run_name_the_bus_and_end_it_safely(config, design, faults, message):
    result, stand_in = _run(config, design, faults)
    bus = f"CAN virtual {stand_in.rig.transports['node'].options.channel}"
    assert result.outcome.status == "fault"
    assert re.search(re.escape(bus) + ": " + message, result.outcome.reason), result.outcome.reason
    assert result.memory.status == "fault"          # the recording was closed with the fault
    assert not result.verdict.passed
    assert not stand_in.board.bench_drives          # PA12 released
    assert stand_in.board.pot_volts == pytest.approx(1.65, abs=1e-3)   # the safe frame reached the node
    assert not stand_in.board.regs.task_timer_en    # `MPC stop` reached the board through the shim


class RefusingBus(VirtualBus):
    """A controller gone bus-off: it refuses to send after `ok` frames."""

    def __init__(self, *args, ok: int = 0, **kw):
        super().__init__(*args, **kw)
        self.ok = ok

    def send(self, msg, timeout=None):
        if self.ok <= 0:
            raise can.CanOperationError("Transmit buffer full (bus-off)")
        self.ok -= 1
        super().send(msg, timeout)


def test_a_controller_that_refuses_to_send_is_a_fault_naming_the_frame(config, design, monkeypatch):
    import hilbench.devices.transports.can_bus as can_bus

    monkeypatch.setattr(can_bus, "open_bus", lambda options: RefusingBus(channel=options.channel, ok=200))
    result, stand_in = _run(config, design, CanFaults())
    assert result.outcome.status == "fault" and result.memory.status == "fault"
    assert re.search(r"CAN virtual \S+: the controller refused frame 0x100 \(encoder, potentiometer, pa12_drive\): "
                     r"Transmit buffer full \(bus-off\)", result.outcome.reason), result.outcome.reason


def test_a_bus_that_cannot_be_opened_names_it(config):
    rig = load_rig(CAN_RIG)
    node = rig.transports["node"]
    bad = dataclasses.replace(rig, transports={"node": dataclasses.replace(node, options=dataclasses.replace(
        node.options, interface="no-such-interface"))}, signals=dataclasses.replace(rig.signals, console=""))
    with pytest.raises(TransportError, match="CAN no-such-interface can0: cannot open the bus"):
        open_rig_transport(bad, config)


def test_cli_fault_exits_non_zero_naming_the_bus(config, design, tmp_path, capsys):
    from hilbench.front.cli import main

    rig = on_virtual_bus(load_rig(CAN_RIG))
    channel = rig.transports["node"].options.channel
    with RigStandIn(rig, config, CONTROLLER, design, faults={"node": CanFaults(error_after=20)}) as s:   # early: a loaded 1 s run sends few ticks
        text = CAN_RIG.read_text().replace('interface = "socketcan"', 'interface = "virtual"').replace(
            'channel = "can0"', f'channel = "{channel}"').replace('"/dev/ttyACM0"', f'"{s.rig.transports["shim"].options.port}"')
        (tmp_path / "can_node.dbc").write_text(DBC.read_text())
        rc = main(["run", "--rig", str(write(tmp_path, text, "can.toml")), "--duration", "1"])
    out = capsys.readouterr().out
    assert rc == 1
    assert "FAIL (run fault" in out and f"CAN virtual {channel}: error frame on the bus (bus-off)" in out


def test_signals_console_must_name_a_transport(tmp_path):
    text = CAN_RIG.read_text().replace('console = "shim"', 'console = "terminal"')
    (tmp_path / "can_node.dbc").write_text(DBC.read_text())
    path = write(tmp_path, text, "can.toml")
    with pytest.raises(ConfigError, match=re.escape(str(path)) + r": signals.console: no \[transports.terminal\]"):
        load_rig(path)
