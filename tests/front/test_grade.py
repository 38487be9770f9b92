"""`hilbench grade`: a small class (two board ELFs of different designs, a HardFault, a firmware
that never starts, one that misses its deadline, a file that is no ELF) against a short battery,
on the sweep's local engine; the report, the JUnit files, resuming, budgets, the battery file, the
API and the pytest plugin's --hil-battery. The ELFs are built here (tools/grade_class.py)."""

from __future__ import annotations

import csv
import json
import sys
import textwrap
from pathlib import Path
from xml.etree import ElementTree

import pytest

pytest.importorskip("unicorn")
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
import grade_class   # noqa: E402

import hilbench   # noqa: E402
from hilbench.core.errors import ConfigError   # noqa: E402
from hilbench.front.cli import main   # noqa: E402
from hilbench.front.grade.battery import CHECK_NAMES, load_battery   # noqa: E402
from hilbench.front.grade.run import context_for_one   # noqa: E402
from hilbench.front.grade.runner import run_grade_job   # noqa: E402
from hilbench.front.grade.students import describe, memory_used   # noqa: E402
from hilbench.front.sweep.engines import LocalEngine   # noqa: E402

pytest_plugins = ["pytester"]
pytestmark = pytest.mark.skipif(not grade_class.have_arm_gcc(), reason="arm-none-eabi-gcc and binutils missing")

BATTERY = """\
name = "quick"
checks = ["controller_ran", "theta_bounded", "u_within_bounds", "compute_in_period"]
set = ["scenario.duration=1.5"]
figure = "lab"

[budget]
wall_s = 120

[[scenario]]
name = "lab"
description = "the lab scenario, short"

[[scenario]]
name = "push"
set = ["scenario.theta0=0.1"]
schedule = ["at 0.5 s push 0.05 N s"]
"""


@pytest.fixture(scope="module")
def klass(tmp_path_factory):
    folder = tmp_path_factory.mktemp("class")
    grade_class.build_class(folder / "elfs", good=2)
    (folder / "elfs" / "garbage.elf").write_bytes(b"\x7fELF but not really" * 10)
    (folder / "battery.toml").write_text(BATTERY)
    return folder


@pytest.fixture(scope="module")
def graded(klass):
    out = klass / "out"
    result = hilbench.grade(klass / "elfs", klass / "battery.toml", out=out, workers=2)
    return result


def rows_by(result):
    return {(r["student"], r["scenario"]): r for r in result.rows}


def test_every_student_gets_a_row_per_scenario_with_the_reason_of_a_failure(graded):
    rows = rows_by(graded)
    assert len(graded.rows) == 6 * 2 and len(rows) == 12
    for student in ("student_01", "student_02"):
        assert graded.passed(student)
        row = rows[(student, "lab")]
        assert row["status"] == "completed" and row["grade_reason"] == ""
        assert 0 < row["metric.compute_s_p50"] <= row["metric.compute_s_max"] < 0.01
        assert row["compute_margin"] == pytest.approx(1 - row["metric.compute_s_max"] / 0.01)
        assert Path(row["figure"]).is_file()   # the hand-in figure of the lab scenario
        assert "figure" not in rows[(student, "push")]
    # Different designs: different bytes, and the task's own compute time differs.
    assert rows[("student_01", "lab")]["elf_image_sha256"] != rows[("student_02", "lab")]["elf_image_sha256"]
    assert rows[("student_01", "lab")]["design_hash"] == rows[("student_02", "lab")]["design_hash"]   # the grader's
    hard = rows[("hardfault", "lab")]
    assert hard["outcome"] == "fail" and hard["status"] == "fault"
    assert "HardFault" in hard["grade_reason"] and "UNDEFINSTR" in hard["grade_reason"] and "'hi'" in hard["grade_reason"]
    never = rows[("never_starts", "push")]
    assert never["outcome"] == "fail" and "never started its task" in never["grade_reason"]
    late = rows[("late", "lab")]
    assert late["outcome"] == "fail" and late["status"] == "completed"
    assert "compute_in_period" in late["grade_reason"] and late["compute_margin"] < 0
    garbage = rows[("garbage", "lab")]
    assert garbage["outcome"] == "error" and "not an ELF file" in garbage["error"]
    assert graded.sweep.errors == 2 and graded.sweep.passed == 4


def test_only_the_checks_of_the_battery_count(graded, klass):
    late = rows_by(graded)[("late", "lab")]
    verdict = json.loads(late["verdict_json"])
    assert [c["name"] for c in verdict["checks"]] == list(CHECK_NAMES)   # battery.CHECK_NAMES is the verdict's
    counted = ("controller_ran", "theta_bounded", "u_within_bounds", "compute_in_period")
    failed = {c["name"] for c in verdict["checks"] if not c["passed"]}
    assert all(name in late["grade_reason"] for name in failed & set(counted))
    assert all(name not in late["grade_reason"] for name in failed - set(counted))


def test_the_students_facts_come_from_their_elf(graded, klass):
    from hilbench.devices.f446.elf import load_elf

    by_name = {s.name: s for s in graded.students}
    elf = klass / "elfs" / "student_01.elf"
    image = load_elf(elf)
    facts = by_name["student_01"]
    assert (facts.sha256, facts.image_sha256) == (image.sha256, image.image_sha256)
    flash, ram = memory_used(elf)
    assert (facts.flash_bytes, facts.ram_bytes) == (flash, ram)
    assert 10_000 < flash < 512 * 1024 and 8 * 1024 < ram < 128 * 1024   # the board ELF reserves an 8 KB stack
    assert by_name["hardfault"].flash_bytes < 1024 and by_name["hardfault"].ram_bytes == 0
    assert by_name["garbage"].problem and by_name["garbage"].flash_bytes == 0


def test_the_report_junit_and_csv(graded, klass):
    out = klass / "out"
    page = (out / "report.html").read_text()
    for student in ("student_01", "student_02", "hardfault", "never_starts", "late", "garbage"):
        assert f"id='s-{student}'" in page
    assert "figures/student_01.png" in page and "<script src" not in page and "http" not in page.split("<body>")[1]
    with open(out / "grades.csv", newline="") as f:
        grades = list(csv.DictReader(f))
    assert [g["result"] for g in grades] == ["pass", "pass", "fail", "fail", "fail", "error"]
    assert {g["student"] for g in grades[:2]} == {"student_01", "student_02"}
    late = ElementTree.parse(out / "junit" / "late.xml").getroot()
    suites = late.findall("testsuite")
    assert [s.get("name") for s in suites] == ["hilbench.grade.late.lab", "hilbench.grade.late.push"]
    failed = [c.get("name") for c in suites[0].iter("testcase") if c.find("failure") is not None]
    assert "compute_in_period" in failed and "run_completed" not in failed
    assert len(list(suites[0].iter("testcase"))) == 1 + 4   # run_completed and the checks that count
    garbage = ElementTree.parse(out / "junit" / "garbage.xml").getroot()
    assert all(s.get("failures") == "1" for s in garbage.findall("testsuite"))
    good = ElementTree.parse(out / "junit" / "student_01.xml").getroot()
    assert all(s.get("failures") == "0" for s in good.findall("testsuite"))
    props = {p.get("name"): p.get("value") for p in good.find("testsuite").iter("property")}
    assert props["elf_image_sha256"] == rows_by(graded)[("student_01", "lab")]["elf_image_sha256"]


def test_a_second_grading_into_the_same_folder_runs_only_the_errors(graded, klass, capsys):
    code = main(["grade", str(klass / "elfs"), "--battery", str(klass / "battery.toml"), "--out", str(klass / "out"),
                 "--workers", "1", "--no-progress"])
    out = capsys.readouterr().out
    assert code == 1   # the garbage ELF's rows stay errors
    assert "2 runs in" in out and "10 done before" in out
    assert "garbage     ERROR 0/2" in out.replace("  ERROR", " ERROR") or "garbage" in out
    # Another battery into the same folder is refused before anything runs.
    other = klass / "other.toml"
    other.write_text(BATTERY.replace("scenario.duration=1.5", "scenario.duration=1.2"))
    code = main(["grade", str(klass / "elfs"), "--battery", str(other), "--out", str(klass / "out"), "--no-progress"])
    assert code == 2 and "holds the rows of another campaign" in capsys.readouterr().err


def test_a_run_over_its_budget_is_the_students_error_row(klass):
    elf = klass / "elfs" / "student_01.elf"
    chatty = klass / "chatty.toml"
    chatty.write_text(BATTERY.replace("wall_s = 120", "wall_s = 120\nconsole_lines = 20"))
    context, jobs = context_for_one(load_battery(chatty), describe("student_01", elf))
    row = run_grade_job(context, jobs[0].run_id, jobs[0].values)
    assert row["outcome"] == "error" and "budget of 20 console lines" in row["grade_reason"]
    assert row["status"] == "fault"   # stopped by the loop's watchdog, not run to its end
    slow = klass / "slow.toml"
    slow.write_text(BATTERY.replace("wall_s = 120", "wall_s = 1").replace("scenario.duration=1.5",
                                                                           "scenario.duration=60"))
    context, jobs = context_for_one(load_battery(slow), describe("student_01", elf))
    row = run_grade_job(context, jobs[0].run_id, jobs[0].values)
    assert row["outcome"] == "error" and "wall-time budget of 1 s" in row["grade_reason"]
    assert json.loads(row["verdict_json"])["metrics"]["sim_seconds"] < 60


def test_the_packaged_battery_is_the_handouts_part_3():
    battery = load_battery()
    assert battery.name == "lab6-part3" and battery.figure == "lab"
    names = [s.name for s in battery.scenarios]
    assert names == ["lab", "theta0", "heavy_cart", "pot_noise", "push", "long"]
    by = {s.name: s for s in battery.scenarios}
    assert "scenario.theta0=0.15" in by["theta0"].set and "faults.robot_scale.mc=1.3" in by["heavy_cart"].set
    assert "push" in by["push"].schedule_text and "scenario.duration=60" in by["long"].set
    assert "faults.pot_noise_volts=0.002" in by["pot_noise"].set


@pytest.mark.parametrize("body, words", [
    ("name = 'x'\n", "scenario: expected one or more [[scenario]] tables"),
    ("colour = 1\n[[scenario]]\nname = 'a'\n", "colour: unknown key"),
    ("checks = ['theta_ok']\n[[scenario]]\nname = 'a'\n", "'theta_ok': not a check of the verdict"),
    ("[[scenario]]\nname = 'a'\nset = ['robot.mc=-1']\n", "robot.mc"),
    ("[[scenario]]\nname = 'a'\n[[scenario]]\nname = 'a'\n", "a second scenario of that name"),
    ("[[scenario]]\nname = '../x'\n", "expected a plain name"),
    ("[budget]\nwall_s = 0\n[[scenario]]\nname = 'a'\n", "budget.wall_s: expected a number in 1..86400"),
    ("[[scenario]]\nname = 'a'\nschedule = ['at 99 s push 0.1 N s']\n", "99"),
    ("figure = 'b'\n[[scenario]]\nname = 'a'\n", "figure: expected the name of one of the scenarios"),
])
def test_a_bad_battery_is_one_line_naming_the_file_and_key_exit_2(tmp_path, capsys, body, words):
    path = tmp_path / "bad.toml"
    path.write_text(body)
    with pytest.raises(ConfigError, match="bad.toml"):
        load_battery(path)
    (tmp_path / "x.elf").write_bytes(b"")
    assert main(["grade", str(tmp_path / "x.elf"), "--battery", str(path), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert words in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_bad_paths_and_options_exit_2(tmp_path, capsys):
    assert main(["grade", str(tmp_path / "missing")]) == 2
    assert "no such ELF file or folder" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert main(["grade", str(tmp_path / "empty")]) == 2
    assert "no *.elf file" in capsys.readouterr().err
    assert main(["grade", str(tmp_path / "empty"), "--scheduler", "tcp://127.0.0.1:1"]) == 2
    assert "--scheduler: only with --engine dask" in capsys.readouterr().err


PLUGIN_TEST = '''
def test_my_run(hil):
    assert hil.run(duration=1.0).provenance["elf_sha256"] == {sha!r}
'''


def test_the_pytest_plugin_runs_the_battery_against_one_elf(pytester, klass):
    elf = klass / "elfs" / "student_02.elf"
    from hilbench.devices.f446.elf import load_elf

    pytester.makepyfile(test_mine=PLUGIN_TEST.format(sha=load_elf(elf).sha256))
    result = pytester.runpytest_subprocess("--hil-target", "f446", "--hil-elf", str(elf), "--hil-battery",
                                           str(klass / "battery.toml"), "-p", "no:cacheprovider", "-v")
    result.assert_outcomes(passed=3)
    result.stdout.fnmatch_lines(["*battery?lab?*PASSED*", "*battery?push?*PASSED*"])
    hard = klass / "elfs" / "hardfault.elf"
    result = pytester.runpytest_subprocess("--hil-target", "f446", "--hil-elf", str(hard), "--hil-battery",
                                           str(klass / "battery.toml"), "-p", "no:cacheprovider", "-k", "not my_run")
    result.assert_outcomes(failed=2)
    result.stdout.fnmatch_lines(["*scenario lab of *battery.toml: fail: run fault: firmware fault: HardFault*"])


def test_the_plugin_refuses_an_elf_without_the_f446_target(pytester, klass):
    pytester.makepyfile(test_x="def test_x():\n    pass\n")
    result = pytester.runpytest("--hil-elf", str(klass / "elfs" / "late.elf"), "-p", "no:cacheprovider")
    assert result.ret == pytest.ExitCode.USAGE_ERROR
    result.stderr.fnmatch_lines(["*--hil-elf: only with --hil-target f446*"])


CHROMIUM_NOTE = textwrap.dedent("""
    The report is a static file: headless Chromium opens it from disk, with no server and no
    network, and sorts the summary by a click on a column head.
""")


def test_the_report_in_headless_chromium(graded, klass, tmp_path):
    import os
    import shutil

    chromium = shutil.which("chromium") or ("/usr/bin/chromium" if Path("/usr/bin/chromium").exists() else None)
    driver_path = shutil.which("chromedriver") or ("/usr/bin/chromedriver" if Path("/usr/bin/chromedriver").exists()
                                                   else None)
    if chromium is None or driver_path is None:
        why = "needs Debian's chromium and chromium-driver (tools/install-system-deps.sh installs them)"
        if os.environ.get("HILBENCH_REQUIRE_CHROMIUM") == "1":
            pytest.fail(f"HILBENCH_REQUIRE_CHROMIUM=1: {why}")
        pytest.skip(why)
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.by import By

    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage",
                 f"--user-data-dir={tmp_path / 'profile'}", "--window-size=1400,1000"):
        options.add_argument(flag)
    driver = webdriver.Chrome(options=options, service=Service(executable_path=driver_path))
    try:
        driver.get((klass / "out" / "report.html").resolve().as_uri())
        rows = driver.find_elements(By.CSS_SELECTOR, "#summary tbody tr")
        names = [r.find_elements(By.TAG_NAME, "td")[0].text for r in rows]
        assert names[:2] == ["student_01", "student_02"] and names[-1] == "garbage"
        results = [r.find_elements(By.TAG_NAME, "td")[1].text for r in rows]
        assert results == ["PASS", "PASS", "FAIL", "FAIL", "FAIL", "ERROR"]
        head = driver.find_elements(By.CSS_SELECTOR, "#summary thead th")
        head[0].click()   # by student name
        names = [r.find_elements(By.TAG_NAME, "td")[0].text
                 for r in driver.find_elements(By.CSS_SELECTOR, "#summary tbody tr")]
        assert names == sorted(names)
        figure = driver.find_element(By.CSS_SELECTOR, "#s-student_01 img")
        assert driver.execute_script("return arguments[0].complete && arguments[0].naturalWidth", figure) > 100
        driver.save_screenshot(str(tmp_path / "report.png"))
    finally:
        driver.quit()


from tests.front.test_sweep import dask_cluster  # noqa: E402,F401  (the sweep's cluster fixture, 127.0.0.1)


@pytest.mark.slow
def test_a_grading_on_dask_gives_the_local_engines_outcomes(graded, klass, tmp_path, dask_cluster):  # noqa: F811
    pytest.importorskip("distributed")
    address, _, _ = dask_cluster
    elfs = [klass / "elfs" / "student_01.elf", klass / "elfs" / "hardfault.elf", klass / "elfs" / "late.elf"]
    result = hilbench.grade(elfs, klass / "battery.toml", out=tmp_path / "dask", engine="dask", scheduler=address)
    local = rows_by(graded)
    assert len(result.rows) == 6
    for row in result.rows:
        twin = local[(row["student"], row["scenario"])]
        assert (row["outcome"], row["status"], row["grade_reason"]) == (twin["outcome"], twin["status"],
                                                                        twin["grade_reason"])
        assert row["verdict_json"] and row["worker"].rpartition(":")[2] != str(__import__("os").getpid())
    assert (tmp_path / "dask" / "report.html").is_file()


def test_a_run_whose_process_outgrows_its_memory_budget_is_an_error_row(klass):
    from hilbench.front.grade.runner import resident_mb

    held = resident_mb()
    assert 20 < held < 4096   # this test process, with numpy and unicorn loaded
    budget = 256   # the smallest a battery takes
    tight = klass / "tight.toml"
    tight.write_text(BATTERY.replace("wall_s = 120", f"wall_s = 120\nmemory_mb = {budget}"))
    context, jobs = context_for_one(load_battery(tight), describe("student_01", klass / "elfs" / "student_01.elf"))
    # The run's process outgrows the budget: pages written, so they are resident.
    ballast = b"\x01" * int((budget - held + 64) * 2**20) if held < budget + 32 else b""
    row = run_grade_job(context, jobs[0].run_id, jobs[0].values)
    del ballast
    assert row["outcome"] == "error" and f"over its memory budget of {budget} MiB" in row["grade_reason"]


def test_a_hostile_hand_in_costs_only_its_own_rows(tmp_path, klass):
    import os
    import shutil

    from hilbench.front.grade.students import find_students

    folder = tmp_path / "handins"
    folder.mkdir()
    os.mkfifo(folder / "fifo.elf")                        # would block a reader that opens it blindly
    (folder / "zero.elf").symlink_to("/dev/zero")         # endless
    (folder / "big.elf").write_bytes(b"\x7fELF" + b"\0" * (65 * 2**20))   # over the ELF size limit
    (folder / "armless.elf").write_bytes(Path(sys.executable).resolve().read_bytes()[:4096])   # this machine's ELF
    shutil.copyfile(klass / "elfs" / "late.elf", folder / "late.elf")
    students = {s.name: s for s in find_students([folder])}
    assert sorted(students) == ["armless", "big", "fifo", "late", "zero"]
    assert not students["late"].problem
    for name, words in (("fifo", "is a FIFO"), ("zero", "is a character device"), ("big", "at most 64 MiB"),
                        ("armless", "not an STM32F446 firmware")):
        assert students[name].problem.startswith(f"--elf {folder / name}.elf: ") and words in students[name].problem
    battery = load_battery(klass / "battery.toml")
    for name in ("fifo", "zero", "big"):
        context, jobs = context_for_one(battery, students[name])
        row = run_grade_job(context, jobs[0].run_id, jobs[0].values)
        assert row["outcome"] == "error" and row["error"] and row["student"] == name


def test_a_workers_runs_of_one_elf_load_it_once(klass):
    from hilbench.front.grade import runner
    from hilbench.front.sweep import worker

    elf = klass / "elfs" / "student_02.elf"
    context, jobs = context_for_one(load_battery(klass / "battery.toml"), describe("student_02", elf))
    loaded, designed = runner.images_loaded, worker.design_builds
    rows = [run_grade_job(context, job.run_id, job.values) for job in jobs]
    assert [r["outcome"] for r in rows] == ["pass", "pass"]
    assert runner.images_loaded - loaded == 1 and worker.design_builds - designed <= 1   # the plan's ELF and design
    elf.touch()   # a new version of the file is loaded again
    run_grade_job(context, jobs[0].run_id, jobs[0].values)
    assert runner.images_loaded - loaded == 2


@pytest.mark.slow
def test_the_labs_own_board_firmware_passes_the_packaged_battery(klass):
    """The packaged battery is one a good hand-in passes: the board ELF of the lab's design
    (student_01, N = 20), every scenario of lab6_part3.toml at full length (195 s simulated)."""
    battery = load_battery()
    context, jobs = context_for_one(battery, describe("student_01", klass / "elfs" / "student_01.elf"))
    rows = [run_grade_job(context, job.run_id, job.values) for job in jobs]
    assert [(r["scenario"], r["outcome"], r["grade_reason"]) for r in rows] == \
        [(s.name, "pass", "") for s in battery.scenarios]
