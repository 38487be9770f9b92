"""The rerun recorder: what goes into a recording, the layout, refusal to overwrite, lazy import."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hilbench.front.assemble import DEFAULT_CONTROLLER, run_info, run_scenario
from hilbench.config import load_config
from hilbench.control import design_from_config
from hilbench.core.errors import RecordingError
from hilbench.record import replay, view
from hilbench.record.rerun_recorder import RerunRecorder, Viewer, build_blueprint, default_log_path, label


@pytest.fixture(scope="module")
def config():
    return load_config()


@pytest.fixture(scope="module")
def info(config):
    return run_info(config, design_from_config(config), "python", "emulated MCU")


@pytest.fixture(scope="module")
def recorded(tmp_path_factory, config):
    """One 3 s run recorded to rerun, with the live result to compare against."""
    path = tmp_path_factory.mktemp("rec") / "run.rrd"
    result = run_scenario(config, duration_s=3.0, recorders=[RerunRecorder(path)])
    return path, result, replay.read_recording(path)


def test_recording_holds_every_column_of_both_streams_bit_exact(recorded):
    _, result, rec = recorded
    for stream in ("plant", "mcu"):
        live = result.memory.columns(stream)
        assert list(rec.streams[stream]) == list(live)
        for name, values in live.items():
            assert np.array_equal(rec.streams[stream][name], values), (stream, name)


def test_static_run_info_rebuilds_the_config(recorded, config):
    _, result, rec = recorded
    assert rec.info["design_hash"] == result.design.design_hash
    assert rec.info["controller"] == DEFAULT_CONTROLLER
    assert rec.config is not None
    assert rec.config.controller == config.controller and rec.config.robot == config.robot
    assert rec.config.observer == config.observer and rec.config.scenario == config.scenario
    assert design_from_config(rec.config).design_hash == result.design.design_hash


def test_events_status_and_verdict_are_recorded(recorded):
    _, result, rec = recorded
    kinds = [e.kind for e in rec.events]
    assert kinds[:2] == ["start", "trigger"] and "stop" in kinds and kinds[-1] == "verdict"
    assert rec.status == "completed" and not rec.truncated
    assert rec.recorded_verdict == json.loads(json.dumps(result.verdict.to_dict(), default=float))


def test_estimation_error_compares_the_prediction_with_the_state_one_period_later(recorded):
    _, result, rec = recorded
    err = rec.extra["estimation_error"]
    mcu, plant = result.memory.columns("mcu"), result.memory.columns("plant")
    assert set(err) == {"t", "v", "omega", "x", "theta", "current"}
    # every tick but the last (its t + T is past the end of the run) has its error
    assert np.array_equal(err["t"], mcu["t"][:-1])
    steps = np.rint((mcu["t"][:-1] + 0.01) / 0.001).astype(int)
    assert np.allclose(err["theta"], mcu["mu_theta"][:-1] - plant["theta"][steps], rtol=0, atol=1e-15)
    settled = err["t"] > 1.0
    assert np.sqrt(np.mean(err["x"][settled] ** 2)) < 1e-3   # the observer tracks the cart to < 1 mm


def test_converter_codes_are_recorded_as_the_mcu_quantises_them(recorded, config):
    _, result, rec = recorded
    from hilbench.devices.mcu.peripherals import PeripheralModel, Registers

    codes, plant = rec.extra["codes"], result.memory.columns("plant")
    model, regs = PeripheralModel(config.sensors), Registers()
    for i in (0, 500, 1500, 2999):
        model.latch(regs, int(plant["encoder_count"][i]), float(plant["pot_volts"][i]), True)
        assert codes["adc_code"][i] == regs.adc_dr
    assert np.allclose(codes["dac_code"] / 4095 * 3.3, plant["dac_volts"], atol=1e-12)


def test_new_loop_columns_flow_into_the_recording(tmp_path, info):
    """A column the recorder has never heard of (e.g. loop lateness) is recorded like any other."""
    path = tmp_path / "extra.rrd"
    rec = RerunRecorder(path)
    rec.open(info)
    t = np.arange(0, 200) * 0.001
    lateness = np.linspace(0, 1e-4, t.size)
    rec.record_block("plant", {"t": t, "theta": np.sin(t), "loop_lateness_s": lateness})
    rec.record_block("mcu", {"t": t[::10], "compute_s": np.full(20, 1e-3)})
    rec.event(0.1, "fault", "something")
    rec.close("fault")
    back = replay.read_recording(path)
    assert np.array_equal(back.streams["plant"]["loop_lateness_s"], lateness)
    assert np.array_equal(back.streams["plant"]["t"], t)
    assert back.status == "fault" and back.events[-1].message == "something"


def test_blueprint_names_panels_with_units_and_places_new_columns():
    streams = {"plant": ("t", "theta", "v", "v_ref", "u_volts", "loop_lateness_s", "mystery"),
               "mcu": ("t", "compute_s", "qp_iterations", "mu_theta", "overruns")}
    grid = build_blueprint(None, streams).root_container
    panels = {v.name: list(v.contents) for v in grid.contents if hasattr(v, "contents")}
    assert panels["Pendulum angle θ [rad]"] == ["/plant/theta"]
    assert panels["Cart velocity v vs reference v* [m/s]"] == ["/plant/v", "/plant/v_ref"]
    volts = next(n for n in panels if n.startswith("Armature voltage u [V]"))
    assert "-12" in volts and panels[volts] == ["/plant/u_volts", "/limits/u_min_volts", "/limits/u_max_volts"]
    assert "Pendulum rate ω [rad/s]" in panels   # every state has a panel
    assert panels["Timing: MPC compute time [s]"] == ["/mcu/compute_s", "/mcu/overruns", "/plant/loop_lateness_s"]
    assert panels["Estimation error μ(k+1|k) − state(t+T) [state units]"] == ["/estimation_error/theta"]
    assert panels["Other signals"] == ["/plant/mystery"]
    assert label("theta") == "θ [rad]" and label("loop_lateness_s") == "loop_lateness_s [s]"


def test_refuses_to_overwrite_a_recording_unless_asked(tmp_path):
    path = tmp_path / "old.rrd"
    path.write_bytes(b"precious")
    with pytest.raises(RecordingError, match="already exists"):
        RerunRecorder(path)
    assert path.read_bytes() == b"precious"
    RerunRecorder(path, overwrite=True)   # allowed; nothing is written until open


def test_unwritable_recording_path_is_a_clear_error(tmp_path, info):
    blocker = tmp_path / "a_file"
    blocker.write_text("x")
    rec = RerunRecorder(blocker / "sub" / "run.rrd")
    with pytest.raises(RecordingError, match="cannot write the recording"):
        rec.open(info)
    rec.close("fault")   # safe after a failed open


def test_default_log_path_is_timestamped_and_never_reuses_a_name(tmp_path, monkeypatch):
    first = default_log_path("type1 dc", tmp_path, now=0.0)
    assert first.name == "19700101T000000Z-type1_dc.rrd"
    first.write_bytes(b"")
    assert default_log_path("type1 dc", tmp_path, now=0.0).name == "19700101T000000Z-type1_dc-2.rrd"
    monkeypatch.setenv("HILBENCH_RUNS_DIR", str(tmp_path / "elsewhere"))
    assert default_log_path("x", now=0.0).parent == tmp_path / "elsewhere"
    monkeypatch.delenv("HILBENCH_RUNS_DIR")
    assert default_log_path("x", now=0.0).parent == Path("runs")


def test_rerun_is_not_imported_without_a_recording():
    code = ("import sys; from hilbench.front.cli import main; rc = main(['run', '--no-log', '--duration', '0.2']); "
            "print('RERUN', 'rerun' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert "RERUN False" in out.stdout, out.stdout + out.stderr


def test_viewer_always_binds_loopback_and_picks_mode_from_display():
    assert Viewer.mode_for_display({"DISPLAY": ":0"}) == "native"
    assert Viewer.mode_for_display({}) == "web"
    for mode in ("native", "web"):
        cmd = Viewer.command(mode, 1234, 5678 if mode == "web" else None, ["x.rrd"])
        assert cmd[cmd.index("--bind") + 1] == "127.0.0.1"
    web = Viewer.command("web", 1234, 5678)
    assert "--serve-web" in web and web[web.index("--web-viewer-port") + 1] == "5678"


def test_web_viewer_serves_a_recording_on_loopback_and_stops(recorded):
    path, _, _ = recorded
    viewer = view.view(path, mode="web")
    try:
        assert viewer.web_url.startswith("http://127.0.0.1:")
        listening = Path("/proc/net/tcp").read_text()
        port_hex = f"{viewer.web_port:04X}"
        rows = [line.split() for line in listening.splitlines()[1:]]
        local = [r[1] for r in rows if r[1].endswith(":" + port_hex) and r[3] == "0A"]
        assert local and all(addr.startswith("0100007F") for addr in local)   # 127.0.0.1 only
    finally:
        viewer.stop()
    assert viewer.process.poll() is not None


@pytest.mark.slow
def test_run_view_streams_live_to_a_loopback_web_viewer_and_stops_it_on_ctrl_c(tmp_path):
    import os
    import signal
    import time

    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    proc = subprocess.Popen([sys.executable, "-m", "hilbench", "run", "--duration", "0.5", "--view",
                             "--log", str(tmp_path / "live.rrd")], cwd=tmp_path, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lines = []
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            lines.append(line)
            if "press Ctrl-C" in line:
                break
        text = "".join(lines)
        assert "viewer: http://127.0.0.1:" in text and "viewer still serving at http://127.0.0.1:" in text, text
        port = int(text.split("viewer: http://127.0.0.1:")[1].split("/")[0])
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    # 0.5 s is too short to judge settling (theta_settled: SKIP), so the verdict passes; Ctrl-C
    # only stopped the viewer, the exit code is the verdict's.
    assert proc.returncode == 0 and "Traceback" not in err
    import socket

    with socket.socket() as probe:   # the viewer we started is gone with its port
        assert probe.connect_ex(("127.0.0.1", port)) != 0
    assert replay.read_recording(tmp_path / "live.rrd").status == "completed"


def test_recorded_config_round_trips_through_parse_config_for_every_section(tmp_path):
    """Every key of the config, maps (the FMU plant's) included, comes back as it went in."""
    from hilbench.config import parse_config
    from hilbench.record.rerun_recorder import config_json

    config = load_config(overrides=["plant.map={theta=\"phi\"}", "plant.parameters={k=2.0, on=true}",
                                    "robot.J=0.01", "observer.Ro=[1e-6, 2e-6]"])
    info = run_info(config, design_from_config(config), "python", "emulated MCU")
    back = parse_config(json.loads(config_json(info)), "recorded")
    for section in ("robot", "controller", "observer", "sensors", "plant", "scenario", "verdict"):
        assert getattr(back, section) == getattr(config, section), section
    assert dict(back.plant.map) == {"theta": "phi"}


def test_an_exception_escaping_the_run_closes_the_recording_as_a_fault(tmp_path, config, monkeypatch):
    """A bug inside the loop must not leave a recording that claims to be complete."""
    from hilbench.loop import bench as bench_module
    from hilbench.loop.compiled import CompiledBench

    def broken_loop(self, *args, **kwargs):
        raise ZeroDivisionError("a bug in the loop")

    monkeypatch.setattr(bench_module.Bench, "_loop", broken_loop)
    monkeypatch.setattr(CompiledBench, "_loop", broken_loop)   # the default run's loop
    path = tmp_path / "bug.rrd"
    with pytest.raises(ZeroDivisionError):
        run_scenario(config, duration_s=0.5, recorders=[RerunRecorder(path)])
    rec = replay.read_recording(path)
    assert rec.status == "fault" and not rec.truncated
    assert any(e.kind == "fault" and "ZeroDivisionError" in e.message for e in rec.events)


def test_limit_lines_span_the_whole_run(recorded):
    import rerun.chunk as rc

    path, result, _ = recorded
    t_end = float(result.memory.columns("plant")["t"][-1])
    times = {}
    for chunk in rc.RrdReader(path).stream():
        if chunk.entity_path.startswith("/limits/") and not chunk.is_static:
            rb = chunk.to_record_batch()
            steps = rb.column("step").to_numpy(zero_copy_only=False)
            values = rb.column("Scalars:scalars").flatten().to_numpy(zero_copy_only=False)
            times.setdefault(chunk.entity_path, []).extend(zip(steps * 0.001, values))
    assert set(times) == {"/limits/u_min_volts", "/limits/u_max_volts"}
    for entity, points in times.items():
        ts = [p[0] for p in points]
        assert min(ts) == 0.0 and max(ts) == pytest.approx(t_end)
        assert {p[1] for p in points} == ({-12.0} if "min" in entity else {12.0})


def _viewer_of(bench_pid: int) -> int:
    """The pid of the rerun viewer the bench started (its only child)."""
    from tests.support.processes import children_of

    children = children_of(bench_pid)
    assert len(children) == 1, children
    return children.pop()


def _gone(pid: int, within_s: float) -> bool:
    import time

    deadline = time.monotonic() + within_s
    while time.monotonic() < deadline:
        try:
            with open(f"/proc/{pid}/stat", encoding="ascii") as f:
                if f.read().rsplit(")", 1)[1].split()[0] == "Z":
                    return True
        except FileNotFoundError:
            return True
        time.sleep(0.05)
    return False


@pytest.mark.parametrize("command", ["run", "replay"])
def test_a_web_viewer_dies_with_a_sigkilled_bench(tmp_path, recorded, command):
    """SIGKILL gives the bench no chance to stop its viewer: the kernel must (PR_SET_PDEATHSIG)."""
    import os
    import signal
    import time

    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    args = (["run", "--duration", "3000", "--view", "--log", str(tmp_path / "live.rrd")] if command == "run"
            else ["replay", str(recorded[0]), "--view"])
    proc = subprocess.Popen([sys.executable, "-m", "hilbench", *args], cwd=tmp_path, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    viewer_pid = None
    try:
        deadline = time.monotonic() + 120
        text = ""
        while time.monotonic() < deadline and "viewer: http://127.0.0.1:" not in text:
            line = proc.stdout.readline()
            if not line:
                break
            text += line
        assert "viewer: http://127.0.0.1:" in text, text
        port = int(text.split("viewer: http://127.0.0.1:")[1].split("/")[0])
        viewer_pid = _viewer_of(proc.pid)
        proc.kill()
        proc.wait(timeout=30)
        assert _gone(viewer_pid, 10.0), "the viewer outlived the SIGKILLed bench"
        import socket

        deadline = time.monotonic() + 10.0   # a killed process's other threads close its sockets a moment later
        while True:
            with socket.socket() as probe:
                if probe.connect_ex(("127.0.0.1", port)) != 0:
                    break
            assert time.monotonic() < deadline, f"127.0.0.1:{port} still listens after the viewer died"
            time.sleep(0.05)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stdout.close()
        if viewer_pid is not None and not _gone(viewer_pid, 0.0):
            os.kill(viewer_pid, signal.SIGKILL)   # the test must not leak it, even when it fails
