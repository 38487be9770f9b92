"""--target f446 --gdb: the GDB remote serial protocol on the emulated STM32F446. Debian's
gdb-multiarch drives a session on the board ELF (break at the task, read a float, watch a global,
step, finish, continue to the end); a breakpoint hit 100 times (and steps and a watchpoint) leave
the recording bit-identical to the run without a debugger; Ctrl-C, `monitor reset halt`, memory
through the peripheral models, detach and kill do what GDB expects."""

from __future__ import annotations

import re
import shutil
import socket
import subprocess
import threading

import numpy as np
import pytest

pytest.importorskip("unicorn")

from hilbench.front.assemble import run_scenario   # noqa: E402
from hilbench.front.cli import main   # noqa: E402
from hilbench.config.load import load_config   # noqa: E402
from hilbench.core.errors import ConfigError   # noqa: E402
from hilbench.devices.f446.gdb_server import REGISTERS, parse_gdb_address, target_xml   # noqa: E402
from hilbench.core.status import RunStatus   # noqa: E402

from tests.support.gdb_client import RspClient, free_port   # noqa: E402

needs_arm = pytest.mark.skipif(shutil.which("arm-none-eabi-gcc") is None, reason="needs gcc-arm-none-eabi")
TASK = "mpc_app_tick"


def _config(port: int, wait: bool = True):
    return load_config(None, [f'f446.gdb="127.0.0.1:{port}"', *(["f446.gdb_wait=true"] if wait else [])])


def _symbol(elf: str, name: str) -> int:
    from elftools.elf.elffile import ELFFile

    with open(elf, "rb") as f:
        sym = ELFFile(f).get_section_by_name(".symtab").get_symbol_by_name(name)[0]
    return sym["st_value"] & ~1


class Session(threading.Thread):
    """A client script in a thread beside the run (which serves it from the board's run loop)."""

    def __init__(self, port: int, script) -> None:   # type: ignore[no-untyped-def]
        super().__init__(daemon=True)
        self.port, self.script = port, script
        self.error: BaseException | None = None
        self.result: object = None

    def run(self) -> None:
        client = RspClient(self.port)
        try:
            self.result = self.script(client)
        except BaseException as exc:   # noqa: BLE001 - handed to the test
            self.error = exc
        finally:
            client.close()

    def finish(self):   # type: ignore[no-untyped-def]
        self.join(60)
        assert not self.is_alive(), "the client script did not finish"
        if self.error is not None:
            raise self.error
        return self.result


def test_the_address_is_port_or_host_port_and_loopback_by_default():
    assert parse_gdb_address("3333") == parse_gdb_address("127.0.0.1:3333")
    assert parse_gdb_address("0.0.0.0:2331").host == "0.0.0.0"
    for bad in ("", "gdb", "70000", "host:"):
        with pytest.raises(ConfigError, match="--gdb"):
            parse_gdb_address(bad)


def test_the_target_description_is_a_cortex_m4f():
    xml = target_xml()
    for feature in ("org.gnu.gdb.arm.m-profile", "org.gnu.gdb.arm.m-system", "org.gnu.gdb.arm.vfp"):
        assert f'<feature name="{feature}">' in xml
    names = [r[0] for r in REGISTERS]
    for name in ("r0", "r12", "sp", "lr", "pc", "xpsr", "msp", "psp", "primask", "basepri", "faultmask", "control",
                 "d0", "d15", "fpscr"):
        assert f'name="{name}"' in xml and name in names
    assert names.index("pc") == 15 and len(names) == 40


def test_bad_gdb_options_exit_2_before_anything_runs(capsys):
    assert main(["run", "--gdb", "3333", "--no-log"]) == 2
    assert "--gdb: only with --target f446" in capsys.readouterr().err
    assert main(["run", "--target", "f446", "--gdb-wait", "--no-log"]) == 2
    assert "--gdb-wait: only with --gdb" in capsys.readouterr().err
    assert main(["run", "--target", "f446", "--gdb", "no:port", "--no-log"]) == 2
    assert "expected [HOST:]PORT" in capsys.readouterr().err


@needs_arm
def test_a_busy_port_exits_2_leaving_nothing_open(capsys, tmp_path):
    with socket.create_server(("127.0.0.1", 0)) as busy:
        port = busy.getsockname()[1]
        assert main(["run", "--target", "f446", "--no-log", "--duration", "0.05", "--gdb", str(port)]) == 2
        # the pty and the profiler opened before the port was found busy: closed again (no_leaks checks)
        assert main(["run", "--target", "f446", "--no-log", "--duration", "0.05", "--gdb", str(port),
                     "--console", "pty", "--profile", str(tmp_path / "p.json")]) == 2
    assert f"--gdb 127.0.0.1:{port}: cannot listen there" in capsys.readouterr().err
    assert not (tmp_path / "p.json").exists()


@pytest.mark.slow
@needs_arm
def test_breakpoints_steps_and_watchpoints_leave_the_recording_bit_identical():
    duration = 1.5
    plain = run_scenario(load_config(None), target="f446", duration_s=duration)
    elf = str(plain.verdict.firmware.path)
    task, app = _symbol(elf, TASK), _symbol(elf, "app")
    port = free_port()

    def script(c: RspClient) -> list[str]:
        assert "qXfer:features:read+" in c.ask("qSupported:swbreak+;hwbreak+")
        assert c.ask("?") == "S05"
        assert c.ask(f"Z0,{task:x},2") == "OK"
        pcs = []
        for hit in range(100):
            assert c.ask("c") == "T05swbreak:;", hit
            pcs.append(c.ask("p0f"))
            if hit % 25 == 3:
                for _ in range(20):
                    assert c.ask("s") == "T05"
            if hit == 50:   # app.tick, the third word of the app struct: written once a tick
                assert c.ask(f"Z2,{app + 8:x},4") == "OK"
                assert c.ask("c") == f"T05watch:{app + 8:x};"
                assert c.ask(f"z2,{app + 8:x},4") == "OK"
        assert c.ask(f"z0,{task:x},2") == "OK"
        c.send("c")
        pcs.append(c.reply())   # the run's end
        return pcs

    session = Session(port, script)
    session.start()
    debugged = run_scenario(_config(port), target="f446", duration_s=duration)
    pcs = session.finish()
    assert pcs[:100] == [task.to_bytes(4, "little").hex()] * 100 and pcs[100] == "W00"
    for stream in ("plant", "mcu"):
        a, b = plain.memory.columns(stream), debugged.memory.columns(stream)
        assert a.keys() == b.keys()
        for name in a:
            assert np.array_equal(a[name], b[name], equal_nan=True), (stream, name)
    assert plain.memory.columns("mcu")["tick"].size == 150


@needs_arm
def test_ctrl_c_memory_reset_halt_and_detach():
    port = free_port()
    rcc_cr, sram = 0x4002_3800, 0x2001_F000

    def script(c: RspClient) -> dict[str, str]:
        out = {"?": c.ask("?"), "pc at reset": c.ask("p0f")}
        c.send("c")
        c.interrupt()
        out["ctrl-c"] = c.reply()
        out["rcc_cr"] = c.ask(f"m{rcc_cr:x},4")          # through the RCC model: HSE/PLL ready bits
        out["write"] = c.ask(f"M{sram:x},4:efbeadde")
        out["read back"] = c.ask(f"m{sram:x},4")
        out["unmapped"] = c.ask("m60000000,4")
        said = c.ask("qRcmd," + b"reset halt".hex())                 # console output (O...), then OK
        out["reset"] = bytes.fromhex(said[1:]).decode() + c.reply()
        out["pc after reset"] = c.ask("p0f")
        out["detach"] = c.ask("D")
        return out

    session = Session(port, script)
    session.start()
    result = run_scenario(_config(port), target="f446", duration_s=3.0)   # Ctrl-C comes long before its end
    out = session.finish()
    reset_vector = bytes.fromhex(out["pc at reset"])
    assert out["?"] == "S05" and out["ctrl-c"] == "T02"
    assert int.from_bytes(bytes.fromhex(out["rcc_cr"]), "little") & (1 << 25)   # PLLRDY: the firmware set 168 MHz
    assert out["write"] == "OK" and out["read back"] == "efbeadde" and out["unmapped"] == "E01"
    assert out["reset"].startswith("core reset") and out["reset"].endswith("OK")
    assert out["pc after reset"] == reset_vector.hex()
    assert out["detach"] == "OK"
    # Halted during the boot (before the start): rebooted by the core reset, the run went on as ever.
    assert result.outcome.status is RunStatus.COMPLETED


@needs_arm
def test_kill_ends_the_run_as_a_fault_with_outputs_safe():
    port = free_port()

    def script(c: RspClient) -> None:
        c.ask("?")
        c.send("k")

    session = Session(port, script)
    session.start()
    result = run_scenario(_config(port), target="f446", duration_s=0.5)
    session.finish()
    assert result.outcome.status is RunStatus.FAULT and "killed the run" in result.outcome.reason


GDB_SCRIPT = """\
set pagination off
set confirm off
target extended-remote 127.0.0.1:{port}
break {task}
continue
continue
print/x $pc
print app->u0
watch -l app->tick
continue
delete
step
finish
info registers s0 fpscr primask control
continue
"""


@needs_arm
@pytest.mark.skipif(shutil.which("gdb-multiarch") is None, reason="needs gdb-multiarch (tools/install-system-deps.sh)")
def test_gdb_multiarch_breaks_reads_watches_steps_finishes_and_continues_to_the_end(tmp_path):
    port = free_port()
    probe = run_scenario(load_config(None), target="f446", duration_s=0.05)
    elf = str(probe.verdict.firmware.path)
    script = tmp_path / "session.gdb"
    script.write_text(GDB_SCRIPT.format(port=port, task=TASK))
    out: dict[str, str] = {}

    def gdb() -> None:
        done = subprocess.run(["gdb-multiarch", "-q", "-batch", "-nx", "-x", str(script), elf],
                              capture_output=True, text=True, timeout=120)
        out["text"] = done.stdout + done.stderr

    thread = threading.Thread(target=gdb, daemon=True)
    thread.start()
    result = run_scenario(_config(port), target="f446", duration_s=0.3)
    thread.join(130)
    text = out["text"]
    print(text)
    assert text.count(f"Breakpoint 1, {TASK} (app=") == 2
    u0 = float(re.search(r"\$2 = (-?[0-9.e+-]+)", text).group(1))
    u_plant = result.memory.columns("plant")["u_volts"]
    first_action = float(u_plant[u_plant != u_plant[0]][0])   # tick 1's u1, stored in app->u0, emitted at tick 2
    assert u0 == pytest.approx(first_action, abs=0.01)
    assert "Hardware watchpoint 2: -location app->tick" in text
    assert re.search(r"Old value = 1\s+New value = 2", text)   # tick 2 begins
    assert "Value returned is $3" in text                      # finish: out of the task, back where it interrupted
    assert "Error" not in text and "error" not in text
    assert re.search(r"^s0\s", text, re.M) and re.search(r"^primask\s", text, re.M)
    assert "exited normally" in text
    assert result.outcome.status is RunStatus.COMPLETED and result.verdict.passed
