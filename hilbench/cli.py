"""Command line: `hilbench run | design | fmu build | fmu info`. It only wires: parse arguments, call assemble/design, print.

Exit codes: 0 pass (or success), 1 a run that failed its verdict or ended in a fault,
2 bad usage, configuration or design input.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Sequence

from hilbench.errors import ConfigError, DesignError, HilbenchError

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
    run.add_argument("--controller", default=None, help="firmware the emulated MCU runs: c (the C firmware, default) or python (the oracle)")
    run.add_argument("--json", metavar="PATH", help="write the verdict, checks and metrics as JSON")
    run.add_argument("--csv", metavar="PATH", help="write the plant signals as CSV")
    run.add_argument("--rig", metavar="TOML", help="run in real time against a board on this rig "
                     "(configs/rigs/*.toml) instead of the emulated MCU in lockstep")
    run.add_argument("--port", metavar="URL", action="append", help="the rig transport's port: /dev/ttyACM0, "
                     "socket://HOST:PORT, loop:// (NAME=URL if the rig has several transports; repeat for each)")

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


def _cmd_run(args: argparse.Namespace) -> int:
    from hilbench.assemble import DEFAULT_CONTROLLER, run_scenario
    from hilbench.config import load_config
    from hilbench.record import write_csv

    config = load_config(args.config, args.overrides)
    if args.duration is not None and args.duration <= 0:
        raise ConfigError(f"--duration: expected seconds > 0, got {args.duration}")
    controller = args.controller or DEFAULT_CONTROLLER
    rig = None
    if args.rig:
        from hilbench.rig import load_rig
        rig = load_rig(args.rig, port=args.port)
    elif args.port:
        raise ConfigError("--port: only with --rig (the emulated MCU has no port)")
    progress = _ProgressLine()
    if rig is None:
        print(f"hilbench run: {config.name} ({config.source}), controller {controller}, emulated MCU, lockstep")
    else:
        print(f"hilbench run: {config.name} ({config.source}), rig {rig.name} ({rig.source}), real time at "
              f"{1 / config.plant.dt:g} Hz")
    result = run_scenario(config, controller=controller, duration_s=args.duration, progress=progress, rig=rig)
    progress.done()
    for line in result.outcome.details:
        print(line)
    print(result.verdict.report())
    if args.json:
        result.verdict.write_json(args.json)
        print(f"verdict written to {args.json}")
    if args.csv:
        write_csv(args.csv, result.memory.columns("plant"))
        print(f"signals written to {args.csv}")
    return EXIT_PASS if result.verdict.passed else EXIT_FAIL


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


COMMANDS = {"run": _cmd_run, "design": _cmd_design, "fmu": _cmd_fmu, "ports": _cmd_ports}


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return COMMANDS[args.command](args)
    except (ConfigError, DesignError) as exc:
        print(f"hilbench {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except HilbenchError as exc:
        print(f"hilbench {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_FAIL
    except KeyboardInterrupt:
        print(f"hilbench {args.command}: interrupted", file=sys.stderr)
        return EXIT_FAIL


if __name__ == "__main__":
    sys.exit(main())
