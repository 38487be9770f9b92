"""Command line: `hilbench run | replay | design | fmu build | fmu info | ports`. It only wires: parse
arguments, call assemble/design/replay, print.

Exit codes: 0 pass (or success), 1 a run that failed its verdict or ended in a fault,
2 bad usage, configuration or design input.
"""

from __future__ import annotations

import argparse
import signal
import sys
import time
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Iterator, Sequence

from hilbench.errors import ConfigError, DesignError, HilbenchError, RecordingError

if TYPE_CHECKING:   # pragma: no cover
    from hilbench.assemble import RunResult
    from hilbench.record.base import Recorder
    from hilbench.record.rerun_recorder import RerunRecorder, Viewer

EXIT_PASS, EXIT_FAIL, EXIT_USAGE = 0, 1, 2


def _add_config_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("config", nargs="?", help="bench TOML file (default: the packaged type1_dc.toml)")
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                        help="override one config value, e.g. --set controller.horizon=15 (repeatable)")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="hilbench", description="Hardware-in-the-loop bench for the embedded MPC lab.")
    sub = parser.add_subparsers(dest="command", required=True)

    run = sub.add_parser("run", help="run the scenario against the emulated MCU and print the verdict")
    _add_config_arguments(run)
    run.add_argument("--duration", type=float, metavar="S", help="simulated seconds (default: scenario.duration)")
    run.add_argument("--controller", default=None, help="which firmware runs: c (the C firmware, default) or python "
                     "(its Python oracle; --target emulated only)")
    run.add_argument("--json", metavar="PATH", help="write the verdict, checks and metrics as JSON")
    run.add_argument("--csv", metavar="PATH", help="write the plant signals as CSV")
    run.add_argument("--target", default=None, metavar="NAME",
                     help="where the firmware runs in lockstep: emulated (the emulated MCU in this process, default) "
                     "or qemu (the C firmware's ARM ELF in qemu-system-arm; instructions per step are reported)")
    run.add_argument("--loop", choices=("python", "compiled"), default=None,
                     help="who runs the lockstep tick loop: compiled (one C loop of plant, sensors, emulated MCU and "
                     "the C firmware; the default where it applies: native plant, --controller c, --target emulated, "
                     "no rig) or python (hilbench/loop/bench.py, every bench; the compiled core's oracle). "
                     "--loop compiled where it cannot apply exits 2 and says why")
    run.add_argument("--rig", metavar="TOML", help="run in real time against a board on this rig "
                     "(configs/rigs/*.toml) instead of the emulated MCU in lockstep")
    run.add_argument("--port", metavar="URL", action="append", help="the rig transport's port: /dev/ttyACM0, "
                     "socket://HOST:PORT, loop:// (NAME=URL if the rig has several transports; repeat for each)")
    log = run.add_mutually_exclusive_group()
    log.add_argument("--log", metavar="PATH", help="rerun recording to write (default: runs/<time>-<config>.rrd)")
    log.add_argument("--no-log", action="store_true", help="do not write a rerun recording")
    run.add_argument("--force", action="store_true", help="overwrite the --log file if it exists")
    run.add_argument("--view", action="store_true",
                     help="show the run live in the rerun viewer (native with a display, else web on 127.0.0.1)")

    replay = sub.add_parser("replay", help="summarise a recording, re-check its verdict, export or re-drive it")
    replay.add_argument("log", metavar="LOG.rrd", help="a recording written by `hilbench run`")
    replay.add_argument("--view", action="store_true", help="open it in the rerun viewer (bound to 127.0.0.1)")
    replay.add_argument("--csv", metavar="PATH", help="export the plant signals as CSV (as `run --csv`)")
    replay.add_argument("--mat", metavar="PATH", help="export a ControlDesk-like MAT capture (X time, Y signals)")
    replay.add_argument("--png", metavar="PATH", help="draw the state plots (like the handout's Figure 1)")
    replay.add_argument("--json", metavar="PATH", help="write the re-evaluated verdict as JSON")
    replay.add_argument("--redrive", action="store_true",
                        help="feed the recorded sensor stream to the current controller, compare its commands")
    replay.add_argument("--controller", default=None, help="firmware for --redrive (default: the recorded one)")
    replay.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                        help="for --redrive: override a value of the recorded config (repeatable)")
    replay.add_argument("--tolerance", type=float, default=1e-6, metavar="VOLTS",
                        help="--redrive fails when a command differs by more than this (default 1e-6 V)")

    ports = sub.add_parser("ports", help="list serial ports and say which answer the shim's hello")
    ports.add_argument("--probe", action="append", default=[], metavar="URL",
                       help="also probe this port or pyserial URL (ptys and sockets are not listed)")
    ports.add_argument("--baudrate", type=int, default=921600)
    ports.add_argument("--timeout", type=float, default=0.5, metavar="S", help="hello timeout per port [s]")

    design = sub.add_parser("design", help="design the observer and the MPC and print a summary")
    _add_config_arguments(design)
    design.add_argument("--out", metavar="PATH", help="write the design arrays to an .npz file")
    design.add_argument("--header", metavar="PATH", help="write the firmware's C header (mpc_params.h)")

    fmu = sub.add_parser("fmu", help="build the reference robot FMU, or describe any FMU")
    fmu_sub = fmu.add_subparsers(dest="fmu_command", required=True)
    build = fmu_sub.add_parser("build", help="compile an FMU source folder (default fmus/type1_dc) with gcc")
    build.add_argument("--fmi", type=int, choices=(2, 3), default=2, help="FMI version (default 2)")
    build.add_argument("--source", metavar="DIR", help="FMU source folder (default: fmus/type1_dc of this checkout)")
    build.add_argument("--out", metavar="PATH", help="the .fmu to write (default: build/fmu/<name>_fmi<N>.fmu)")
    info = fmu_sub.add_parser("info", help="print an FMU's variables, causality, units, FMI version, platforms")
    info.add_argument("path", help="the .fmu file (or an unzipped FMU folder)")
    info.add_argument("--config", help="check it as the plant of this bench TOML (default: the packaged type1_dc.toml)")
    info.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                      help="override one config value for the check, e.g. --set plant.map.theta=phi")
    from hilbench.sweep.command import add_parser as add_sweep_parser

    add_sweep_parser(sub)
    return parser


class _ProgressLine:
    """Shows progress on stderr once a run has taken more than a second."""

    def __init__(self) -> None:
        self.started = time.perf_counter()
        self.last = 0.0
        self.tty = sys.stderr.isatty()
        self.shown = False

    def __call__(self, t_s: float, duration_s: float) -> None:
        now = time.perf_counter()
        if now - self.started < 1.0 or now - self.last < (0.25 if self.tty else 2.0):
            return
        self.last = now
        self.shown = True
        end = "\r" if self.tty else "\n"
        print(f"  t = {t_s:6.2f} / {duration_s:.2f} s ({100 * t_s / duration_s:3.0f} %)", end=end, file=sys.stderr,
              flush=True)

    def done(self) -> None:
        if self.shown and self.tty:
            print(file=sys.stderr)


@contextmanager
def _sigterm_as_interrupt() -> Iterator[None]:
    """SIGTERM stops a run like Ctrl-C (the loop ends cleanly, the recording is closed as aborted).

    Both raise `Interrupted` (naming the signal), but not inside the recorders' `uninterrupted`
    sections (a block half delivered, a file half closed), where it is raised when the section
    ends, and not once the run is ending (stop phase, verdict, closing, printing the verdict),
    where it is only noted. An ignored SIGINT (a background job) stays ignored. The previous
    handlers come back afterwards.
    """
    from hilbench.record.interrupts import interrupt_handler

    previous = {sig: signal.getsignal(sig) for sig in (signal.SIGINT, signal.SIGTERM)}
    signal.signal(signal.SIGTERM, interrupt_handler)
    if previous[signal.SIGINT] is signal.default_int_handler:
        signal.signal(signal.SIGINT, interrupt_handler)
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def _recorders(args: argparse.Namespace,
               config_name: str) -> tuple[list[Recorder], RerunRecorder | None, Viewer | None]:
    """The rerun recorder (and viewer) `run` asked for; nothing is imported with --no-log."""
    if args.no_log and not args.view:
        return [], None, None
    from hilbench.record.rerun_recorder import RerunRecorder, Viewer, default_log_path

    path = Path(args.log) if args.log else default_log_path(config_name)
    if args.no_log:
        raise ConfigError("--view needs a recording; drop --no-log")
    recorder = RerunRecorder(path, overwrite=args.force)   # refuses an existing file before anything runs
    viewer = None
    if args.view:
        viewer = Viewer.start()
        recorder.viewer = viewer
        where = viewer.web_url if viewer.web_url else f"native viewer ({viewer.url})"
        print(f"viewer: {where}")
    return [recorder], recorder, viewer


def _cmd_run(args: argparse.Namespace) -> int:
    from hilbench.assemble import run_scenario
    from hilbench.config import load_config
    from hilbench.loop.compiled import LoopKind, choose_loop
    from hilbench.record import write_csv
    from hilbench.record.interrupts import run_scope
    from hilbench.targets import DEFAULT_TARGET, check_target, target_named

    config = load_config(args.config, args.overrides)
    if args.duration is not None and args.duration <= 0:
        raise ConfigError(f"--duration: expected seconds > 0, got {args.duration}")
    rig = None
    target_name = args.target or DEFAULT_TARGET
    controller = None
    if args.rig:
        if args.target is not None or args.controller is not None:
            raise ConfigError("--rig: the board runs its own firmware in real time; leave out --target and --controller")
        from hilbench.rig import load_rig
        rig = load_rig(args.rig, port=args.port)
    elif args.port:
        raise ConfigError("--port: only with --rig (the emulated MCU has no port)")
    else:
        controller = check_target(target_name, args.controller)
    loop = choose_loop(LoopKind(args.loop) if args.loop else None, config, controller or "board", rig,
                       target_name)   # exit 2 before anything runs
    progress = _ProgressLine()
    recorders, recorder, viewer = _recorders(args, config.name)
    if rig is None:
        print(f"hilbench run: {config.name} ({config.source}), controller {controller}, "
              f"{target_named(target_name).description}, lockstep ({loop.value} loop)")
    else:
        print(f"hilbench run: {config.name} ({config.source}), rig {rig.name} ({rig.source}), real time at "
              f"{1 / config.plant.dt:g} Hz")
    if recorder is not None:
        print(f"recording: {recorder.path}", flush=True)
    code = EXIT_FAIL
    try:
        # One run scope over the run and its report: once the loop is over, a Ctrl-C or SIGTERM
        # no longer changes the outcome; the verdict is printed and its exit code stands.
        with _sigterm_as_interrupt(), run_scope():
            result = run_scenario(config, controller=controller, duration_s=args.duration, progress=progress,
                                  rig=rig, recorders=recorders, target=target_name, loop=loop)
            progress.done()
            code = _report_run(args, result, recorder, write_csv)
        if viewer is not None:
            _keep_viewer(viewer)
    finally:
        # A web viewer is ours to end; a native window stays open for the user to close.
        if viewer is not None and viewer.mode == "web":
            viewer.stop()
    return code


def _report_run(args: argparse.Namespace, result: RunResult, recorder: RerunRecorder | None,
                write_csv: Callable[..., None]) -> int:
    """Print the verdict, write --json and --csv, then say what became of the recording."""
    for line in result.outcome.details:
        print(line)
    print(result.verdict.report())
    code = EXIT_PASS if result.verdict.passed else EXIT_FAIL
    failed = {failure.where: failure for failure in result.recording_failures}
    if recorder is not None and str(recorder.path) not in failed:
        print(f"recording written to {recorder.path} ({result.outcome.status}); "
              f"check it with `hilbench replay {recorder.path}`")
    if args.json:
        result.verdict.write_json(args.json)
        print(f"verdict written to {args.json}")
    if args.csv:
        write_csv(args.csv, result.memory.columns("plant"))
        print(f"signals written to {args.csv}")
    if failed:
        from hilbench.record.replay import describe_failure

        for failure in failed.values():
            print(f"hilbench run: error: {describe_failure(failure)}", file=sys.stderr, flush=True)
        code = EXIT_FAIL
    return code


def _keep_viewer(viewer: Viewer) -> None:
    """A web viewer lives in our process tree: serve until Ctrl-C. A native one stays open by itself."""
    if viewer.mode != "web":
        return
    try:
        with _sigterm_as_interrupt():
            print(f"viewer still serving at {viewer.web_url}; press Ctrl-C to stop it", flush=True)
            viewer.process.wait()
    except KeyboardInterrupt:
        pass
    finally:
        viewer.stop()


def _cmd_replay(args: argparse.Namespace) -> int:
    from hilbench.record import replay

    recording = replay.read_recording(args.log)
    print(replay.summary(recording))
    code = EXIT_PASS
    if recording.config is None:
        print(f"verdict: cannot re-evaluate ({recording.config_error})")
        code = EXIT_FAIL
    else:
        verdict = replay.reevaluate(recording)
        print(verdict.report())
        if recording.recorded_verdict is None:
            print("recorded verdict: none (the run did not finish); re-evaluated from the recorded signals")
        elif replay.same_verdict(recording.recorded_verdict, verdict):
            print(f"recorded verdict: {recording.recorded_verdict.get('verdict', '?').upper()}, the same")
        else:
            print(f"recorded verdict: {str(recording.recorded_verdict.get('verdict', '?')).upper()}, DIFFERENT "
                  f"from the re-evaluated one")
            code = EXIT_FAIL
        if not verdict.passed:
            code = EXIT_FAIL
        if args.json:
            verdict.write_json(args.json)
            print(f"verdict written to {args.json}")
    if args.csv:
        replay.export_csv(recording, args.csv)
        print(f"signals written to {args.csv}")
    if args.mat:
        name = replay.export_mat(recording, args.mat)
        print(f"ControlDesk-like capture written to {args.mat} (variable {name}: X time, Y signals)")
    if args.png:
        replay.export_png(recording, args.png)
        print(f"state plots written to {args.png}")
    if args.redrive:
        result = replay.redrive(recording, controller=args.controller, overrides=args.overrides)
        print(result.report())
        worst = max(result.max_dac_diff_volts, result.max_u_next_diff_volts)
        if result.plant_rows == 0:
            print("redrive: FAIL (the recording holds no sensor frames to redrive)")
            code = EXIT_FAIL
        elif worst > args.tolerance or result.ticks != result.recorded_ticks:
            print(f"redrive: FAIL (difference {worst:.3g} V > tolerance {args.tolerance:g} V or tick count differs)")
            code = EXIT_FAIL
        else:
            print(f"redrive: PASS (within {args.tolerance:g} V)")
    if args.view:
        viewer = replay.view(recording.path)
        print(f"viewer: {viewer.web_url or 'native viewer'}", flush=True)
        _keep_viewer(viewer)
    return code


def _cmd_design(args: argparse.Namespace) -> int:
    from hilbench.config import load_config
    from hilbench.design import design_from_config

    config = load_config(args.config, args.overrides)
    design = design_from_config(config)
    print(f"hilbench design: {config.name} ({config.source})")
    print(design.summary())
    if args.out:
        try:
            design.save_npz(args.out)
        except OSError as exc:
            raise HilbenchError(f"{args.out}: cannot write design ({exc.strerror})") from exc
        print(f"design arrays written to {args.out}")
    if args.header:
        from hilbench.design.header import write_header
        write_header(config, design, args.header)
        print(f"firmware header written to {args.header}")
    return EXIT_PASS


def _cmd_fmu(args: argparse.Namespace) -> int:
    if args.fmu_command == "info":
        from hilbench.config import load_config
        from hilbench.fmu.info import describe
        from hilbench.plants.fmu import check_fmu

        info = describe(args.path)
        print(info.report())
        # Would `[plant] kind = "fmu"` with the default map and the robot's parameters accept it?
        config = load_config(args.config, [*args.overrides, "plant.kind=fmu", f"plant.path={Path(args.path).resolve()}"])
        try:
            check_fmu(info, config)
            print(f"\n  as the bench plant: accepted ({config.name} config, plant.map and start values checked)")
        except ConfigError as exc:
            print(f"\n  as the bench plant: refused: {str(exc).removeprefix(f'{info.path}: ')}")
        return EXIT_PASS
    from hilbench.fmu.build import build_fmu, reference_source_dir

    source = Path(args.source) if args.source else reference_source_dir()
    out = Path(args.out) if args.out else Path("build") / "fmu" / f"{source.name}_fmi{args.fmi}.fmu"
    print(f"hilbench fmu build: FMI {args.fmi}.0 co-simulation FMU {build_fmu(source, args.fmi, out)} from {source}")
    return EXIT_PASS


def _cmd_ports(args: argparse.Namespace) -> int:
    from hilbench.io.ports import probe_ports

    for line in probe_ports(args.probe, args.baudrate, args.timeout):
        print(line)
    return EXIT_PASS


def _cmd_sweep(args: argparse.Namespace) -> int:
    from hilbench.sweep.command import cmd_sweep

    return cmd_sweep(args)


COMMANDS = {"run": _cmd_run, "replay": _cmd_replay, "design": _cmd_design, "fmu": _cmd_fmu, "ports": _cmd_ports,
            "sweep": _cmd_sweep}


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return COMMANDS[args.command](args)
    except (ConfigError, DesignError, RecordingError) as exc:
        print(f"hilbench {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except HilbenchError as exc:
        print(f"hilbench {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_FAIL
    except KeyboardInterrupt as exc:
        from hilbench.record.interrupts import interrupt_reason

        print(f"hilbench {args.command}: {interrupt_reason(exc)}", file=sys.stderr)
        return EXIT_FAIL
    except BrokenPipeError:
        # `hilbench replay LOG | head`: the reader left; say nothing more (stdout is gone).
        sys.stdout = None  # type: ignore[assignment]
        return EXIT_PASS


if __name__ == "__main__":
    sys.exit(main())
