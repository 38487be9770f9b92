"""Command line: `hilbench run | replay | design | fmu build | fmu info | ports | chip run`. It only wires: parse
arguments, call assemble/design/replay, print.

Exit codes: 0 pass (or success), 1 a run that failed its verdict or ended in a fault,
2 bad usage, configuration or design input, or an output file that cannot be written (checked
before any work; a write that fails later, e.g. on a full disk, also exits 2).
"""

from __future__ import annotations

import argparse
import errno
import json
import signal
import sys
import time
import warnings
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Iterator, Sequence, TextIO

from hilbench.core.errors import ConfigError, DesignError, HilbenchError, OutputError, RecordingError
from hilbench.core.outputs import check_writable

if TYPE_CHECKING:   # pragma: no cover
    from hilbench.front.plan import RunPlan
    from hilbench.front.assemble import RunResult
    from hilbench.record.base import Recorder
    from hilbench.record.rerun_recorder import RerunRecorder, Viewer

EXIT_PASS, EXIT_FAIL, EXIT_USAGE = 0, 1, 2


def _add_config_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("config", nargs="?", help="bench TOML file (default: the packaged type1_dc.toml)")
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                        help="override one config value, e.g. --set controller.horizon=15 (repeatable)")


EXIT_CODES = """exit codes:
  0  the verdict passed (or the command succeeded)
  1  the verdict failed, or a fault ended the run (firmware, transport, plant)
  2  bad usage or input, found before anything runs: config file or --set, design, target,
     controller, rig or a missing port, or an output path that cannot be written"""

MAIN_EXAMPLES = """examples:
  hilbench run                                  the lab scenario on the emulated MCU (C firmware)
  hilbench run --set controller.horizon=15      ... with one config value changed
  hilbench run --json - --no-log | jq .metrics  the verdict as JSON on stdout
  hilbench run --junit verdict.xml              each check as a JUnit testcase (CI, grading)
  hilbench run --rig configs/rigs/serial_shim.toml --port /dev/ttyACM0   against the board
  hilbench config show --set controller.horizon=15   the effective config, each key's doc and unit
  hilbench init my_lab && cd my_lab && pytest   a lab folder with tests of your controller

documentation: docs/ of the source checkout (README.md first; docs/reference/cli.md: every
command and option), also as a site: .venv/bin/mkdocs serve
"""

RUN_EXAMPLES = """examples:
  hilbench run --duration 5 --no-log
  hilbench run configs/type1_dc_fmu.toml --set robot.mc=1.2 --json verdict.json
  hilbench run --controller python --junit verdict.xml
  hilbench run --target qemu
  hilbench run --panel --duration 600          the browser instrument panel on 127.0.0.1 (its URL is printed)
  hilbench run --rig configs/rigs/serial_shim.toml --port shim=/dev/ttyACM0
  hilbench run --rig configs/rigs/serial_shim.toml --port /dev/ttyACM0 --console-port /dev/ttyACM1
"""


def _controller_choices() -> list[str]:
    from hilbench.devices.targets import TARGETS

    return sorted({c for target in TARGETS.values() for c in target.controllers})


def build_parser() -> argparse.ArgumentParser:
    from hilbench.core.version import __version__

    formatter = argparse.RawDescriptionHelpFormatter
    parser = argparse.ArgumentParser(prog="hilbench", description="Hardware-in-the-loop bench for the embedded MPC lab.",
                                     epilog=MAIN_EXAMPLES + "\n" + EXIT_CODES, formatter_class=formatter)
    parser.add_argument("--version", action="version", version=f"hilbench {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    run = sub.add_parser("run", help="run the scenario against the emulated MCU and print the verdict",
                         description="Run the bench scenario in lockstep (or in real time on a rig) and print "
                         "the verdict.", epilog=RUN_EXAMPLES + "\n" + EXIT_CODES, formatter_class=formatter)
    _add_config_arguments(run)
    run.add_argument("--duration", type=float, metavar="S", help="simulated seconds (default: scenario.duration; "
                     "at most 3600 s and 5 000 000 plant steps)")
    run.add_argument("--controller", default=None, metavar="{" + ",".join(_controller_choices()) + "}",
                     help="which firmware runs: c (the C firmware, default) or python "
                     "(its Python oracle; --target emulated only)")
    run.add_argument("--json", metavar="PATH", help="write the verdict, checks, metrics and provenance as JSON; "
                     "- for stdout (the run's report goes to stderr then). Every output path is checked "
                     "before the run starts")
    run.add_argument("--junit", metavar="PATH", help="write each verdict check as a JUnit XML testcase")
    run.add_argument("--csv", metavar="PATH", help="write the plant signals as CSV")
    run.add_argument("--mf4", metavar="PATH", help="write an ASAM MDF 4 measurement (asammdf): both streams, "
                     "units, events, config and design hash in the header")
    run.add_argument("--png", metavar="PATH", help="draw the hand-in figure (as `replay --png`; .png, .pdf or "
                     ".svg by the extension)")
    from hilbench.devices.targets import DEFAULT_TARGET, TARGETS   # a light module: the names and their factories' paths

    run.add_argument("--target", default=None, metavar="NAME",
                     help="where the firmware runs in lockstep (default " + DEFAULT_TARGET + "): "
                     + "; ".join(f"{name}: {t.description}, --controller {' or '.join(t.controllers)}"
                                 for name, t in TARGETS.items()))
    run.add_argument("--elf", metavar="PATH", help="--target f446: run this STM32F446 ELF instead (wired as the "
                     "[f446] config section says; sets f446.elf)")
    run.add_argument("--strict", action="store_true", help="--target f446: rule-check warnings (RM0390, the "
                     "datasheet) end the run as faults (sets f446.strict)")
    run.add_argument("--lenient", action="store_true", help="--target f446: an access to a register or feature the "
                     "model does not implement (SPI, I2C...) is a warning, listed in the report (reads 0, writes "
                     "ignored), instead of ending the run with a message naming it (sets f446.lenient)")
    run.add_argument("--loop", choices=("python", "compiled"), default=None,
                     help="who runs the lockstep tick loop: compiled (one C loop of plant, sensors, emulated MCU and "
                     "the C firmware; the default where it applies: native plant, --controller c, --target emulated, "
                     "no rig) or python (hilbench/loop/bench.py, every bench; the compiled core's oracle). "
                     "--loop compiled where it cannot apply exits 2 and says why")
    run.add_argument("--pace", type=float, metavar="X", default=None,
                     help="run the lockstep bench at X times wall-clock pace (1.0: real time, so a person can "
                     "watch and interact; 0.25: slow motion) instead of as fast as possible (the default); "
                     "runs the Python loop. Also for the emulated rig (--port emulated); another rig exits 2")
    run.add_argument("--schedule", metavar="FILE", default=None,
                     help="timed changes during the run, one a line: `at 12 s set controller.Ru = 0.05`, "
                     "`at 8 s set robot.mp = 0.25`, `at 15 s push 0.2 N s` (docs/how-to/live-changes.md). Controller "
                     "changes only on --target emulated; runs the Python loop")
    run.add_argument("--panel", action="store_true",
                     help="serve the browser instrument panel on 127.0.0.1 (the URL is printed): start, stop, "
                     "reset the plant, push the pendulum, v_ref, plant parameters, and Qy, Ru, N redesigned "
                     "in the background and swapped in at a tick boundary; every change is an event of the "
                     "recording. The run waits for the panel's start, runs paced (--pace 1.0 unless given) "
                     "on the Python loop, and embeds the rerun web viewer unless --no-log (docs/how-to/panel.md)")
    run.add_argument("--panel-port", type=int, metavar="PORT", default=0,
                     help="--panel: listen on this port of 127.0.0.1 (default 0: a free one)")
    run.add_argument("--rig", metavar="TOML", help="run in real time against a board on this rig "
                     "(configs/rigs/*.toml) instead of the emulated MCU in lockstep")
    run.add_argument("--port", metavar="URL", action="append", help="the rig transport's port: /dev/ttyACM0, "
                     "socket://HOST:PORT, loop://, or emulated (the shim's and the board's ELFs on two emulated "
                     "STM32F446s wired pin to pin, in lockstep or with --pace) (NAME=URL if the rig has several "
                     "transports; repeat for each)")
    run.add_argument("--console-port", metavar="URL", help="the board's own console port (its USART2 through the "
                     "ST-LINK's virtual COM port, e.g. /dev/ttyACM1): the rig's [console] port; its task lines "
                     "become the mcu stream, and `MPC start` is typed there (a console relayed by the shim: "
                     "[console] via = \"shim\" in the rig, docs/reference/rig-file.md)")
    run.add_argument("--gdb", metavar="[HOST:]PORT", help="--target f446: serve the GDB remote protocol there "
                     "(HOST 127.0.0.1 unless given; sets f446.gdb): `target extended-remote :PORT` from "
                     "gdb-multiarch, STM32CubeIDE or VS Code Cortex-Debug; while the core is halted, virtual time, "
                     "the peripherals and the plant are frozen")
    run.add_argument("--gdb-wait", action="store_true", help="--gdb: the core waits halted at reset until a "
                     "debugger attaches (sets f446.gdb_wait)")
    run.add_argument("--console", choices=("bench", "pty"), default=None, help="--target f446: pty: the "
                     "emulated USART2 is also a pseudo-terminal (its path is printed; open it with picocom, "
                     "minicom or pyserial at the baud rate the firmware programmed). With --pace the bench "
                     "does not type `MPC start`: you type it, and the run ends --duration after the trigger "
                     "or on Ctrl-C (sets f446.console)")
    run.add_argument("--profile", metavar="FILE", help="--target f446: write the cycles per function (from the "
                     "ELF's symbols), per task tick and over the run, as a speedscope JSON file (open it at "
                     "https://www.speedscope.app or offline with `npx speedscope FILE`), and print the top 10 "
                     "(sets f446.profile)")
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
    replay.add_argument("--mf4", metavar="PATH", help="export an ASAM MDF 4 measurement (asammdf): both streams, "
                        "units, events, config and design hash in the header")
    replay.add_argument("--png", metavar="PATH", help="draw the hand-in figure: states with the verdict's limits, "
                        "observer error, changes; .png, .pdf or .svg by the extension")
    replay.add_argument("--json", metavar="PATH", help="write the re-evaluated verdict as JSON")
    replay.add_argument("--console", action="store_true",
                        help="print every line of the board's console with its run time (the summary shows the "
                             "last 10; `> ...` is a command the bench typed)")
    replay.add_argument("--redrive", action="store_true",
                        help="feed the recorded sensor stream to the current controller, compare its commands")
    replay.add_argument("--controller", default=None, help="firmware for --redrive (default: the recorded one)")
    replay.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                        help="for --redrive: override a value of the recorded config (repeatable); the "
                        "redrive then shows how far the changed design departs from the recorded commands, "
                        "without a pass/fail")
    replay.add_argument("--tolerance", type=int, default=1, metavar="CODES",
                        help="--redrive fails when a command differs by more than this many DAC codes "
                        "(default 1: the bound the C firmware and the Python oracle keep)")

    config = sub.add_parser("config", help="show the effective bench config")
    config_sub = config.add_subparsers(dest="config_command", required=True)
    show = config_sub.add_parser("show", help="print the effective config (file, then --set) as TOML, each key "
                                 "with its doc and unit", epilog="example:\n  hilbench config show --set "
                                 "controller.horizon=15 > my_bench.toml", formatter_class=formatter)
    _add_config_arguments(show)

    init = sub.add_parser("init", help="write a lab folder: bench.toml, pytest.ini, tests/test_my_controller.py, README",
                          epilog="example:\n  hilbench init my_lab && cd my_lab && pytest", formatter_class=formatter)
    init.add_argument("folder", metavar="DIR", help="the lab folder to write (no file in it is overwritten)")

    ports = sub.add_parser("ports", help="list serial ports and say which answer the shim's hello")
    ports.add_argument("--probe", action="append", default=[], metavar="URL",
                       help="also probe this port or pyserial URL (ptys and sockets are not listed)")
    ports.add_argument("--baudrate", type=int, default=921600)
    ports.add_argument("--timeout", type=float, default=0.5, metavar="S", help="hello timeout per port [s]")

    design = sub.add_parser("design", help="design the observer and the MPC and print a summary")
    _add_config_arguments(design)
    design.add_argument("--out", metavar="PATH", help="write the design arrays to this .npz file")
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
    from hilbench.front.sweep.command import add_parser as add_sweep_parser

    add_sweep_parser(sub)
    from hilbench.front.grade.command import add_parser as add_grade_parser

    add_grade_parser(sub)
    from hilbench.front.chip import add_parser as add_chip_parser

    add_chip_parser(sub)
    return parser


class _ProgressLine:
    """Shows progress on stderr, when it is a terminal, once a run has taken more than a second.

    Only on a terminal: the line is redrawn in place there, while in a log (stderr a file or a
    pipe) progress lines are noise, and a first one at t = 0 would say the run had not moved.
    """

    def __init__(self) -> None:
        self.started = time.perf_counter()
        self.last = 0.0
        self.tty = sys.stderr.isatty()
        self.shown = False

    def __call__(self, t_s: float, duration_s: float) -> None:
        if not self.tty:
            return
        now = time.perf_counter()
        if now - self.started < 1.0 or now - self.last < 0.25:
            return
        self.last = now
        self.shown = True
        print(f"  t = {t_s:6.2f} / {duration_s:.2f} s ({100 * t_s / duration_s:3.0f} %)", end="\r", file=sys.stderr,
              flush=True)

    def done(self) -> None:
        if self.shown:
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
    import threading

    from hilbench.record.interrupts import interrupt_handler

    if threading.current_thread() is not threading.main_thread():   # signal handlers are the main thread's
        yield
        return
    previous = {sig: signal.getsignal(sig) for sig in (signal.SIGINT, signal.SIGTERM)}
    signal.signal(signal.SIGTERM, interrupt_handler)
    if previous[signal.SIGINT] is signal.default_int_handler:
        signal.signal(signal.SIGINT, interrupt_handler)
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def _recorders(args: argparse.Namespace, config_name: str,
               out: TextIO) -> tuple[list[Recorder], RerunRecorder | None, Viewer | None]:
    """The rerun recorder (and viewer) `run` asked for; nothing is imported with --no-log."""
    if args.no_log and not args.view:
        return [], None, None
    from hilbench.record.rerun_recorder import RerunRecorder, Viewer, default_log_path

    path = Path(args.log) if args.log else default_log_path(config_name)
    if args.no_log:
        raise ConfigError("--view needs a recording; drop --no-log")
    if not (path.exists() and not args.force):   # an existing one is refused by the recorder, with its advice
        check_writable(path, "recording", create_parents=True)
    recorder = RerunRecorder(path, overwrite=args.force)   # refuses an existing file before anything runs
    viewer = None
    if args.view or args.panel:
        viewer = Viewer.start("web" if args.panel else None)   # the panel embeds the web viewer
        recorder.viewer = viewer
        where = viewer.web_url if viewer.web_url else f"native viewer ({viewer.url})"
        print(f"viewer: {where}", file=out)
    return [recorder], recorder, viewer


def _export_recorders(args: argparse.Namespace) -> list[Recorder]:
    """--mf4 and --png: one recorder that writes them when the run ends, whatever ends it; paths checked now."""
    from hilbench.record.measurement import ExportRecorder, FileExport

    exports: list[FileExport] = []
    if args.mf4:
        from hilbench.record.mf4 import mf4_export
        exports.append(mf4_export(args.mf4))
    if args.png:
        from hilbench.record.figure import figure_export
        exports.append(figure_export(args.png))
    return [ExportRecorder(exports)] if exports else []


def _report_exports(recorders: Sequence[Recorder]) -> None:
    """Say which of --mf4/--png were written (one that failed is reported with the recorder failures)."""
    from hilbench.record.measurement import ExportRecorder

    for recorder in recorders:
        if isinstance(recorder, ExportRecorder):
            for export in recorder.written:
                print(f"{export.what} written to {export.path}")


def _f446_debug_overrides(args: argparse.Namespace) -> list[str]:
    """--gdb, --gdb-wait, --console and --profile as f446.* settings (bad input: exit 2 here)."""
    debug = {"--gdb": args.gdb, "--gdb-wait": args.gdb_wait, "--console": args.console, "--profile": args.profile}
    given = [name for name, value in debug.items() if value]
    if given and args.target != "f446":
        raise ConfigError(f"{', '.join(given)}: only with --target f446")
    if args.gdb_wait and not args.gdb:
        raise ConfigError("--gdb-wait: only with --gdb [HOST:]PORT")
    out: list[str] = []
    if args.gdb:
        from hilbench.devices.f446.gdb_server import parse_gdb_address

        parse_gdb_address(args.gdb)
        out.append(f"f446.gdb={json.dumps(args.gdb)}")
    if args.gdb_wait:
        out.append("f446.gdb_wait=true")
    if args.console:
        out.append(f"f446.console={args.console}")
    if args.profile:
        check_writable(args.profile, "profile")
        out.append(f"f446.profile={json.dumps(args.profile)}")
    return out


def _cmd_run(args: argparse.Namespace) -> int:
    from hilbench.front.api import DesignSummary, plan_run
    from hilbench.front.assemble import run_plan
    from hilbench.record.interrupts import run_scope
    from hilbench.devices.targets import target_named

    # Everything is checked before anything runs (exit 2): config and --set, target, controller,
    # rig and ports, the design, and every output path.
    for output, what in ((args.json, "verdict JSON"), (args.csv, "signals CSV"), (args.junit, "JUnit XML")):
        if output and output != "-":
            check_writable(output, what)
    if args.csv == "-" or args.junit == "-":
        raise ConfigError("--csv and --junit write files; only --json takes - (stdout)")
    if (args.elf or args.strict) and args.target != "f446":
        raise ConfigError("--elf and --strict: only with --target f446")
    if args.lenient and args.target != "f446":
        raise ConfigError("--lenient: only with --target f446")
    overrides = [*args.overrides, *(["f446.strict=true"] if args.strict else []),
                 *(["f446.lenient=true"] if args.lenient else []), *_f446_debug_overrides(args)]
    from hilbench.loop.compiled import LoopKind
    from hilbench.scenario.schedule import Schedule, load_schedule

    if args.panel_port and not args.panel:
        raise ConfigError("--panel-port: only with --panel")
    if not 0 <= args.panel_port <= 65535:
        raise ConfigError(f"--panel-port {args.panel_port}: expected a TCP port 0..65535 (0: a free one)")
    schedule = load_schedule(args.schedule) if args.schedule else Schedule(())
    # The run plan, made once: config and --set, target, controller, rig and ports, live options,
    # loop, design and the firmware (found, loaded, checked), all before anything opens.
    plan = plan_run(args.config, set=overrides, controller=args.controller, target=args.target, elf=args.elf,
                    rig=args.rig, ports=args.port, duration=args.duration, console_port=args.console_port,
                    loop=LoopKind(args.loop) if args.loop else None, schedule=schedule, pace=args.pace,
                    panel=args.panel)
    config, rig, controller, target_name = plan.config, plan.rig, plan.controller, plan.target
    pace, loop = plan.pace, plan.loop
    out = sys.stderr if args.json == "-" else sys.stdout   # `--json -`: stdout carries the JSON only
    progress = _ProgressLine()
    exports = _export_recorders(args)   # before the viewer starts: a bad path must not leave one running
    recorders, recorder, viewer = _recorders(args, config.name, out)
    recorders += exports
    if rig is None:
        print(f"hilbench run: {config.name} ({config.source}), controller {controller}, "
              f"{target_named(target_name).description}, lockstep ({loop.value} loop"
              + (f", paced at {pace:g} x wall-clock time" if pace is not None else "") + ")", file=out)
        if schedule:
            print(f"  schedule: {len(schedule.changes)} changes from {schedule.source}", file=out)
        if plan.firmware is not None:   # the ELF file and the bytes flashed
            print(f"  ELF {plan.firmware.path} (sha256 {plan.firmware.sha256}, image sha256 "
                  f"{plan.firmware.image_sha256})", file=out)
    else:
        from hilbench.front.plan import rig_in_software

        timing = "real time" if not rig_in_software(rig) else (
            "emulated rig in lockstep" if args.pace is None else f"emulated rig paced at {args.pace:g} x wall-clock time")
        print(f"hilbench run: {config.name} ({config.source}), rig {rig.name} ({rig.source}), {timing} at "
              f"{1 / config.plant.dt:g} Hz", file=out)
    print(f"  {DesignSummary.of(plan.design).header()}", file=out)
    if plan.overrides:
        print(f"  overrides: {' '.join(plan.overrides)}", file=out)
    if recorder is not None:
        print(f"recording: {recorder.path}", file=out, flush=True)
    panel = None
    if args.panel:
        from hilbench.panel import PanelOptions

        def announce(url: str) -> None:
            print(f"panel: {url} (the run waits for its start button)", file=out, flush=True)

        panel = PanelOptions(port=args.panel_port, announce=announce,
                             viewer_url=viewer.web_url if viewer is not None else None)
    code = EXIT_FAIL
    try:
        # One run scope over the run and its report: once the loop is over, a Ctrl-C or SIGTERM
        # no longer changes the outcome; the verdict is printed and its exit code stands.
        with _sigterm_as_interrupt(), run_scope():
            started = time.time()
            result = run_plan(plan, recorders=recorders, progress=progress, panel=panel)
            progress.done()
            code = _report_run(args, plan, result, recorder, started, out)
            _report_exports(exports)
        if viewer is not None and args.view:   # the panel's own viewer ends with the run
            _keep_viewer(viewer)
    finally:
        # A web viewer is ours to end; a native window stays open for the user to close.
        if viewer is not None and viewer.mode == "web":
            viewer.stop()
    return code


def _report_run(args: argparse.Namespace, plan: RunPlan, result: RunResult, recorder: RerunRecorder | None,
                started: float, out: TextIO) -> int:
    """Print the verdict, write --json, --csv and --junit, then say what became of the recording."""
    from hilbench.front.api import result_of
    from hilbench.record import write_csv

    public = result_of(plan, result, recorder.path if recorder is not None else None, started)
    for line in result.outcome.details:
        print(line, file=out)
    print(result.verdict.report(), file=out)
    code = EXIT_PASS if result.verdict.passed else EXIT_FAIL
    failed = {failure.where: failure for failure in result.recording_failures}
    if recorder is not None and str(recorder.path) not in failed:
        print(f"recording written to {recorder.path} ({result.outcome.status}); "
              f"check it with `hilbench replay {recorder.path}`", file=out)
    if args.json == "-":
        out.flush()
        try:
            sys.stdout.write(json.dumps(public.to_dict(), indent=2) + "\n")
            sys.stdout.flush()
        except BrokenPipeError:
            raise
        except OSError as exc:   # a full device: the same one line as a JSON file that cannot be written
            _drop_stdout()
            raise OutputError(f"stdout: cannot write the verdict JSON ({exc.strerror or exc})") from None
    elif args.json:
        write_json(args.json, public.to_dict(), "verdict JSON")
        print(f"verdict written to {args.json}", file=out)
    if args.csv:
        write_csv(args.csv, result.memory.columns("plant"))
        print(f"signals written to {args.csv}", file=out)
    if args.junit:
        from hilbench.front.junit import write_junit

        write_junit(args.junit, public, suite=f"hilbench.{plan.config.name}")
        print(f"JUnit report written to {args.junit}", file=out)
    if failed:
        from hilbench.record.view import describe_failure

        for failure in failed.values():
            print(f"hilbench run: error: {describe_failure(failure)}", file=sys.stderr, flush=True)
        code = EXIT_FAIL
    return code


def write_json(path: str | Path, data: object, what: str) -> None:
    """Written whole and renamed into place: a full disk leaves the old file or none, never half."""
    from hilbench.core.outputs import replaced_atomically

    text = json.dumps(data, indent=2) + "\n"
    with replaced_atomically(Path(path), what) as tmp:
        tmp.write_text(text, encoding="utf-8")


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
    from hilbench.record import export, redrive, rejudge, replay, view

    export.check_export_paths({"verdict JSON": args.json, "CSV": args.csv, "MAT capture": args.mat,
                               "PNG figure": args.png, "MF4": args.mf4})   # before any work: exit 2, one line
    recording = replay.read_recording(args.log)
    print(rejudge.summary(recording))
    if args.console:
        print("\n".join(rejudge.console_lines(recording)) or "  board console: nothing recorded")
    code = EXIT_PASS
    if recording.config is None:
        print(f"verdict: cannot re-evaluate ({recording.config_error})")
        code = EXIT_FAIL
    else:
        verdict = rejudge.reevaluate(recording)
        print(verdict.report())
        if recording.recorded_verdict is None:
            print("recorded verdict: none (the run did not finish); re-evaluated from the recorded signals")
            if recording.is_damaged:   # a verdict of what survived is no verdict of the run
                print("the recording is damaged: the re-evaluated verdict covers only its intact rows")
                code = EXIT_FAIL
        elif recording.is_damaged:
            print(f"recorded verdict: {str(recording.recorded_verdict.get('verdict', '?')).upper()}; not compared: "
                  f"the recording is damaged, the re-evaluated verdict covers only its intact rows")
            code = EXIT_FAIL
        elif rejudge.same_verdict(recording.recorded_verdict, verdict):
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
        export.export_csv(recording, args.csv)
        print(f"signals written to {args.csv}")
    if args.mat:
        name = export.export_mat(recording, args.mat)
        print(f"ControlDesk-like capture written to {args.mat} (variable {name}: X time, Y signals)")
    if args.mf4:
        from hilbench.record.mf4 import export_mf4
        export_mf4(recording, args.mf4)
        print(f"MF4 measurement written to {args.mf4} (channel groups plant and mcu, {len(recording.events)} events)")
    if args.png:
        from hilbench.record.figure import export_figure
        export_figure(recording, args.png)
        print(f"figure written to {args.png}")
    if args.redrive:
        if args.tolerance < 0:
            raise ConfigError(f"--tolerance: expected a number of DAC codes >= 0, got {args.tolerance}")
        result = redrive.redrive(recording, controller=args.controller, overrides=args.overrides)
        print(result.report())
        passed, line = result.judge(args.tolerance, args.overrides)
        print(line)
        if not passed:
            code = EXIT_FAIL
    if args.view:
        viewer = view.view(recording.path)
        print(f"viewer: {viewer.web_url or 'native viewer'}", flush=True)
        _keep_viewer(viewer)
    return code


def _cmd_design(args: argparse.Namespace) -> int:
    from hilbench.config import load_config
    from hilbench.control import design_from_config

    config = load_config(args.config, args.overrides)
    if args.out:
        check_writable(args.out, "design arrays")
    if args.header:
        check_writable(args.header, "firmware header", create_parents=True)
    design = design_from_config(config)
    print(f"hilbench design: {config.name} ({config.source})")
    print(design.summary())
    if args.out:
        try:
            design.save_npz(args.out)
        except OSError as exc:
            raise OutputError(f"{args.out}: cannot write the design arrays ({exc.strerror or exc})") from None
        print(f"design arrays written to {args.out}")
    if args.header:
        from hilbench.control.header import write_header
        write_header(config, design, args.header)
        print(f"firmware header written to {args.header}")
    return EXIT_PASS


def _cmd_fmu(args: argparse.Namespace) -> int:
    if args.fmu_command == "info":
        from hilbench.config import load_config
        from hilbench.physics.fmu.info import describe
        from hilbench.physics.plants.fmu import check_fmu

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
    from hilbench.physics.fmu.build import build_fmu, reference_source_dir

    source = Path(args.source) if args.source else reference_source_dir()
    out = Path(args.out) if args.out else Path("build") / "fmu" / f"{source.name}_fmi{args.fmi}.fmu"
    check_writable(out, "FMU", create_parents=True)
    print(f"hilbench fmu build: FMI {args.fmi}.0 co-simulation FMU {build_fmu(source, args.fmi, out)} from {source}")
    return EXIT_PASS


def _cmd_ports(args: argparse.Namespace) -> int:
    from hilbench.devices.transports.ports import probe_ports

    for line in probe_ports(args.probe, args.baudrate, args.timeout):
        print(line)
    return EXIT_PASS


def _cmd_config(args: argparse.Namespace) -> int:
    from hilbench.front.api import load_config
    from hilbench.config.show import describe

    config = load_config(args.config, args.overrides)
    print(describe(config, tuple(args.overrides)))
    return EXIT_PASS


def _cmd_init(args: argparse.Namespace) -> int:
    from hilbench.front.lab import init_lab

    import importlib.util

    from hilbench.core.paths import install_hint

    for path in init_lab(args.folder):
        print(f"wrote {path}")
    if importlib.util.find_spec("pytest") is None:   # a wheel installed without its [pytest] extra
        print(f"next: {install_hint('pytest')}   (the lab's tests run under pytest, not installed here)")
    print(f"next: cd {args.folder} && pytest   (the lab's tests on the software MCU)")
    return EXIT_PASS


def _cmd_sweep(args: argparse.Namespace) -> int:
    from hilbench.front.sweep.command import cmd_sweep

    return cmd_sweep(args)


def _cmd_grade(args: argparse.Namespace) -> int:
    from hilbench.front.grade.command import cmd_grade

    return cmd_grade(args)


def _cmd_chip(args: argparse.Namespace) -> int:
    from hilbench.front.chip import cmd_chip

    return cmd_chip(args)


COMMANDS = {"run": _cmd_run, "grade": _cmd_grade, "config": _cmd_config, "init": _cmd_init, "replay": _cmd_replay, "design": _cmd_design,
            "fmu": _cmd_fmu, "ports": _cmd_ports, "sweep": _cmd_sweep, "chip": _cmd_chip}


MESSAGE_MAX_CHARS = 4000


def _printable(message: str) -> str:
    """An error message as the terminal gets it: control characters (but line breaks) escaped, so
    a name from a file cannot move the cursor or retitle the window, and at most MESSAGE_MAX_CHARS."""
    text = "".join(ch if ch == "\n" or ch.isprintable() else repr(ch)[1:-1] for ch in message)
    return text if len(text) <= MESSAGE_MAX_CHARS else text[:MESSAGE_MAX_CHARS] + f" ... ({len(text):,} characters)"


def main(argv: Sequence[str] | None = None) -> int:
    # Ctrl-C and SIGTERM from the first line on: a signal while the command starts (imports, the
    # design, opening the target) ends it as one line and exit 1, like one during the run, never a
    # traceback or a bare death by SIGTERM. The run installs its own handlers for the loop.
    with _sigterm_as_interrupt():
        try:
            args = build_parser().parse_args(argv)
            with warnings.catch_warnings():
                # numpy's and scipy's RuntimeWarnings (overflow, invalid value) are not for the user: the
                # config's bounds and the design's checks turn what matters into errors.
                warnings.simplefilter("ignore", RuntimeWarning)
                code = _main(args)
            return _flushed_stdout(getattr(args, "command", "hilbench"), code)
        except KeyboardInterrupt as exc:   # before a command took over (parsing, imports)
            from hilbench.record.interrupts import interrupt_reason

            print(f"hilbench: {interrupt_reason(exc)}", file=sys.stderr)
            return EXIT_FAIL


STDOUT_FULL_ERRNOS = (errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO)


def _stdout_failure() -> OSError | None:
    """Why stdout cannot take what is written to it (a full device: `> /dev/full`), or None."""
    try:
        if sys.stdout is not None:
            sys.stdout.flush()
    except OSError as exc:
        return exc
    return None


def _drop_stdout() -> None:
    """What stays in stdout's buffer goes nowhere (so the interpreter's last flush cannot fail)."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):
        pass


def _flushed_stdout(command: str, code: int) -> int:
    """The command's exit code once its stdout is written out; stdout that fails (a full device)
    is one line on stderr and exit 2, as any output that cannot be written."""
    failure = _stdout_failure()
    if failure is None:
        return code
    _drop_stdout()
    print(f"hilbench {command}: error: stdout: cannot write the output ({failure.strerror or failure})",
          file=sys.stderr)
    return EXIT_USAGE


def _main(args: argparse.Namespace) -> int:
    try:
        return COMMANDS[args.command](args)
    except BrokenPipeError:
        # `hilbench replay LOG | head`: the reader left; say nothing more (stdout is gone).
        sys.stdout = None  # type: ignore[assignment]
        return EXIT_PASS
    except OSError as exc:
        # Every file hilbench writes turns its OSError into an OutputError; one that escapes as
        # is, naming no file, with a full device's errno, came from print() to stdout (`> /dev/full`).
        if not (exc.filename is None and exc.errno in STDOUT_FULL_ERRNOS) and _stdout_failure() is None:
            raise
        _drop_stdout()
        print(f"hilbench {args.command}: error: stdout: cannot write the output ({exc.strerror or exc})",
              file=sys.stderr)
        return EXIT_USAGE
    except (ConfigError, DesignError, RecordingError, OutputError) as exc:
        print(f"hilbench {args.command}: error: {_printable(str(exc))}", file=sys.stderr)
        return EXIT_USAGE
    except HilbenchError as exc:
        print(f"hilbench {args.command}: error: {_printable(str(exc))}", file=sys.stderr)
        return EXIT_FAIL
    except KeyboardInterrupt as exc:
        from hilbench.record.interrupts import interrupt_reason

        print(f"hilbench {args.command}: {interrupt_reason(exc)}", file=sys.stderr)
        return EXIT_FAIL


if __name__ == "__main__":
    sys.exit(main())
