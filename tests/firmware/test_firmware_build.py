"""The firmware's builds: C unit tests under ASan/UBSan, and the STM32F446 ELF that must fit."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys

import pytest

from hilbench.devices.mcu.c_firmware import FIRMWARE_DIR


def make(target: str, build_dir, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run(["make", "-C", str(FIRMWARE_DIR), target, f"BUILD={build_dir}", f"PYTHON={sys.executable}",
                           *extra], capture_output=True, text=True, timeout=600)


@pytest.mark.slow
def test_unit_tests_pass_under_address_and_undefined_behaviour_sanitizers(tmp_path):
    done = make("test-sanitize", tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "-fsanitize=address,undefined" in done.stdout
    assert "firmware unit tests: all passed" in done.stdout


def test_host_library_builds_with_warnings_as_errors(tmp_path):
    done = make("host", tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "-Wall -Wextra -Werror" in done.stdout
    assert (tmp_path / "host" / "libhilfw.so").is_file()


arm = pytest.mark.skipif(shutil.which("arm-none-eabi-gcc") is None,
                         reason="arm-none-eabi-gcc not installed (Debian gcc-arm-none-eabi, libnewlib-arm-none-eabi; "
                                ".ci/run installs them)")


@arm
def test_stm32f446_elf_fits_and_prints_its_size(tmp_path):
    done = make("arm", tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    match = re.search(r"STM32F446 flash: (\d+) of 524288 bytes .*RAM: (\d+) of 131072 bytes", done.stdout)
    assert match, done.stdout
    flash, ram = int(match.group(1)), int(match.group(2))
    print(f"STM32F446 firmware: flash {flash} B, RAM {ram} B")
    assert 0 < flash <= 512 * 1024 and 0 < ram <= 128 * 1024
    assert (tmp_path / "arm" / "firmware.elf").is_file()
    # The vector table is at the start of flash: initial stack pointer at the top of RAM, reset in flash.
    nm = subprocess.run(["arm-none-eabi-nm", str(tmp_path / "arm" / "firmware.elf")], capture_output=True, text=True)
    symbols = {line.split()[-1]: line.split()[0] for line in nm.stdout.splitlines() if len(line.split()) == 3}
    assert int(symbols["vector_table"], 16) == 0x08000000
    assert int(symbols["_estack"], 16) == 0x20000000 + 128 * 1024
    # float32 throughout: no soft-float double arithmetic linked in (the M4F's FPU is single precision).
    assert not [s for s in symbols if s.startswith(("__aeabi_d", "__adddf3", "__muldf3", "__divdf3"))]
    # The reset handler turns the FPU on (CPACR CP10/CP11) before it branches to any C.
    dis = subprocess.run(["arm-none-eabi-objdump", "-d", "--disassemble=Reset_Handler",
                          str(tmp_path / "arm" / "firmware.elf")], capture_output=True, text=True).stdout
    body = dis[dis.index("<Reset_Handler>:"):]
    assert "0xf00000" in body and body.index("0xf00000") < body.index("<startup_c>")


@arm
def test_arm_build_fails_when_it_does_not_fit(tmp_path):
    done = make("arm", tmp_path, "FLASH_BYTES=4096")
    assert done.returncode != 0
    assert "does not fit the STM32F446" in done.stdout + done.stderr


@pytest.mark.slow
def test_general_inequality_build_passes_the_sanitizers_and_fits(tmp_path):
    """A header with MPC_N_INEQ > 0 compiles the dual path: unit tests under ASan/UBSan, and the ELF fits."""
    from hilbench.config import load_config
    from hilbench.control import design_from_config
    from hilbench.control.header import write_header

    config = load_config()
    header = write_header(config, design_from_config(config), tmp_path / "gen" / "mpc_params.h",
                          general_inequalities=True)
    assert "#define MPC_N_INEQ 40" in header.read_text()
    done = make("test-sanitize", tmp_path, f"PARAMS={header}")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "MPC_N_INEQ = 40" in done.stdout
    if shutil.which("arm-none-eabi-gcc") is not None:
        done = make("arm", tmp_path, f"PARAMS={header}")
        assert done.returncode == 0, done.stdout + done.stderr
        assert "STM32F446 flash:" in done.stdout


@arm
@pytest.mark.skipif(shutil.which("qemu-system-arm") is None, reason="qemu-system-arm not installed (Debian qemu-system-arm)")
def test_stm32f446_elf_boots_to_its_clock_setup_in_qemu(tmp_path):
    """Vector table, reset handler, .data/.bss init and the call to main work on a Cortex-M4F.

    QEMU's netduinoplus2 (an STM32F405: same core, a superset of the memory) models no RCC, so
    the firmware must end up waiting for the PLL in stm32_port_init, never in Default_Handler.
    (No float code runs before that loop: that the FPU is enabled first is checked on the
    reset handler's instructions in test_stm32f446_elf_fits_and_prints_its_size.)
    """
    import selectors
    import time

    done = make("arm", tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    elf = tmp_path / "arm" / "firmware.elf"
    nm = subprocess.run(["arm-none-eabi-nm", "-S", str(elf)], capture_output=True, text=True).stdout
    spans = {f[3]: (int(f[0], 16), int(f[0], 16) + int(f[1], 16)) for f in (line.split() for line in nm.splitlines())
             if len(f) == 4}
    proc = subprocess.Popen(["qemu-system-arm", "-M", "netduinoplus2", "-kernel", str(elf), "-display", "none",
                             "-serial", "null", "-monitor", "stdio"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, text=True, bufsize=1)
    sel = selectors.DefaultSelector()
    try:
        sel.register(proc.stdout, selectors.EVENT_READ)
        deadline = time.monotonic() + 30.0
        pc, sp = None, None
        while time.monotonic() < deadline:
            proc.stdin.write("info registers\n")
            proc.stdin.flush()
            text = ""
            while "R15=" not in text and sel.select(timeout=2.0):
                text += proc.stdout.readline()
            if "R15=" in text:
                pc = int(text.split("R15=")[1][:8], 16)
                sp = int(text.split("R13=")[1][:8], 16)
                lo, hi = spans["stm32_port_init"]
                if lo <= pc < hi:
                    break
                assert not spans["Default_Handler"][0] <= pc < spans["Default_Handler"][1], "the firmware faulted"
        lo, hi = spans["stm32_port_init"]
        assert pc is not None and lo <= pc < hi, f"PC {pc:#x} is not in stm32_port_init"
        assert 0x20000000 < sp <= 0x20000000 + 128 * 1024     # the stack is at the top of the F446's RAM
    finally:
        sel.close()
        proc.kill()
        proc.wait(timeout=10)
        proc.stdin.close()
        proc.stdout.close()


@arm
@pytest.mark.parametrize("horizon, general_inequalities", [(1, False), (20, False), (20, True), (100, False)])
def test_the_designs_memory_estimate_bounds_the_linkers_figures(tmp_path, horizon, general_inequalities):
    """`Design.firmware_memory` (what `design` prints and the fit check uses) is the linker's figure
    of `make -C firmware arm` rounded up by at most 3 KB, never below it."""
    from hilbench.config import load_config
    from hilbench.control import design_from_config
    from hilbench.control.header import write_header

    config = load_config(overrides=[f"controller.horizon={horizon}"])
    design = design_from_config(config)
    header = write_header(config, design, tmp_path / "gen" / "mpc_params.h", general_inequalities=general_inequalities)
    done = make("arm", tmp_path, f"PARAMS={header}")
    assert done.returncode == 0, done.stdout + done.stderr
    match = re.search(r"STM32F446 flash: (\d+) of 524288 bytes .*RAM: (\d+) of 131072 bytes", done.stdout)
    assert match, done.stdout
    flash, ram = int(match.group(1)), int(match.group(2))
    estimate = design.firmware_memory(general_inequalities)
    assert flash <= estimate.flash_bytes <= flash + 3 * 1024, (flash, estimate)
    assert ram <= estimate.ram_bytes <= ram + 3 * 1024, (ram, estimate)


@pytest.mark.slow
@arm
def test_hal_freertos_application_builds_from_the_vendored_sources(tmp_path):
    """`make hal`: the student-style firmware (ST HAL + FreeRTOS) links the project's own app and
    core (no copy of the controller) with only the vendored third-party files."""
    done = make("hal", tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    assert re.search(r"HAL \+ FreeRTOS firmware: flash \d+ of 524288 bytes", done.stdout), done.stdout
    for own in ("app/mpc_app.c", "core/mpc_core.c", "core/box_qp.c", "ports/hal_freertos/port_hal.c"):
        assert own in done.stdout
    assert "third_party/FreeRTOS-Kernel/portable/MemMang/heap_4.c" in done.stdout
    elf = tmp_path / "hal" / "firmware.elf"
    nm = subprocess.run(["arm-none-eabi-nm", str(elf)], capture_output=True, text=True)
    symbols = {line.split()[-1]: line.split()[0] for line in nm.stdout.splitlines() if len(line.split()) == 3}
    assert int(symbols["g_pfnVectors"], 16) == 0x08000000      # ST's startup: the vector table at flash start
    assert int(symbols["_estack"], 16) == 0x20000000 + 128 * 1024
    for name in ("HAL_TIM_Encoder_Start", "HAL_ADC_PollForConversion", "HAL_DAC_SetValue", "HAL_UART_Receive_IT",
                 "HAL_UART_Transmit_IT", "xTimerCreate", "xTimerPendFunctionCallFromISR", "pvPortMalloc",
                 "SVC_Handler", "PendSV_Handler", "mpc_app_tick", "mpc_predict"):
        assert name in symbols, name
    assert not [s for s in symbols if s.startswith(("__aeabi_d", "__adddf3", "__muldf3", "__divdf3"))]


def test_third_party_folder_has_each_vendors_licence():
    third_party = FIRMWARE_DIR / "third_party"
    for vendor, licence in (("stm32f4xx-hal-driver", "LICENSE.md"), ("cmsis-device-f4", "LICENSE.md"),
                            ("CMSIS_5", "LICENSE.txt"), ("FreeRTOS-Kernel", "LICENSE.md"), ("coremark", "LICENSE.md")):
        assert (third_party / vendor / licence).is_file(), f"{vendor}: {licence} missing"
        assert vendor in (third_party / "README.md").read_text()
