"""`hilbench chip run`: the emulated STM32F446 on its own, judged as the conformance suite judges
ST's examples (tools/st_examples.py), on small programs of the same shape built from the HAL the
repo vendors (tests/support/chip_programs): an LED toggled with HAL_Delay (by its toggles), a
printf retargeted to USART2 (by the console), a button on EXTI (by presses), a firmware that
faults (exit 1, the fault decoded). Bad input exits 2 before anything runs."""

from __future__ import annotations

import json
import re
import threading
from pathlib import Path

import pytest

pytest.importorskip("unicorn")

import hilbench   # noqa: E402
from hilbench.core.errors import ConfigError   # noqa: E402
from hilbench.front.cli import main   # noqa: E402

from tests.support.chip_programs import build_program, needs_arm_gcc   # noqa: E402
from tests.support.f446_programs import build_elf, needs_arm_gcc as needs_arm_as   # noqa: E402

pytestmark = needs_arm_gcc


@pytest.fixture(scope="module")
def programs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("chip_programs")
    return {name: build_program(out, name) for name in ("blink", "printf", "fault", "button")}


def test_led_toggle_is_judged_by_its_toggles_and_the_vcd_has_each_change(programs, tmp_path, capsys):
    vcd, result = tmp_path / "pins.vcd", tmp_path / "run.json"
    code = main(["chip", "run", str(programs["blink"]), "--seconds", "2", "--vcd", str(vcd), "--json", str(result)])
    err = capsys.readouterr().err
    assert code == 0, err
    data = json.loads(result.read_text())
    led = data["pins"]["PA5"]
    assert data["outcome"] == "ran" and data["board"] == "nucleo-f446re" and led["label"] == "LD2"
    # HAL_Delay(100) waits 101 ms (HAL adds a tick): ~19 toggles in 2 s after GPIO init's edges
    assert 18 <= led["toggles"] <= 24
    assert re.search(r"pin PA5 \(LD2\): level [01] \(output, driven by the MCU\), \d+ toggles", err)
    text = vcd.read_text()
    assert "$timescale 1 ns $end" in text and "$var wire 1 ! PA5_LD2 $end" in text
    times = [int(t) for t in re.findall(r"^#(\d+)$", text, flags=re.M)]
    assert times == sorted(times) and times[-1] == 2_000_000_000   # the dump ends where the run did
    changes = re.findall(r"^[01]!$", text, flags=re.M)
    assert len(changes) == 1 + led["toggles"]                      # the initial value, then each change
    steady = [b - a for a, b in zip(times[4:], times[5:-1])]
    assert steady and all(abs(d - 101_000_000) < 200_000 for d in steady)   # 101 ms apart


def test_uart_printf_goes_to_stdout_and_the_report_to_stderr(programs, capsys):
    assert main(["chip", "run", str(programs["printf"]), "--seconds", "0.5"]) == 0
    out, err = capsys.readouterr()
    assert "UART Printf Example: retarget the C library printf function to the UART" in out
    assert "** Test finished successfully. **" in out
    assert "chip: NUCLEO-F446RE" in err and "ran without a fault" in err and "UART Printf" not in err


def test_another_console_usart_is_the_console(programs, capsys):
    # printf.elf prints on USART2; with USART1 as the console, USART2's bytes are "not the console"
    assert main(["chip", "run", str(programs["printf"]), "--seconds", "0.3", "--console-usart", "usart1"]) == 0
    out, err = capsys.readouterr()
    assert "UART Printf" not in out and "USART2 (not the console) sent 111 bytes" in err


def test_console_to_a_file_and_the_api_result(programs, tmp_path):
    console = tmp_path / "console.txt"
    result = hilbench.chip_run(programs["printf"], seconds=0.5, console=str(console))
    assert result.exit_code == 0 and result.outcome.value == "ran"
    assert "Test finished successfully" in console.read_bytes().decode("latin-1") == result.console
    assert result.main_reached_s is not None and result.error_handler is None
    assert result.sysclk_hz == 168_000_000


def test_a_fault_exits_1_with_the_fault_decoded(programs, tmp_path, capsys):
    result = tmp_path / "run.json"
    assert main(["chip", "run", str(programs["fault"]), "--json", str(result)]) == 1
    err = capsys.readouterr().err
    assert "HardFault (escalated from BusFault" in err and "instruction fetch from 0x60000000" in err
    data = json.loads(result.read_text())
    assert data["outcome"] == "fault" and data["exit_code"] == 1
    assert data["pins"]["PA5"]["level"] == 1            # the LED it turned on before faulting
    assert 0.04 < data["seconds_run"] < 0.1             # after its HAL_Delay(50)


def test_button_presses_reach_the_exti_handler(programs, tmp_path):
    result = hilbench.chip_run(programs["button"], seconds=3, presses=["PC13@1.0", "PC13@2.0:0.3"],
                               trace_pins=["PA5", "PC13"])
    led, button = result.pins["PA5"], result.pins["PC13"]
    assert led.toggles == 2 and abs(led.first_change_s - 1.0) < 1e-3 and abs(led.last_change_s - 2.0) < 1e-3
    # NUCLEO-64: B1 pulls PC13 up, a press takes it low: 2 presses, 4 edges, released at 2.3 s
    assert button.toggles == 4 and button.level == 1 and abs(button.last_change_s - 2.3) < 1e-3
    assert (led.mode, led.driver) == ("output", "mcu") and (button.mode, button.driver) == ("input", "bench")


def test_a_pin_in_an_alternate_function_is_said_to_be_undriven(programs):
    # USART2 TX on PA2 (AF7, pull-up): the model's USART does not drive the pin, and says so
    pin = hilbench.chip_run(programs["printf"], seconds=0.2, trace_pins=["PA2"]).pins["PA2"]
    assert (pin.mode, pin.driver, pin.level) == ("AF7", "pull-up", 1)


def test_nucleo_144_presses_the_button_high_and_names_its_leds(programs):
    result = hilbench.chip_run(programs["button"], seconds=2, board="nucleo-f446ze", presses=["PC13@1.0"],
                               trace_pins=["PC13"])
    assert result.pins["PC13"].level == 0 and result.pins["PC13"].toggles == 2   # pulled down, pressed high
    leds = hilbench.chip_run(programs["blink"], seconds=0.1, board="nucleo-f446ze").pins
    assert [(p.pin, p.label) for p in leds.values()] == [("PB0", "LD1"), ("PB7", "LD2"), ("PB14", "LD3")]


def test_held_pin_level(programs):
    result = hilbench.chip_run(programs["blink"], seconds=0.1, pins=["PB3=1", "PB4=low"], trace_pins=["PB3", "PB4"])
    assert result.pins["PB3"].level == 1 and result.pins["PB4"].level == 0


def test_a_console_the_chip_model_lacks_is_said(programs, capsys):
    from hilbench.devices.f446.platform import IRQ

    result = hilbench.chip_run(programs["printf"], seconds=0.3, board="nucleo-f446ze")
    if "USART3" in IRQ:   # the model has the NUCLEO-144's console: nothing to say, USART2's bytes kept apart
        assert not result.notes and result.console == "" and "UART Printf Example" in result.usarts["USART2"]
        return
    assert any("USART3 (PD8/PD9), which this chip model does not have" in n for n in result.notes)
    assert "USART3 (PD8/PD9)" in capsys.readouterr().err
    assert "UART Printf Example" in result.usarts["USART2"]   # what the firmware did send is in the result


@pytest.mark.parametrize("args, message", [
    (["--seconds", "0"], "--seconds 0.0: expected a virtual time > 0"),
    (["--press", "PC13"], "--press PC13: expected PIN@SECONDS[:DURATION]"),
    (["--press", "PC13@9"], "after the run ends (--seconds 3)"),
    (["--pin", "PA0=2"], "--pin PA0=2: expected NAME=LEVEL"),
    (["--trace-pins", "PA5,PZ9"], "--trace-pins PZ9: expected a pin name"),
    (["--gdb-wait"], "--gdb-wait: only with --gdb"),
    (["--json", "-"], "--json -: stdout carries the console"),
    (["--vcd", "/nonexistent/x.vcd"], "no such folder"),
    (["--strict", "--lenient"], "--strict and --lenient: choose one"),
    (["--console-usart", "USART9"], "--console-usart USART9: not a USART of this chip model"),
])
def test_bad_input_exits_2_before_anything_runs(programs, capsys, args, message):
    assert main(["chip", "run", str(programs["blink"]), *args]) == 2
    out, err = capsys.readouterr()
    assert message in err and "chip:" not in out and "Traceback" not in err


def test_not_an_elf_exits_2_naming_the_file(tmp_path, capsys):
    bogus = tmp_path / "x.elf"
    bogus.write_bytes(b"not an elf")
    assert main(["chip", "run", str(bogus)]) == 2
    assert f"ELF {bogus}: not an ELF file" in capsys.readouterr().err


def test_gdb_server_serves_the_standalone_board(programs):
    from tests.support.gdb_client import RspClient, free_port

    port = free_port()
    seen: dict[str, str] = {}

    def client() -> None:
        rsp = RspClient(port)
        rsp.send("?")
        seen["halt"] = rsp.reply()
        rsp.send("c")
        seen["end"] = rsp.reply()
        rsp.close()

    thread = threading.Thread(target=client, daemon=True)
    timer = threading.Timer(0.3, thread.start)
    timer.start()
    result = hilbench.chip_run(programs["blink"], seconds=0.5, gdb=f"127.0.0.1:{port}", gdb_wait=True)
    thread.join(30)
    assert result.exit_code == 0 and result.pins["PA5"].toggles >= 4
    assert seen["halt"].startswith("S05") or seen["halt"].startswith("T05")


@needs_arm_as
def test_an_unmodelled_register_is_named_from_the_chip_s_register_table(tmp_path, capsys):
    # SPI1_CR2 (0x40013004) and CAN1_MSR (0x40006404): peripherals the model lacks, named, not offsets
    elf = build_elf(tmp_path, """
reset:
  ldr r0, =0x40013004
  ldr r1, [r0]
  ldr r0, =0x40006404
  ldr r1, [r0]
  b .
""")
    assert main(["chip", "run", str(elf), "--lenient", "--seconds", "0.01"]) == 0
    err = capsys.readouterr().err
    assert "of SPI1_CR2 (0x40013004" in err and "of CAN1_MSR (0x40006404" in err, err
    assert not re.search(r"SPI1\+0x|CAN1\+0x", err)
    assert re.search(r"at PC 0x080001[0-9a-f]{2} \(reset\)", err)


@needs_arm_as
def test_an_elf_with_a_segment_loaded_into_sram_runs_with_those_bytes_there(tmp_path):
    # ST's CORTEXM_MPU links a section straight into SRAM (no flash copy): an F446 ELF, whose SRAM
    # bytes a debugger's `load` writes; here the word there is PA5's ODR bit, so LD2 lights only if so
    import subprocess

    src = tmp_path / "ram.s"
    src.write_text("""
.syntax unified
.cpu cortex-m4
.thumb
.section .isr_vector,"a"
.word 0x20020000
.word reset
.text
.thumb_func
.global reset
reset:
  ldr r0, =0x40023830      @ RCC_AHB1ENR: GPIOA
  movs r1, #1
  str r1, [r0]
  ldr r0, =0x40020000
  ldr r1, =(1 << 10)       @ PA5 output
  str r1, [r0]
  ldr r2, =ram_word
  ldr r1, [r2]
  str r1, [r0, #0x14]      @ ODR
  b .
.section .ram_region,"aw"
ram_word:
.word (1 << 5)
""")
    script = tmp_path / "ram.ld"
    script.write_text("SECTIONS { . = 0x08000000; .isr_vector : { *(.isr_vector) } .text : { *(.text) } "
                      ". = 0x20000100; .ram_region : { *(.ram_region) } }\n")
    obj, elf = tmp_path / "ram.o", tmp_path / "ram.elf"
    subprocess.run(["arm-none-eabi-as", "-mcpu=cortex-m4", "-mthumb", "-o", str(obj), str(src)], check=True)
    subprocess.run(["arm-none-eabi-ld", "-T", str(script), "-o", str(elf), str(obj)], check=True)
    result = hilbench.chip_run(elf, seconds=0.01)
    assert result.exit_code == 0 and result.pins["PA5"].level == 1


def test_a_segment_outside_flash_and_sram_is_another_chip(tmp_path):
    from hilbench.devices.f446.elf import load_elf

    if not (elf := _elf_at(tmp_path, 0x6000_0000)):
        pytest.skip("arm-none-eabi binutils missing")
    with pytest.raises(ConfigError, match="outside the STM32F446's flash .* and SRAM .*: an ELF for another chip"):
        load_elf(elf)


def _elf_at(tmp_path: Path, address: int) -> Path | None:
    import shutil
    import subprocess

    if shutil.which("arm-none-eabi-as") is None:
        return None
    src = tmp_path / "far.s"
    src.write_text(".syntax unified\n.thumb\n.section .isr_vector,\"a\"\n.word 0x20020000\n.word 0x08000009\n"
                   ".section .far,\"aw\"\n.word 1\n")
    (tmp_path / "far.ld").write_text(f"SECTIONS {{ . = 0x08000000; .isr_vector : {{ *(.isr_vector) }} "
                                     f". = {address:#x}; .far : {{ *(.far) }} }}\n")
    subprocess.run(["arm-none-eabi-as", "-o", str(tmp_path / "far.o"), str(src)], check=True)
    subprocess.run(["arm-none-eabi-ld", "-T", str(tmp_path / "far.ld"), "-o", str(tmp_path / "far.elf"),
                    str(tmp_path / "far.o")], check=True)
    return tmp_path / "far.elf"
