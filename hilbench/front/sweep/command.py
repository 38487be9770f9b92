"""Sweep layer: the `hilbench sweep` command's arguments and its run (cli.py dispatches here)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import argparse
import sys
from pathlib import Path

from hilbench.core.errors import ConfigError

EXIT_DONE, EXIT_ERRORS = 0, 1


def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    sweep = sub.add_parser("sweep", help="run a grid and/or Monte Carlo campaign (CAMPAIGN.toml) of runs",
                           description="Run every job of a campaign file (docs/reference/campaign-file.md) and write each run's "
                           "inputs, metrics and verdict to OUT/runs.parquet with OUT/summary.csv. A re-run with the "
                           "same --out skips the runs that already have a verdict. Exit 0: every run has a verdict "
                           "(pass or fail); 1: some runs ended in an error; 2: a bad campaign or option.")
    sweep.add_argument("campaign", help="campaign TOML file (configs/campaigns/*.toml)")
    sweep.add_argument("--out", metavar="DIR", help="output folder (default: sweeps/<campaign name>)")
    sweep.add_argument("--engine", choices=("local", "dask"), default="local",
                       help="local: worker processes on this machine (default); dask: a Dask distributed scheduler")
    sweep.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="--engine dask: the scheduler's address")
    sweep.add_argument("--workers", type=int, metavar="N", help="--engine local: worker processes (default: all cores)")
    sweep.add_argument("--png", metavar="PATH", help="draw the robustness figure over [plot] x and y to PATH")
    sweep.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")


if TYPE_CHECKING:   # pragma: no cover
    from hilbench.front.sweep.engines import DaskEngine, LocalEngine


def engine_from_args(args: argparse.Namespace, out: Path) -> "LocalEngine | DaskEngine":
    """The engine --engine, --scheduler and --workers ask for (`hilbench sweep` and `hilbench grade`)."""
    from hilbench.front.sweep.engines import DaskEngine, LocalEngine

    if args.workers is not None and args.workers < 1:
        raise ConfigError(f"--workers {args.workers}: expected an integer >= 1")
    if args.engine == "dask":
        if args.workers is not None:
            raise ConfigError("--workers: the Dask scheduler's workers run the jobs (start them with dask worker)")
        engine = DaskEngine(args.scheduler or "")
    else:
        if args.scheduler:
            raise ConfigError("--scheduler: only with --engine dask")
        engine = LocalEngine(args.workers, log_dir=out / "workers")
    return engine


def cmd_sweep(args: argparse.Namespace) -> int:
    from hilbench.front.sweep.campaign import load_campaign
    from hilbench.front.sweep.report import robustness_figure, yield_table
    from hilbench.front.sweep.run import run_campaign

    campaign = load_campaign(args.campaign)
    out = Path(args.out) if args.out else Path("sweeps") / campaign.name
    engine = engine_from_args(args, out)
    if args.png and (campaign.plot_x is None or campaign.plot_y is None):
        raise ConfigError(f"--png: {campaign.source} sweeps fewer than two keys; name [plot] x and y")
    schedule = f", schedule {campaign.schedule_source}" if campaign.schedule_text else ""
    print(f"hilbench sweep: {campaign.name} ({campaign.source}), {campaign.size} runs over "
          f"{', '.join(campaign.swept_keys) or 'no keys'}{schedule}, {engine.describe()}, into {out}")
    result = run_campaign(campaign, out, engine, progress=not args.no_progress)
    print(f"{result.ran} runs in {result.wall_seconds:.1f} s ({result.ran / result.wall_seconds:.1f} runs/s)"
          if result.wall_seconds > 0 and result.ran else f"{result.ran} runs", end="")
    print(f", {result.skipped} done before" if result.skipped else "")
    print(yield_table(result.rows, campaign.plot_x, campaign.plot_y))
    errors = [r for r in result.rows if r.get("outcome") not in ("pass", "fail")]
    for row in errors[:5]:
        print(f"  run {row['run_id']}: {row.get('error', 'not run')}", file=sys.stderr)
    if args.png:
        robustness_figure(result.rows, campaign.plot_x, campaign.plot_y, campaign.plot_metric, args.png,
                          f"{campaign.name}: {campaign.plot_metric}")
        print(f"figure written to {args.png}")
    print(f"rows written to {result.store.parquet_path} and {result.store.summary_path}")
    return EXIT_ERRORS if result.errors else EXIT_DONE
