"""The built wheel, installed into a fresh venv outside the checkout (not editable), works:
`hilbench run` builds the C firmware from the sources it ships into the user cache folder (never
into site-packages), `--target qemu` where QEMU is installed, `fmu build`, and a pytest session
with the plugin (through its pytest11 entry point) including a `pytester` run.

One test, a few minutes at most (the install resolves numpy, scipy, rerun-sdk, matplotlib and
fmpy from the package index or pip's cache). It skips, saying why, only when those cannot be
had (no network and no cache); CI sets HILBENCH_REQUIRE_WHEEL=1 so that it never skips there.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
NOT_SOURCES = shutil.ignore_patterns(".git", ".venv", "build", "dist", "runs", "*.egg-info", "__pycache__",
                                     ".pytest_cache", ".hypothesis", "*.so", "*.fmu", "*.elf", "*.rrd")
UNREACHABLE = ("No matching distribution", "Could not find a version", "Failed to establish a new connection",
               "Temporary failure in name resolution", "Network is unreachable", "No route to host")

LAB_PYTESTER_TEST = '''
pytest_plugins = ["pytester"]


def test_a_user_test_file_run_by_pytester(pytester):
    pytester.makepyfile(test_user="""
        def test_lab(hil):
            hil.run(duration=2).assert_passed()
        """)
    pytester.runpytest("-q").assert_outcomes(passed=1)
'''


def _run(args: list[str], cwd: Path, env: dict[str, str], timeout: float = 300) -> subprocess.CompletedProcess[str]:
    return subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout,
                          stdin=subprocess.DEVNULL)


def _ok(done: subprocess.CompletedProcess[str], what: str) -> str:
    assert done.returncode == 0, f"{what} exited {done.returncode}:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done.stdout


def _skip_if_unreachable(done: subprocess.CompletedProcess[str], what: str) -> None:
    if done.returncode != 0 and any(s in done.stderr for s in UNREACHABLE) \
            and os.environ.get("HILBENCH_REQUIRE_WHEEL") != "1":
        pytest.skip(f"{what}: the package index cannot be reached and pip's cache lacks the packages "
                    f"({done.stderr.strip().splitlines()[-1]})")


def _site_files(venv: Path) -> set[str]:
    site = next((venv / "lib").glob("python3*/site-packages")) / "hilbench"
    return {str(p.relative_to(site)) for p in site.rglob("*") if p.is_file() and "__pycache__" not in p.parts}


@pytest.mark.slow
@pytest.mark.wheel
def test_wheel_installs_into_a_fresh_venv_and_runs(tmp_path):
    started = time.monotonic()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV", "HILBENCH_FIRMWARE_BUILD")}
    env["HILBENCH_CACHE_DIR"] = str(tmp_path / "cache")   # the user cache folder, here a temp one
    env["HILBENCH_RUNS_DIR"] = str(tmp_path / "runs")
    source = tmp_path / "src"   # build from a copy: pip builds in the tree, and the checkout stays clean
    shutil.copytree(ROOT, source, ignore=NOT_SOURCES)

    built = _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-v", "-w", str(tmp_path / "dist"), str(source)],
                 tmp_path, env)
    _skip_if_unreachable(built, "building the wheel (setuptools from the index)")
    _ok(built, "pip wheel")
    # -v shows the backend's warnings: no "`project.license` as a TOML table is deprecated" any more.
    warned = re.findall(r".*(?:is deprecated|DeprecationWarning).*", built.stdout + built.stderr)
    assert not warned, warned
    (wheel,) = (tmp_path / "dist").glob("hilbench-*.whl")

    venv = tmp_path / "venv"
    _ok(_run([sys.executable, "-m", "venv", str(venv)], tmp_path, env), "python -m venv")
    bin_dir = venv / "bin"
    installed = _run([str(bin_dir / "pip"), "install", "-q", f"{wheel}[pytest,fmu]"], tmp_path, env, timeout=600)
    _skip_if_unreachable(installed, "installing the wheel's dependencies")
    _ok(installed, "pip install the wheel")
    install_s = time.monotonic() - started
    before = _site_files(venv)
    assert any(f.startswith("_sources/firmware/") for f in before) and "py.typed" in before
    assert {"panel/static/panel.html", "panel/static/panel.js"} <= before   # run --panel serves them

    work = tmp_path / "work"   # outside the checkout: nothing of it is on the path
    work.mkdir()
    hilbench = str(bin_dir / "hilbench")
    out = _ok(_run([hilbench, "run", "--duration", "3"], work, env), "hilbench run")
    assert "controller c" in out and "verdict: PASS" in out and "recording written to" in out
    assert "site-packages" in _ok(_run([str(bin_dir / "python"), "-c", "import hilbench; print(hilbench.__file__)"],
                                       work, env), "import hilbench")
    assert any((tmp_path / "cache" / "firmware").rglob("libhilfw.so")), "the firmware was not built into the cache"

    if shutil.which("qemu-system-arm") and shutil.which("arm-none-eabi-gcc"):
        out = _ok(_run([hilbench, "run", "--target", "qemu", "--duration", "1", "--no-log"], work, env),
                  "hilbench run --target qemu")
        assert "qemu-system-arm" in out and "verdict:" in out
    _ok(_run([hilbench, "fmu", "build", "--out", str(work / "robot.fmu")], work, env), "hilbench fmu build")
    assert (work / "robot.fmu").is_file()

    # The pytest plugin through its entry point: a lab folder's tests, and a pytester session.
    _ok(_run([hilbench, "init", "lab"], work, env), "hilbench init")
    (work / "lab" / "tests" / "test_pytester.py").write_text(LAB_PYTESTER_TEST)
    out = _ok(_run([str(bin_dir / "python"), "-m", "pytest", "-q", "-p", "no:cacheprovider"], work / "lab", env),
              "pytest in the lab folder")
    assert "4 passed" in out

    # Reproducible firmware: the board ELF built from the wheel's sources into its cache is the
    # checkout's, byte for byte, so provenance's elf_sha256 compares across installs.
    if shutil.which("arm-none-eabi-gcc"):
        script = ("import hashlib; from hilbench.config import load_config; from hilbench.control import "
                  "design_from_config; from hilbench.devices.f446 import board_elf; c = load_config(); "
                  "print(hashlib.sha256(board_elf(c, design_from_config(c)).read_bytes()).hexdigest())")
        in_wheel = _ok(_run([str(bin_dir / "python"), "-c", script], work, env), "the board ELF from the wheel")
        checkout_env = {**{k: v for k, v in os.environ.items() if k != "HILBENCH_FIRMWARE_BUILD"},
                        "HILBENCH_CACHE_DIR": str(tmp_path / "checkout-cache")}
        in_checkout = _ok(_run([sys.executable, "-c", script], ROOT, checkout_env), "the board ELF from the checkout")
        assert in_wheel.split()[-1] == in_checkout.split()[-1]

    # Without its [pytest] extra, `hilbench init` says how to get pytest instead of "next: pytest".
    _ok(_run([str(bin_dir / "pip"), "uninstall", "-y", "-q", "pytest"], tmp_path, env), "pip uninstall pytest")
    out = _ok(_run([hilbench, "init", "lab-without-pytest"], work, env), "hilbench init without pytest")
    assert "pip install 'hilbench[pytest]'" in out

    assert _site_files(venv) == before, "something was written into site-packages"
    print(f"wheel build + venv + install: {install_s:.1f} s; whole test {time.monotonic() - started:.1f} s")
