"""Sweep layer: a campaign file (TOML) read into the jobs of a campaign.

    name = "mass-theta0-noise"
    config = "../type1_dc.toml"   # the bench config, relative to this file (default: the packaged one)
    set = ["scenario.duration=30"]   # --set overrides for every run
    seed = 1                      # seeds the Monte Carlo draws and each run's plant.seed
    samples = 4                   # runs per grid point (Monte Carlo samples)
    loop = "compiled"             # optional: python or compiled (default: as `hilbench run`)

    [grid]                        # every combination of these values
    "faults.robot_scale.mc" = [0.8, 1.0, 1.2]
    "scenario.theta0" = { linspace = [0.0, 0.25, 6] }

    [random]                      # drawn for every run
    "faults.pot_noise_volts" = { uniform = [0.0, 0.01] }

    [plot]                        # --png: the figure's axes and what it colours
    x = "faults.robot_scale.mc"
    y = "scenario.theta0"
    metric = "pass"

Keys are the `--set` names (`section.key`, faults included). Every error names the campaign
file and the key.

A campaign may give every run a schedule of timed changes (`hilbench run --schedule`,
scenario/schedule.py): `schedule = "pushes.txt"` (a schedule file, relative to the campaign
file) or `schedule = ["at 10 s push {push_Ns} N s"]` (its lines, inline). A `{NAME}` in the
schedule is filled, run by run, with the value of the swept key `schedule.NAME` ([grid] or
[random]); every placeholder must be swept and every swept `schedule.*` key used. Each run's row
records the schedule it ran (column `schedule`).
"""

from __future__ import annotations

import collections
import collections.abc
import copy
import enum
import hashlib
import itertools
import json
import math
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Iterator, Sequence

import numpy as np

from hilbench.config.load import apply_override, default_config_path, parse_config, read_toml
from hilbench.core.errors import ConfigError
from hilbench.core.inputs import read_input_text
from hilbench.loop.compiled import LoopKind

CAMPAIGN_KEYS = ("name", "config", "set", "seed", "samples", "loop", "seed_runs", "schedule", "grid", "random",
                 "plot")
PASS_METRIC = "pass"   # [plot] metric: the verdict itself (1 pass, 0 fail or error)
SCHEDULE_PREFIX = "schedule."   # a swept key `schedule.NAME` fills `{NAME}` in the campaign's schedule
_PLACEHOLDER = re.compile(r"\{([A-Za-z_][A-Za-z0-9_]*)\}")

# A campaign's size is bounded before anything runs or is generated: its output folder's rows are
# all held in memory and runs.parquet is rewritten whole as rows come in (a row with its verdict
# JSON is about 2 KB: 100 000 rows ~ 200 MB, one rewrite ~2 s), and 100 000 runs already take 25
# core-minutes on the compiled loop, hours on the Python loop. Split a larger study into campaigns.
MAX_CAMPAIGN_RUNS = 100_000
MAX_VALUES_PER_KEY = 10_000   # each swept value is checked against the bench config before any run
MAX_SWEPT_KEYS = 100
MAX_NAME_CHARS = 100
SIZE_REASON = (f"a campaign has at most {MAX_CAMPAIGN_RUNS:,} runs: every row is kept in memory and runs.parquet "
               "is rewritten whole as rows come in (about 2 KB a row); split it into several campaigns")


class Distribution(enum.Enum):
    """A [random] key's draw: { NAME = [parameters] }."""

    UNIFORM = "uniform"     # [low, high]
    NORMAL = "normal"       # [mean, standard deviation]
    INTEGERS = "integers"   # [low, high): whole numbers
    CHOICE = "choice"       # [value, value, ...]


@dataclass(frozen=True)
class RandomKey:
    key: str
    distribution: Distribution
    parameters: tuple[Any, ...]

    def draw(self, rng: np.random.Generator) -> Any:
        p = self.parameters
        if self.distribution is Distribution.UNIFORM:
            return float(rng.uniform(p[0], p[1]))
        if self.distribution is Distribution.NORMAL:
            return float(rng.normal(p[0], p[1]))
        if self.distribution is Distribution.INTEGERS:
            return int(rng.integers(p[0], p[1]))
        return p[int(rng.integers(0, len(p)))]


@dataclass(frozen=True)
class Job:
    """One run of a campaign: its number and the `--set` overrides it adds to the campaign's."""

    run_id: int
    values: tuple[tuple[str, Any], ...]   # swept key -> value, grid keys first, in file order

    def overrides(self) -> list[str]:
        return [f"{key}={toml_value(value)}" for key, value in self.values]


@dataclass(frozen=True)
class Campaign:
    name: str
    source: str                      # the campaign file
    config_text: str                 # the bench config's TOML text (workers parse it, wherever they run)
    config_source: str               # where it came from, for error messages
    fixed: tuple[str, ...]           # `set`: overrides of every run
    seed: int
    samples: int
    loop: LoopKind | None
    grid: tuple[tuple[str, tuple[Any, ...]], ...]
    random: tuple[RandomKey, ...]
    seed_runs: bool                  # each run gets plant.seed from the campaign seed (unless plant.seed is swept)
    plot_x: str | None
    plot_y: str | None
    plot_metric: str
    schedule_text: str = ""          # the schedule of every run, its {NAME} placeholders unfilled; "" none
    schedule_source: str = ""        # where it came from (a file, or "CAMPAIGN: schedule"), for messages
    runner: str = ""                 # who runs a job ("" the sweep's run_job; worker.py RunContext.runner)
    payload: str = ""                # the runner's own inputs (JSON text), part of the identity

    @property
    def swept_keys(self) -> tuple[str, ...]:
        keys = [k for k, _ in self.grid] + [r.key for r in self.random]
        if self.seeds_runs:
            keys.append("plant.seed")
        return tuple(keys)

    @property
    def seeds_runs(self) -> bool:
        return self.seed_runs and "plant.seed" not in [k for k, _ in self.grid] + [r.key for r in self.random]

    @property
    def size(self) -> int:
        return math.prod(len(v) for _, v in self.grid) * self.samples   # load_campaign bounds it

    def identity(self) -> str:
        """A hash of everything that decides the jobs and their results: a re-run may reuse the
        rows of an output folder only if it holds the same campaign."""
        held: list[Any] = [self.config_text, self.fixed, self.seed, self.samples, self.loop and self.loop.value,
                           [[k, list(v)] for k, v in self.grid],
                           [[r.key, r.distribution.value, list(r.parameters)] for r in self.random], self.seed_runs]
        if self.schedule_text:   # (a campaign without one keeps the identity it had before schedules)
            held.append(self.schedule_text)
        if self.runner or self.payload:
            held += [self.runner, self.payload]
        text = json.dumps(held, default=str)
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def jobs(self) -> "CampaignJobs":
        """Every run, as a sequence generated as it is read (never all in memory): the grid's
        product (first key slowest) times `samples`, with the random draws and plant.seed drawn
        from the campaign seed in run order (the same jobs every time)."""
        return CampaignJobs(self)

    def iter_jobs(self) -> Iterator[Job]:
        """The jobs in run order, one at a time."""
        rng = np.random.default_rng(self.seed)
        points = itertools.product(*(values for _, values in self.grid)) if self.grid else [()]
        run_id = 0
        for point in points:
            for _ in range(self.samples):
                values = list(zip((k for k, _ in self.grid), point))
                values += [(r.key, r.draw(rng)) for r in self.random]
                if self.seeds_runs:
                    values.append(("plant.seed", int(rng.integers(0, 2**31 - 1))))
                yield Job(run_id, tuple(values))
                run_id += 1


class CampaignJobs(collections.abc.Sequence):   # type: ignore[type-arg]
    """A campaign's jobs as a read-only sequence: iterating generates them one at a time; an index
    or a slice generates up to it (the random draws follow run order)."""

    def __init__(self, campaign: Campaign) -> None:
        self.campaign = campaign

    def __len__(self) -> int:
        return self.campaign.size

    def __iter__(self) -> Iterator[Job]:
        return self.campaign.iter_jobs()

    def __getitem__(self, index: Any) -> Any:
        if isinstance(index, slice):
            return [self[i] for i in range(*index.indices(len(self)))] if index.step not in (None, 1) else \
                list(itertools.islice(iter(self), *index.indices(len(self))[:2]))
        i = index + len(self) if index < 0 else index
        if not 0 <= i < len(self):
            raise IndexError("campaign job index out of range")
        return next(itertools.islice(iter(self), i, None))


class JobQueue:
    """The jobs still to run, drawn from an iterator as the engine asks for them, with deque's
    popleft and extendleft (a dead worker's queued jobs go back to the front). `len` is the count
    still to run, known up front."""

    def __init__(self, jobs: Iterable[Job], count: int) -> None:
        self._source = iter(jobs)
        self._front: collections.deque[Job] = collections.deque()
        self._left = count

    def __len__(self) -> int:
        return self._left

    def __bool__(self) -> bool:
        return self._left > 0

    def popleft(self) -> Job:
        if self._left <= 0:
            raise IndexError("no job left")
        job = self._front.popleft() if self._front else next(self._source)
        self._left -= 1
        return job

    def extendleft(self, jobs: Iterable[Job]) -> None:
        for job in jobs:
            self._front.appendleft(job)
            self._left += 1

    @classmethod
    def of(cls, jobs: "Sequence[Job] | JobQueue") -> "JobQueue":
        return jobs if isinstance(jobs, JobQueue) else cls(jobs, len(jobs))


def fill_schedule(template: str, values: Any) -> str:
    """A run's schedule: `template` with each `{NAME}` replaced by the value of the swept key
    `schedule.NAME` among `values` ((key, value) pairs): a number as Python writes it, a string
    as its text (a matrix "[[20.0]]"). Every NAME outside comments has a value (load_campaign
    checks it)."""
    filled = {key[len(SCHEDULE_PREFIX):]: value for key, value in values if key.startswith(SCHEDULE_PREFIX)}

    def text(match: re.Match[str]) -> str:
        if match[1] not in filled:   # only in a comment (load_campaign checks the changes' placeholders)
            return match[0]
        value = filled[match[1]]
        return value if isinstance(value, str) else toml_value(value)

    return _PLACEHOLDER.sub(text, template)


def schedule_line(text: str) -> str:
    """A schedule's text on one line, as a row records it: its changes without comments or blank
    lines, separated by `; ` (parse_schedule reads it back as the same changes)."""
    parts = (" ".join(part.split()) for line in text.splitlines() for part in line.split("#", 1)[0].split(";"))
    return "; ".join(part for part in parts if part)


def toml_value(value: Any) -> str:
    """A value as the TOML text `--set` reads."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value) if isinstance(value, int) or math.isfinite(value) else str(value)
    if isinstance(value, str):
        return json.dumps(value)
    raise ConfigError(f"value {value!r}: expected a number, a boolean or a string")


def load_campaign(path: str | Path) -> Campaign:
    """Read and check a campaign file; every run's config is checked before any runs (exit 2)."""
    path = Path(path)
    where = str(path)
    raw = read_toml(read_input_text(path, "campaign file"), where)   # deep nesting too: one ConfigError
    unknown = sorted(set(raw) - set(CAMPAIGN_KEYS))
    if unknown:
        raise ConfigError(f"{where}: {unknown[0]}: unknown key; known keys: {', '.join(CAMPAIGN_KEYS)}")

    def get(key: str, kind: type | tuple[type, ...], default: Any) -> Any:
        value = raw.get(key, default)
        if isinstance(value, bool) and kind is not bool:
            raise ConfigError(f"{where}: {key}: expected {getattr(kind, '__name__', kind)}, got {value!r}")
        if not isinstance(value, kind):
            raise ConfigError(f"{where}: {key}: expected {getattr(kind, '__name__', kind)}, got {value!r}")
        return value

    name = get("name", str, path.stem) or path.stem
    if (len(name) > MAX_NAME_CHARS or not name.isprintable() or any(ch in name for ch in "/\\")
            or name in (".", "..")):
        raise ConfigError(f"{where}: name: expected a plain name of at most {MAX_NAME_CHARS} printable characters, "
                          f"without / or \\ and not . or .. (it names the output folder sweeps/NAME), got {name!r}")
    config_path = Path(get("config", str, "")) if raw.get("config") else None
    if config_path is not None and not config_path.is_absolute():
        config_path = path.parent / config_path
    config_path = config_path or default_config_path()
    config_text = read_input_text(config_path, "bench config", name=f"{where}: config: {str(config_path)!r}")
    fixed = get("set", list, [])
    if not all(isinstance(item, str) for item in fixed):
        raise ConfigError(f"{where}: set: expected a list of \"section.key=value\" strings")
    seed = get("seed", int, 0)
    samples = get("samples", int, 1)
    if samples < 1:
        raise ConfigError(f"{where}: samples: expected an integer >= 1, got {samples}")
    if samples > MAX_CAMPAIGN_RUNS:
        raise ConfigError(f"{where}: samples: expected at most {MAX_CAMPAIGN_RUNS:,} ({SIZE_REASON}), got {samples:,}")
    loop_name = raw.get("loop")
    try:
        loop = LoopKind(loop_name) if loop_name is not None else None
    except ValueError:
        raise ConfigError(f"{where}: loop: expected \"python\" or \"compiled\", got {loop_name!r}") from None
    seed_runs = get("seed_runs", bool, True)
    schedule_text, schedule_source = _schedule(where, path, raw.get("schedule"))
    if schedule_text and loop is LoopKind.COMPILED:
        raise ConfigError(f"{where}: loop: \"compiled\" cannot apply a schedule (timed changes run the Python loop); "
                          "leave loop out")
    grid_table, random_table = get("grid", dict, {}), get("random", dict, {})
    if len(grid_table) + len(random_table) > MAX_SWEPT_KEYS:
        raise ConfigError(f"{where}: {len(grid_table) + len(random_table)} swept keys; a campaign sweeps at most "
                          f"{MAX_SWEPT_KEYS}")
    _check_size(where, grid_table, samples)   # before a value is generated
    grid = tuple((key, _grid_values(where, key, value)) for key, value in grid_table.items())
    random = tuple(_random_key(where, key, value) for key, value in random_table.items())
    keys = [k for k, _ in grid] + [r.key for r in random]
    if len(set(keys)) != len(keys):
        raise ConfigError(f"{where}: a key is both in [grid] and in [random]")
    plot = get("plot", dict, {})
    unknown = sorted(set(plot) - {"x", "y", "metric"})
    if unknown:
        raise ConfigError(f"{where}: plot.{unknown[0]}: unknown key; known keys: x, y, metric")
    plot_x = plot.get("x", keys[0] if keys else None)
    plot_y = plot.get("y", keys[1] if len(keys) > 1 else None)
    for axis, key in (("x", plot_x), ("y", plot_y)):
        if key is not None and key not in keys:
            raise ConfigError(f"{where}: plot.{axis}: {key!r} is not a swept key; swept: {', '.join(keys)}")
    campaign = Campaign(name=name, source=where, config_text=config_text, config_source=str(config_path),
                        fixed=tuple(fixed), seed=seed, samples=samples, loop=loop, grid=grid, random=random,
                        seed_runs=seed_runs, plot_x=plot_x, plot_y=plot_y,
                        plot_metric=str(plot.get("metric", PASS_METRIC)), schedule_text=schedule_text,
                        schedule_source=schedule_source)
    _check_keys(campaign)
    return campaign


def _schedule(where: str, path: Path, value: Any) -> tuple[str, str]:
    """The campaign's `schedule`: (its text, where it came from); ("", "") without one."""
    if value is None:
        return "", ""
    if isinstance(value, str):
        schedule_path = Path(value) if Path(value).is_absolute() else path.parent / value
        try:
            return read_input_text(schedule_path, "schedule file"), str(schedule_path)
        except ConfigError as exc:
            raise ConfigError(f"{where}: schedule: no readable schedule file ({exc})") from None
    if isinstance(value, list) and value and all(isinstance(line, str) for line in value):
        return "\n".join(value) + "\n", f"{where}: schedule"
    raise ConfigError(f"{where}: schedule: expected a schedule file's path or a list of lines "
                      "(\"at T s set section.key = value\", \"at T s push J N s\")")


def _grid_count(where: str, key: str, value: Any) -> int:
    """How many values a [grid] key gives, read before they are generated."""
    at = f"{where}: grid.\"{key}\""
    if isinstance(value, dict):
        count = value.get("linspace", [None, None, None])
        count = count[2] if isinstance(count, list) and len(count) == 3 else None
        if not isinstance(count, int) or isinstance(count, bool) or count < 1:
            raise ConfigError(f"{at}: linspace: expected [start, stop, count] with a whole count >= 1")
    elif isinstance(value, list):
        count = len(value)
    else:
        raise ConfigError(f"{at}: expected a non-empty list of values or {{ linspace = [start, stop, count] }}")
    if count > MAX_VALUES_PER_KEY:
        raise ConfigError(f"{at}: {count:,} values; a key takes at most {MAX_VALUES_PER_KEY:,} (each is checked "
                          "against the bench config before any run)")
    return count


def _check_size(where: str, grid: dict[str, Any], samples: int) -> None:
    """The campaign's run count, from the grid's counts times samples (exact integers), bounded."""
    size = samples
    for key, value in grid.items():
        size *= _grid_count(where, key, value)
        if size > MAX_CAMPAIGN_RUNS:
            counts = " x ".join(f"{_grid_count(where, k, v):,}" for k, v in grid.items())
            raise ConfigError(f"{where}: the grid ({counts}) times samples = {samples:,} is more than "
                              f"{MAX_CAMPAIGN_RUNS:,} runs: {SIZE_REASON}")


def _grid_values(where: str, key: str, value: Any) -> tuple[Any, ...]:
    at = f"{where}: grid.\"{key}\""
    if isinstance(value, dict):
        if set(value) != {"linspace"} or not isinstance(value["linspace"], list) or len(value["linspace"]) != 3:
            raise ConfigError(f"{at}: expected a list of values or {{ linspace = [start, stop, count] }}")
        start, stop, count = value["linspace"]
        if not isinstance(count, int) or count < 1 or not all(isinstance(v, (int, float)) for v in (start, stop)):
            raise ConfigError(f"{at}: linspace: expected [start, stop, count] with a whole count >= 1")
        return tuple(float(f"{v:.12g}") for v in np.linspace(start, stop, count))   # 0.15, not 0.15000000000000002
    if not isinstance(value, list) or not value:
        raise ConfigError(f"{at}: expected a non-empty list of values or {{ linspace = [start, stop, count] }}")
    for item in value:
        if not isinstance(item, (bool, int, float, str)):
            raise ConfigError(f"{at}: expected numbers, booleans or strings, got {item!r}")
    return tuple(value)


def _random_key(where: str, key: str, value: Any) -> RandomKey:
    at = f"{where}: random.\"{key}\""
    names = ", ".join(d.value for d in Distribution)
    if not isinstance(value, dict) or len(value) != 1:
        raise ConfigError(f"{at}: expected {{ DISTRIBUTION = [parameters] }} with one of {names}")
    (name, params), = value.items()
    try:
        distribution = Distribution(name)
    except ValueError:
        raise ConfigError(f"{at}: unknown distribution {name!r}; known: {names}") from None
    if not isinstance(params, list) or not params:
        raise ConfigError(f"{at}: {name}: expected a list of parameters")
    if distribution is Distribution.CHOICE:
        if len(params) > MAX_VALUES_PER_KEY or not all(isinstance(p, (bool, int, float, str)) for p in params):
            raise ConfigError(f"{at}: choice: expected at most {MAX_VALUES_PER_KEY:,} numbers, booleans or strings")
    else:
        if len(params) != 2 or not all(isinstance(p, (int, float)) and not isinstance(p, bool) for p in params):
            raise ConfigError(f"{at}: {name}: expected two numbers, got {params!r}")
        if distribution is Distribution.INTEGERS and not all(isinstance(p, int) for p in params):
            raise ConfigError(f"{at}: integers: expected two integers [low, high), got {params!r}")
        if params[1] < params[0] or (distribution is Distribution.INTEGERS and params[1] == params[0]):
            raise ConfigError(f"{at}: {name}: expected low < high (mean, sd >= 0), got {params!r}")
    return RandomKey(key, distribution, tuple(params))


def _check_keys(campaign: Campaign) -> None:
    """Each swept value, alone on the fixed overrides, must make a valid config (exit 2 before any run)."""
    try:
        raw = tomllib.loads(campaign.config_text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{campaign.config_source}: not valid TOML: {exc}") from exc
    where = f"{campaign.source} (config {campaign.config_source})"
    base = copy.deepcopy(raw)
    for item in campaign.fixed:
        apply_override(base, item, where)
    base_config = parse_config(base, where)
    trials: list[tuple[str, Any]] = [(k, v) for k, values in campaign.grid for v in values]
    for r in campaign.random:
        if r.distribution is Distribution.CHOICE:
            trials += [(r.key, v) for v in r.parameters]
        elif r.distribution is Distribution.NORMAL:
            trials.append((r.key, float(r.parameters[0])))
        else:
            trials += [(r.key, r.parameters[0]), (r.key, r.parameters[1] - (r.distribution is Distribution.INTEGERS))]
    schedule_trials = [(k, v) for k, v in trials if k.startswith(SCHEDULE_PREFIX)]
    for key, value in trials:
        if key.startswith(SCHEDULE_PREFIX):
            continue
        trial = copy.deepcopy(base)
        apply_override(trial, f"{key}={toml_value(value)}", where)
        parse_config(trial, f"{where}, {key} = {value!r}")
    _check_schedule(campaign, base_config, schedule_trials)


def _check_schedule(campaign: Campaign, base_config: Any, trials: list[tuple[str, Any]]) -> None:
    """The schedule's placeholders against the swept `schedule.*` keys, and each swept value,
    filled in with the other keys' first values, a schedule this bench can run (exit 2 before any
    run, naming the schedule's line)."""
    from hilbench.scenario.schedule import check_schedule, parse_schedule
    from hilbench.devices.targets import DEFAULT_TARGET

    where = campaign.source
    swept = [k for k in campaign.swept_keys if k.startswith(SCHEDULE_PREFIX)]
    if not campaign.schedule_text:
        if swept:
            raise ConfigError(f"{where}: {swept[0]}: a schedule.* key fills a schedule's {{NAME}}, but the campaign "
                              "has no schedule")
        return
    names = set(_PLACEHOLDER.findall(schedule_line(campaign.schedule_text)))   # comments left out
    for name in sorted(names):
        if SCHEDULE_PREFIX + name not in swept:
            raise ConfigError(f"{campaign.schedule_source}: {{{name}}}: not a swept key; sweep "
                              f"\"{SCHEDULE_PREFIX}{name}\" in [grid] or [random]")
    for key in swept:
        if key[len(SCHEDULE_PREFIX):] not in names:
            raise ConfigError(f"{where}: {key}: the schedule has no {{{key[len(SCHEDULE_PREFIX):]}}} to fill")
    first: dict[str, Any] = {}
    for key, value in trials:
        first.setdefault(key, value)
    for key, value in trials or [("", None)]:
        values = {**first, **({key: value} if key else {})}
        try:
            schedule = parse_schedule(fill_schedule(campaign.schedule_text, values.items()), campaign.schedule_source)
            check_schedule(schedule, base_config, DEFAULT_TARGET, None, realtime_rig=False)
        except ConfigError as exc:
            raise ConfigError(f"{exc}" + (f" (with {key} = {value!r})" if key else "")) from None
