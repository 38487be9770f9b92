"""tools/st_examples.py, the conformance suite, on projects of ST's shape built in the test: an
STM32CubeIDE `.project` linking the HAL sources the repo vendors (ST's examples link theirs the
same way, PARENT-n-PROJECT_LOC) and a `.cproject` whose Debug configuration gives the defines,
include paths and linker script; built by the suite's generic builder, run with `hilbench chip
run` and judged by rules of tools/st_examples.toml's form."""

from __future__ import annotations

import importlib.util
import shutil
import sys
from pathlib import Path

import pytest

pytest.importorskip("unicorn")

from tests.support.chip_programs import (CONF_DIR, DEVICE, HAL, HAL_MODULES, LINKER_SCRIPT, PROGRAMS, TP,   # noqa: E402
                                         needs_arm_gcc)

pytestmark = [needs_arm_gcc, pytest.mark.slow]
ROOT = Path(__file__).resolve().parents[2]


def _suite():
    spec = importlib.util.spec_from_file_location("st_examples", ROOT / "tools/st_examples.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["st_examples"] = module
    spec.loader.exec_module(module)
    return module


def _project(src: Path, example: str, program: str) -> None:
    """An example folder as STM32CubeIDE leaves it: Src/ beside STM32CubeIDE/ with .project, .cproject
    and the linker script; the HAL linked by relative PARENT-n-PROJECT_LOC paths where it can be."""
    ex = src / example
    cide = ex / "STM32CubeIDE"
    (ex / "Src").mkdir(parents=True)
    cide.mkdir()
    shutil.copy(PROGRAMS / f"{program}.c", ex / "Src/main.c")
    shutil.copy(PROGRAMS / "common.c", ex / "Src/common.c")
    shutil.copy(LINKER_SCRIPT, cide / "STM32F446RETX_FLASH.ld")
    startup = cide / "Application/Startup"
    startup.mkdir(parents=True)
    shutil.copy(DEVICE / "Source/Templates/gcc/startup_stm32f446xx.s", startup / "startup_stm32f446xx.s")
    links = [("Application/User/main.c", "PARENT-1-PROJECT_LOC/Src/main.c"),
             ("Application/User/common.c", "PARENT-1-PROJECT_LOC/Src/common.c"),
             ("Drivers/CMSIS/system_stm32f4xx.c", str(DEVICE / "Source/Templates/system_stm32f4xx.c"))]
    links += [(f"Drivers/HAL/stm32f4xx_hal{m}.c", str(HAL / f"Src/stm32f4xx_hal{m}.c")) for m in HAL_MODULES]
    (cide / ".project").write_text(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?><projectDescription><name>x</name><linkedResources>"
        + "".join(f"<link><name>{n}</name><type>1</type><locationURI>{u}</locationURI></link>" for n, u in links)
        + "</linkedResources></projectDescription>")
    includes = [f"../../Src", str(PROGRAMS), str(CONF_DIR), str(HAL / "Inc"), str(DEVICE / "Include"),
                str(TP / "CMSIS_5/CMSIS/Core/Include")]
    option = ("<option superClass=\"com.st.stm32cube.ide.mcu.gnu.managedbuild.tool.c.compiler.option.{}\">{}</option>")
    (cide / ".cproject").write_text(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?><cproject><storageModule><cconfiguration id=\"x.debug.1\">"
        + option.format("definedsymbols", "".join(f"<listOptionValue value=\"{d}\"/>" for d in
                                                   ("STM32F446xx", "USE_HAL_DRIVER")))
        + option.format("includepaths", "".join(f"<listOptionValue value=\"{i}\"/>" for i in includes))
        + "<option superClass=\"com.st.stm32cube.ide.mcu.gnu.managedbuild.tool.c.linker.option.script\" "
          "value=\"${workspace_loc:/${ProjName}/STM32F446RETX_FLASH.ld}\"/>"
        + "</cconfiguration></storageModule></cproject>")


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    suite = _suite()
    work = tmp_path_factory.mktemp("st_examples")
    src = work / "src"
    for name, program in (("Blink", "blink"), ("Printf", "printf"), ("Fault", "fault")):
        _project(src, f"Projects/STM32446E-Nucleo/Examples/Shape/{name}", program)
    cache = work / "objcache"
    cache.mkdir()
    return suite, src, work, cache


@pytest.mark.parametrize("name, rule, result, detail", [
    ("Blink", {"toggles": {"LD2": 10}}, "pass", ""),
    ("Blink", {"toggles": {"LD2": 1000}}, "fail", "LD2 toggled"),
    ("Blink", {"on": ["LD2"], "off": ["PA6"], "pins": ["PA6"], "presses": []}, "fail", "LD2 not on"),
    ("Printf", {"console": "UART Printf Example"}, "pass", ""),
    ("Printf", {"console": "Hello"}, "fail", "console lacks 'Hello'"),
    ("Fault", {"on": ["LD2"]}, "fault", "HardFault (escalated from BusFault"),
    ("Fault", {"needs": "a second board"}, "needs-other", "a second board"),
])
def test_a_project_of_st_s_shape_is_built_run_and_judged(built, name, rule, result, detail):
    suite, src, work, cache = built
    example = f"Projects/STM32446E-Nucleo/Examples/Shape/{name}"
    outcome = suite.run_one(example, src, work, cache, {example: rule}, timeout_s=120)
    assert (outcome.result, outcome.board) == (result, "nucleo-f446re"), outcome.detail
    assert detail in outcome.detail
    assert suite.examples_in(src) == sorted(f"Projects/STM32446E-Nucleo/Examples/Shape/{n}"
                                            for n in ("Blink", "Fault", "Printf"))


def test_a_source_that_does_not_compile_is_a_build_error(built):
    suite, src, work, cache = built
    example = "Projects/STM32446E-Nucleo/Examples/Shape/Broken"
    _project(src, example, "blink")
    (src / example / "Src/main.c").write_text("int main(void) { return undefined_thing; }\n")
    outcome = suite.run_one(example, src, work, cache, {}, timeout_s=120)
    assert outcome.result == "build-error" and "undefined_thing" in outcome.detail


def test_the_judge_table_names_only_examples_that_exist_and_known_criteria():
    import tomllib

    table = tomllib.loads((ROOT / "tools/st_examples.toml").read_text())["example"]
    known = {"on", "off", "toggles", "toggles_max", "console", "pins", "presses", "needs"}
    for example, rule in table.items():
        assert example.split("/")[1] in _suite().BOARD_FOLDERS, example
        assert set(rule) <= known, (example, set(rule) - known)


def test_bad_mirrors_exit_2(tmp_path, capsys):
    assert _suite().main(["--mirrors", str(tmp_path), "--work", str(tmp_path / "w")]) == 2
    assert "no STMicroelectronics+STM32CubeF4/repo there" in capsys.readouterr().err
