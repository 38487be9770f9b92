"""Configuration layer: the typed objects a bench TOML file is parsed into.

Each section is a frozen dataclass. A field's metadata says what the TOML value must be
(`kind`: a type, `float`, `int | None`, `Matrix`, `Steps`, `StrMap`, ...) and what range is
possible (`check`), so `load.py` can validate every key in one place and say which file and key
is wrong. Units are in the field docs; keys follow the symbols of
the lab handout (robot.mc, controller.T, ...).
"""

from __future__ import annotations

import dataclasses
import enum
import math
import types
from dataclasses import Field, dataclass, field, fields
from typing import TYPE_CHECKING, Any, Callable, NewType, get_args

from hilbench.core.plugins import PLANTS_GROUP, entry_point_names

if TYPE_CHECKING:   # pragma: no cover
    import numpy as np

Matrix = tuple[tuple[float, ...], ...]   # a number (1x1), a list (diagonal) or a list of rows in TOML
Steps = NewType("Steps", Matrix)          # [[t_s, value], ...] with increasing times from 0
StrMap = tuple[tuple[str, str], ...]      # a TOML table of name = "string", in file order
ValueMap = tuple[tuple[str, float | int | bool], ...]   # a TOML table of name = number or boolean
StrList = NewType("StrList", tuple[str, ...])   # a TOML list of strings
MAP_KINDS = (StrMap, ValueMap)


def spec(default: Any, kind: Any, check: Callable[[Any], bool] | None = None, expect: str = "",
         doc: str = "", path: bool = False) -> Any:
    """A config field: its default, its TOML kind (a type; `X | None` for a key that may be left
    unset) and an optional range check with its wording. path: the value names a file or folder
    (config/load.py resolve_path makes it absolute when the config is read)."""
    return field(default=default, metadata={"kind": kind, "check": check, "expect": expect, "doc": doc, "path": path})


def field_kind(f: Field[Any]) -> tuple[Any, bool]:
    """A config field's kind without its `| None`, and whether it may be None."""
    kind = f.metadata["kind"]
    if isinstance(kind, types.UnionType) and type(None) in get_args(kind):
        (inner,) = (a for a in get_args(kind) if a is not type(None))
        return inner, True
    return kind, False


def _positive(value: float) -> bool:
    return value > 0


def _non_negative(value: float) -> bool:
    return value >= 0


def _finite(value: float) -> bool:
    return math.isfinite(value)


@dataclass(frozen=True)
class RobotConfig:
    """The Type I robot: cart-pendulum driven through a wheel by a geared DC motor (docs/reference/configuration.md)."""

    mc: float = spec(1.0, float, _positive, "a mass in kg > 0", "cart mass with motor, gearbox, wheels [kg]")
    mp: float = spec(0.2, float, _positive, "a mass in kg > 0", "pendulum mass [kg]")
    l: float = spec(0.3, float, _positive, "a length in m > 0", "pivot to pendulum centre of mass [m]")
    J: float | None = spec(None, float | None, _non_negative, "an inertia in kg m^2 >= 0",
                           "pendulum inertia about its centre of mass [kg m^2]; default mp*l^2/3")
    dc: float = spec(0.5, float, _non_negative, "a damping in N s/m >= 0", "cart viscous damping [N s/m]")
    dp: float = spec(0.002, float, _non_negative, "a damping in N m s >= 0", "pendulum viscous damping [N m s]")
    r: float = spec(0.03, float, _positive, "a radius in m > 0", "wheel radius [m]")
    K: float = spec(0.03, float, _positive, "a motor constant in N m/A > 0", "motor gyrator constant [N m/A]")
    N: float = spec(5.0, float, _positive, "a gear ratio > 0", "gear ratio [-]")
    R: float = spec(2.0, float, _positive, "a resistance in ohm > 0", "armature resistance [ohm]")
    L: float = spec(0.002, float, _positive, "an inductance in H > 0", "armature inductance [H]")
    g: float = spec(9.81, float, _positive, "an acceleration in m/s^2 > 0", "gravity [m/s^2]")

    @property
    def J_kgm2(self) -> float:
        """Pendulum inertia about its centre of mass, defaulting to a uniform rod's mp*l^2/3."""
        return self.J if self.J is not None else self.mp * self.l**2 / 3.0


@dataclass(frozen=True)
class ControllerConfig:
    """The delta-u MPC of the handout (eqs. 9-17) and the MCU task that runs it."""

    T: float = spec(0.01, float, _positive, "a sample time in s > 0", "MPC sample time [s]")
    horizon: int = spec(20, int, lambda n: n >= 1, "an integer >= 1", "control horizon N [steps]")
    Qy: Matrix = spec(((10.0,),), Matrix, None, "", "output (cart velocity) error weight [(m/s)^-2]")
    Ru: Matrix = spec(((0.01,),), Matrix, None, "", "input change weight [V^-2]")
    u_min: float = spec(-12.0, float, _finite, "a voltage in V", "lower armature voltage bound [V]")
    u_max: float = spec(12.0, float, _finite, "a voltage in V", "upper armature voltage bound [V]")
    qp_max_iter: int = spec(50, int, lambda n: n >= 1, "an integer >= 1", "QP active-set iteration cap")
    constrained: bool = spec(True, bool, None, "", "false: unconstrained MPC clipped to the bounds (handout part 1)")


@dataclass(frozen=True)
class ObserverConfig:
    """Steady-state Kalman predictor designed like MATLAB's kalmd (continuous noise)."""

    Qo: Matrix = spec(tuple(tuple(q if i == j else 0.0 for j in range(5)) for i, q in enumerate((1e-2, 1e-1, 1e-6, 1e-6, 1e-1))),
                      Matrix, None, "", "continuous process noise intensity on [v, omega, x, theta, I], 5x5 or its diagonal")
    Ro: Matrix | None = spec(None, Matrix | None, None, "",
                             "continuous measurement noise intensity 2x2 or diagonal; default: quantisation "
                             "(lsb^2/12 of encoder and potentiometer) times T")


@dataclass(frozen=True)
class SensorsConfig:
    """The signals the bench emulates towards the MCU and reads back from it."""

    encoder_counts_per_rev: int = spec(2048, int, lambda n: n >= 1, "an integer >= 1",
                                       "quadrature events per wheel revolution")
    encoder_counter_bits: int = spec(16, int, lambda n: n in (16, 32), "16 or 32",
                                     "width of the MCU's timer in encoder mode (TIM3/TIM4: 16)")
    pot_range_deg: float = spec(120.0, float, _positive, "an angle in deg > 0",
                                "potentiometer: 0..vref volts <-> -range..+range degrees of theta")
    vref_volts: float = spec(3.3, float, _positive, "a voltage in V > 0", "ADC/DAC reference voltage [V]")
    adc_bits: int = spec(12, int, lambda n: 6 <= n <= 16, "an integer in 6..16", "potentiometer ADC resolution")
    dac_bits: int = spec(12, int, lambda n: 6 <= n <= 16, "an integer in 6..16", "motor command DAC resolution")
    motor_volts_min: float = spec(-12.0, float, _finite, "a voltage in V", "armature voltage at DAC 0 V [V]")
    motor_volts_max: float = spec(12.0, float, _finite, "a voltage in V", "armature voltage at DAC vref [V]")
    pot_noise_volts: float = spec(0.0, float, _non_negative, "a standard deviation in V >= 0",
                                  "white noise added to the potentiometer voltage [V rms]")


PLANT_KINDS = ("native", "fmu")
# The bench's plant signals: the input first, then the outputs in the Plant's (state) order.
PLANT_SIGNALS = ("u_volts", "v", "omega", "x", "theta", "current")


@dataclass(frozen=True)
class PlantConfig:
    """How the plant is simulated: the native integrator, or an FMI 2.0/3.0 co-simulation FMU."""

    kind: str = spec("native", str, lambda s: s in PLANT_KINDS or s in entry_point_names(PLANTS_GROUP),
                     " or ".join(f'"{k}"' for k in PLANT_KINDS) + " (or a plant plugin's kind: hilbench.physics.plants)",
                     "plant backend (a package may add one through the entry point group hilbench.physics.plants)")
    dt: float = spec(0.001, float, _positive, "a step in s > 0", "plant integration step [s] (the FMU's communication step)")
    seed: int = spec(0, int, None, "", "seed of every random source of a run (sensor noise)")
    path: str | None = spec(None, str | None, lambda s: bool(s), "a file name", "kind = fmu: the .fmu file, relative to the config file (given with --set: to the working directory)", path=True)
    build_from: str | None = spec(None, str | None, lambda s: bool(s), "a folder name",
                                  "kind = fmu: FMU source folder (fmus/<name>), relative to the config file (given with --set: "
                                  "to the working directory); the run "
                                  "builds `path` from it when `path` is missing or older than its sources", path=True)
    fmi_version: int = spec(2, int, lambda n: n in (2, 3), "2 or 3", "kind = fmu: FMI version built from build_from")
    map: StrMap = spec((), StrMap, None, "",
                       "kind = fmu: bench signal -> FMU variable name; a signal not named maps to the FMU variable "
                       "of the same name")
    robot_parameters: bool = spec(True, bool, None, "",
                                  "kind = fmu: set the FMU parameters named like [robot]'s symbols and scenario "
                                  "theta0, x0 from this config (false for an FMU that has other parameters)")
    isolate: bool | None = spec(None, bool | None, None, "",
                                "kind = fmu: run the FMU's binary in a worker process behind a per-step watchdog, so "
                                "its crash, exit or hang is a fault of the run; default: true unless the bench builds "
                                "the FMU itself from build_from; false: in the bench's process (faster, for a "
                                "trusted FMU)")
    step_timeout_s: float = spec(5.0, float, _positive, "a duration in s > 0",
                                 "kind = fmu, isolated: the watchdog; a step or reset that takes longer is a fault "
                                 "and the worker is killed [s]")
    parameters: ValueMap = spec((), ValueMap, None, "",
                                "kind = fmu: start values of FMU variables, set before initialisation (after "
                                "robot_parameters, so they win); --set plant.parameters.NAME=VALUE")

    @property
    def variable_map(self) -> dict[str, str]:
        """Every bench signal -> the FMU variable it is bound to."""
        named = dict(self.map)
        return {signal: named.get(signal, signal) for signal in PLANT_SIGNALS}


@dataclass(frozen=True)
class ScenarioConfig:
    """The lab's test: eq. 18's cart velocity reference from a start at the initial conditions."""

    duration: float = spec(30.0, float, _positive, "a duration in s > 0", "run length after the trigger [s]")
    theta0: float = spec(0.05, float, lambda v: abs(v) < math.pi / 2, "an angle in rad with |theta0| < pi/2",
                         "initial pendulum angle from upright [rad]")
    x0: float = spec(0.0, float, _finite, "a position in m", "initial cart position [m]")
    v_ref: Steps = spec(((0.0, 0.0), (10.0, 1.0), (20.0, 0.0)), Steps, None, "",
                         "piecewise-constant cart velocity reference as [t_s, v_mps] steps (eq. 18)")


@dataclass(frozen=True)
class VerdictConfig:
    """Acceptance limits of a run."""

    theta_max_abs_rad: float = spec(0.35, float, _positive, "an angle in rad > 0",
                                    "the pendulum never leans further than this [rad]")
    theta_final_abs_rad: float = spec(0.02, float, _positive, "an angle in rad > 0",
                                      "largest |theta| over the run's last theta_settle_window_s [rad]")
    theta_settle_window_s: float = spec(1.0, float, _positive, "a duration in s > 0",
                                        "theta_settled looks at this last part of the run [s]; a run shorter "
                                        "than twice it is too short to judge settling (the check says so)")
    v_track_err_mean_mps: float = spec(0.1, float, _positive, "a speed in m/s > 0",
                                       "mean |v - v_ref| over the run [m/s]")
    u_tolerance_volts: float = spec(1e-6, float, _non_negative, "a voltage in V >= 0",
                                    "allowed excess of |u| over the controller bounds [V]")
    # Real-time rigs (0 in lockstep): a run that lost its pace fails, each as a fraction of the run.
    rt_overrun_fraction_max: float = spec(0.01, float, lambda v: 0 <= v <= 1, "a fraction in 0..1",
                                          "largest share of plant ticks whose deadline had passed when the "
                                          "loop came to them")
    missed_tick_fraction_max: float = spec(0.01, float, lambda v: 0 <= v <= 1, "a fraction in 0..1",
                                           "largest share of the run's plant ticks skipped because the wall "
                                           "clock had passed them")
    missed_reply_fraction_max: float = spec(0.01, float, lambda v: 0 <= v <= 1, "a fraction in 0..1",
                                            "largest share of ticks whose reply did not come within the "
                                            "transport's reply timeout (values held)")


F446_START_METHODS = ("console", "trigger")
F446_READY_WHEN = ("first_output", "boot_delay")
F446_TIMERS = ("TIM2", "TIM3", "TIM4", "TIM5")
F446_USARTS = ("USART1", "USART2", "USART3", "UART4", "UART5", "USART6")


_F446_PORTS = tuple(f"P{port}" for port in "ABCDEFGH")   # GPIOA-H


def _pin_name(name: str) -> bool:
    return len(name) in (3, 4) and name[:2] in _F446_PORTS and name[2:].isdigit() and int(name[2:]) < 16


# The lab's console line of one task tick ("MPC 12: 18981 cycles, 112 us, qp 0"; " (cap)" when the
# QP hit its iteration cap): f446.telemetry_pattern's and a rig's console.pattern's default.
LAB_TELEMETRY_PATTERN = (r"^MPC (?P<tick>\d+): (?P<cycles>\d+) cycles, (?P<us>\d+) us, qp (?P<qp>\d+)"
                         r"(?P<cap> \(cap\))?")


# f446.telemetry_pattern's default: the task lines students print, case-insensitive, its parts in
# this order, each optional: a tick number after MPC, tick, task, step or k (`MPC 12:`, `tick 99:`,
# `k=7`), a number followed by `cycles` (or `cyc`), one followed by `us` (`µs`), one followed by
# `ms`, `qp N`, `(cap)`. A line must hold one such timed number. It reads `MPC 12: 18981 cycles,
# 112 us, qp 0`, `tick 99: 1273 cycles, 7 us`, `tick 12: 1834 cycles 10.19 us, qp 3`,
# `compute 0.25 ms`. (Optional groups in sequence: a third of the cost of one lookahead per group.)
COMMON_TELEMETRY_PATTERN = (
    r"(?i)^(?=.*?\d\s*(?:cycles?|cyc|us|µs|μs|ms)\b)"
    r"(?:.*?\b(?:mpc|tick|task|step|k)\s*[#=]?\s*(?P<tick>\d+)\b)?"
    r"(?:.*?\b(?P<cycles>\d+)\s*(?:cycles?|cyc)\b)?"
    r"(?:.*?\b(?P<us>\d+(?:\.\d+)?)\s*(?:us|µs|μs)\b)?"
    r"(?:.*?\b(?P<ms>\d+(?:\.\d+)?)\s*ms\b)?"
    r"(?:.*?\bqp\b[^\d\n]{0,12}?(?P<qp>\d+))?"
    r"(?:.*?(?P<cap>\(cap\)))?")


def _regex(text: str) -> bool:
    import re
    try:
        re.compile(text)
    except re.error:
        return False
    return True


F446_CONSOLES = ("bench", "pty")


@dataclass(frozen=True)
class F446Config:
    """`--target f446`: how the emulated STM32F446 is wired to the bench and started (the lab's wiring)."""

    encoder_timer: str = spec("TIM3", str, lambda s: s in F446_TIMERS, " or ".join(F446_TIMERS),
                              "timer in encoder mode that counts the wheel's quadrature edges")
    encoder_pins: tuple[str, ...] = spec(("PA6", "PA7"), StrList, lambda p: len(p) == 2 and all(map(_pin_name, p)),
                                         "two pin names like [\"PA6\", \"PA7\"]", "the encoder's A and B lines (timer CH1, CH2)")
    pot_pin: str = spec("PA0", str, _pin_name, "a pin name like \"PA0\"", "potentiometer pin (ADC1 input)")
    dac_pin: str = spec("PA4", str, lambda s: s in ("PA4", "PA5"), "\"PA4\" (DAC channel 1) or \"PA5\" (channel 2)",
                        "motor command: the DAC output pin")
    trigger_pin: str = spec("PA12", str, _pin_name, "a pin name like \"PA12\"",
                            "the active-low trigger line (open drain, the bench's pull-up)")
    console_usart: str = spec("USART2", str, lambda s: s in F446_USARTS, " or ".join(F446_USARTS),
                              "the console USART (baud rate: whatever the firmware programs)")
    start: str = spec("console", str, lambda s: s in F446_START_METHODS, " or ".join(F446_START_METHODS),
                      "how the controller is started: type start_command on the console, or the bench pulls the "
                      "trigger pin low")
    start_command: str = spec("MPC start", str, lambda s: bool(s.strip()), "a non-empty command",
                              "start = console: the line typed (the bench's `MPC start`)")
    ready_when: str = spec("first_output", str, lambda s: s in F446_READY_WHEN, " or ".join(F446_READY_WHEN),
                           "the firmware can hear the start: once its console output went quiet (20 character times at "
                           "its baud rate), or after boot_delay_s")
    boot_delay_s: float = spec(0.05, float, _non_negative, "a time in s >= 0",
                               "ready_when = boot_delay: virtual seconds from reset before the start")
    boot_timeout_s: float = spec(2.0, float, _positive, "a time in s > 0",
                                 "the firmware must be ready (and answer the start) within this virtual time")
    task_timeout_s: float = spec(1.0, float, _positive, "a time in s > 0",
                                 "after the trigger, the first task tick (a DAC write) or telemetry line must come "
                                 "within this virtual time")
    telemetry_pattern: str = spec(COMMON_TELEMETRY_PATTERN, str, _regex, "a Python regular expression",
                                  "console line of one task tick, the firmware's own figure beside the chip's; "
                                  "groups tick, cycles (or us, ms), qp, cap (optional); the default reads the "
                                  "common forms (`tick 12: 1834 cycles 10.19 us, qp 3`)")
    hse_hz: float = spec(8e6, float, _positive, "a frequency in Hz > 0",
                         "HSE input (the Nucleo's ST-LINK MCO: 8 MHz)")
    strict: bool = spec(False, bool, None, "", "rule-check warnings (RM0390, datasheet) end the run as faults "
                        "(`--strict`)")
    lenient: bool = spec(False, bool, None, "", "an access to a register or feature the model does not implement "
                         "is a warning (read as 0, write ignored) instead of the end of the run (`--lenient`)")
    elf: str | None = spec(None, str | None, lambda s: bool(s), "a file name",
                           "the STM32F446 ELF to run, relative to the config file (`--elf`); default: the board "
                           "ELF `make -C firmware arm` builds for the config's design", path=True)
    gdb: str | None = spec(None, str | None, lambda s: bool(s.strip()), "[HOST:]PORT, e.g. \"3333\"",
                           "serve the GDB remote protocol on this address (HOST 127.0.0.1 unless given; `--gdb`)")
    gdb_wait: bool = spec(False, bool, None, "", "with gdb: the core waits halted at reset for the debugger "
                          "(`--gdb-wait`)")
    console: str = spec("bench", str, lambda s: s in F446_CONSOLES, " or ".join(F446_CONSOLES),
                        "bench: the console is the bench's only; pty: also a pseudo-terminal whose path is printed "
                        "(`--console pty`; paced, the student types the start command there)")
    profile: str | None = spec(None, str | None, lambda s: bool(s.strip()), "a file name",
                               "write the cycles per function as a speedscope JSON file, relative to the working directory "
                               "(`--profile`)")
    profile_tick: str = spec("mpc_app_tick", str, lambda s: bool(s.strip()), "a function name",
                             "with profile: the task function whose every entry starts a profile tick")


def _fraction(value: float) -> bool:
    return 0.0 <= value <= 1.0


def _gain_error(value: float) -> bool:
    return -1.0 < value < 1.0


class FaultStream(enum.IntEnum):
    """Which seeded random stream a fault draws from: numpy's default_rng([plant.seed, stream]).
    The potentiometer noise keeps default_rng(plant.seed) (sensors/signals.py), as before faults."""

    SPREAD = 1
    ENCODER = 2
    TASK_JITTER = 3
    LINK_DROP = 4


def fault_rng(seed: int, stream: FaultStream) -> "np.random.Generator":
    import numpy as np

    return np.random.default_rng([seed, int(stream)])


@dataclass(frozen=True)
class FaultsConfig:
    """Faults injected into a run and variation of the plant (docs/reference/configuration.md, "[faults]").

    Every key's default injects nothing. Random faults draw from streams seeded by plant.seed
    (one stream per fault), so a run is repeatable. The design (observer, MPC) always uses the
    nominal [robot]; the spread and the faults act on the plant and the wires only.
    """

    robot_scale: ValueMap = spec((), ValueMap, None, "",
                                 "plant parameter spread, relative: [robot] NAME -> factor [-] on the plant's value "
                                 "(faults.robot_scale.mc=1.2 is a 20 % heavier cart)")
    robot_offset: ValueMap = spec((), ValueMap, None, "",
                                  "plant parameter spread, absolute: [robot] NAME -> offset in the key's unit, added "
                                  "after robot_scale")
    robot_sigma_rel: ValueMap = spec((), ValueMap, None, "",
                                     "plant parameter spread, random: [robot] NAME -> relative standard deviation [-] "
                                     "of a seeded Gaussian factor 1 + sigma N(0, 1), applied after the others")
    pot_noise_volts: float = spec(0.0, float, _non_negative, "a standard deviation in V >= 0",
                                  "white noise on the potentiometer voltage [V rms], combined with "
                                  "sensors.pot_noise_volts as sqrt(a^2 + b^2)")
    encoder_missed_per_s: float = spec(0.0, float, _non_negative, "a rate in counts/s >= 0",
                                       "encoder edges lost while the wheel turns [counts/s, Poisson]")
    encoder_extra_per_s: float = spec(0.0, float, _non_negative, "a rate in counts/s >= 0",
                                      "spurious encoder edges in the direction of motion [counts/s, Poisson]")
    adc_offset_volts: float = spec(0.0, float, _finite, "a voltage in V", "ADC offset error on the potentiometer [V]")
    adc_gain_error: float = spec(0.0, float, _gain_error, "a relative error in (-1, 1)",
                                 "ADC gain error [-]: the ADC converts (1 + e) v + offset")
    dac_offset_volts: float = spec(0.0, float, _finite, "a voltage in V", "DAC output offset error [V]")
    dac_gain_error: float = spec(0.0, float, _gain_error, "a relative error in (-1, 1)",
                                 "DAC gain error [-]: the DAC pin carries (1 + e) v + offset")
    dac_delay_s: float = spec(0.0, float, _non_negative, "a delay in s >= 0",
                              "delay of the DAC output before the motor drive [s], rounded to whole plant steps")
    disturbance_torque_nm: float = spec(0.0, float, _finite, "a torque in N m",
                                        "constant disturbance torque on the pendulum joint [N m], + tilts theta up")
    push_time_s: float = spec(0.0, float, _non_negative, "a time in s >= 0",
                              "time of the impulse push on the pendulum [s after the trigger]")
    push_impulse_nms: float = spec(0.0, float, _finite, "an angular impulse in N m s",
                                   "angular impulse of the push [N m s], given over the one plant step at push_time_s")
    coulomb_friction_n: float = spec(0.0, float, _non_negative, "a force in N >= 0",
                                     "Coulomb friction on the cart [N], opposing the sign of v")
    motor_deadzone_volts: float = spec(0.0, float, _non_negative, "a voltage in V >= 0",
                                       "motor dead-zone [V]: |u| below it drives nothing, above it u - sign(u) dz")
    task_jitter_s: float = spec(0.0, float, _non_negative, "a time in s >= 0",
                                "jitter of the control task's period [s]: each tick fires up to this late "
                                "(uniform, seeded), deadlines still counted from the arming time")
    link_drop_probability: float = spec(0.0, float, _fraction, "a probability in 0..1",
                                        "dropped ticks on the link [-]: each plant tick's exchange is lost with this "
                                        "probability and the bench holds the last answer (a rig link or the emulated MCU)")

    def active(self) -> dict[str, object]:
        """The faults this run injects: every key away from its default, by name (maps as dicts)."""
        out: dict[str, object] = {}
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if value != f.default:
                out[f.name] = dict(value) if isinstance(value, tuple) else value
        return out


@dataclass(frozen=True)
class BenchConfig:
    """A whole bench: robot, controller, observer, sensors, plant, scenario and verdict."""

    name: str
    source: str
    robot: RobotConfig
    controller: ControllerConfig
    observer: ObserverConfig
    sensors: SensorsConfig
    plant: PlantConfig
    scenario: ScenarioConfig
    verdict: VerdictConfig
    f446: F446Config = F446Config()
    faults: FaultsConfig = field(default_factory=FaultsConfig)


SECTIONS: dict[str, type] = {
    "robot": RobotConfig,
    "controller": ControllerConfig,
    "observer": ObserverConfig,
    "sensors": SensorsConfig,
    "plant": PlantConfig,
    "scenario": ScenarioConfig,
    "verdict": VerdictConfig,
    "f446": F446Config,
    "faults": FaultsConfig,
}

# Every key whose value names a file or folder (`spec(..., path=True)`), as "section.key".
PATH_KEYS: tuple[str, ...] = tuple(f"{name}.{f.name}" for name, cls in SECTIONS.items() for f in fields(cls)
                                   if f.metadata.get("path"))


# ---------------------------------------------------------------------------------------------
# Bounds: every size and rate a config can ask for, with the reason for its limit. `load.py`
# checks them in one place (after the kind and `check` of each field), before anything is
# designed, built or run, so an input that would blow up memory, time or the C build is refused
# with exit 2. Keys are "section.key"; a matrix's bound applies to each entry, and
# "scenario.v_ref.t_s" / ".v_mps" to the two columns of the reference steps.


@dataclass(frozen=True)
class Bound:
    """Inclusive limits of a number (None: no limit on that side) and why they are there."""

    min: float | None
    max: float | None
    reason: str

    def holds(self, value: float) -> bool:
        return (self.min is None or value >= self.min) and (self.max is None or value <= self.max)

    def expect(self) -> str:
        if self.min is not None and self.max is not None:
            return f"a value in [{_number(self.min)}, {_number(self.max)}]"
        return f"a value >= {_number(self.min)}" if self.min is not None else f"a value <= {_number(self.max)}"


def _number(x: float | None) -> str:
    """A limit as written in messages and docs/reference/configuration.md: integers exactly, floats short."""
    return str(x) if isinstance(x, int) else f"{x:g}"


MAX_DURATION_S = 3600.0
MAX_PLANT_STEPS = 5_000_000
MAX_HORIZON = 181
MAX_TEXT_CHARS = 4096
MAX_TABLE_ENTRIES = 1000

_ROBOT = "a bench-top robot's parameter; far outside it the model's products (e.g. mp*l^2) overflow or underflow"
_VOLTS = "the firmware holds volts as float32; +-1000 V is beyond any lab amplifier"
_WEIGHT = "a weight beyond 1e12 leaves the float32 firmware's QP no significant digits"
BOUNDS: dict[str, Bound] = {
    "robot.mc": Bound(1e-6, 1e3, _ROBOT),
    "robot.mp": Bound(1e-6, 1e3, _ROBOT),
    "robot.l": Bound(1e-6, 100.0, _ROBOT),
    "robot.J": Bound(None, 1e3, _ROBOT),
    "robot.dc": Bound(None, 1e6, _ROBOT),
    "robot.dp": Bound(None, 1e6, _ROBOT),
    "robot.r": Bound(1e-6, 10.0, _ROBOT),
    "robot.K": Bound(1e-6, 100.0, _ROBOT),
    "robot.N": Bound(1e-6, 1e4, _ROBOT),
    "robot.R": Bound(1e-6, 1e6, _ROBOT),
    "robot.L": Bound(1e-6, 100.0, _ROBOT),
    "robot.g": Bound(1e-6, 100.0, _ROBOT),
    "controller.T": Bound(1e-4, 1.0, "the MCU task runs at 1 Hz to 10 kHz (the lab's is 100 Hz)"),
    "controller.horizon": Bound(1, MAX_HORIZON, "the QP's N x N float32 workspace alone takes 4 N^2 bytes: "
                                "beyond 181 it can never fit the STM32F446's 128 KB RAM"),
    "controller.Qy": Bound(-1e12, 1e12, _WEIGHT),
    "controller.Ru": Bound(-1e12, 1e12, _WEIGHT),
    "controller.u_min": Bound(-1e3, 1e3, _VOLTS),
    "controller.u_max": Bound(-1e3, 1e3, _VOLTS),
    "controller.qp_max_iter": Bound(1, 100_000, "the firmware counts iterations in a C int, and 1e5 "
                                    "iterations of an N = 181 QP already take far longer than a task period"),
    "observer.Qo": Bound(-1e12, 1e12, _WEIGHT),
    "observer.Ro": Bound(-1e12, 1e12, _WEIGHT),
    "sensors.encoder_counts_per_rev": Bound(1, 1 << 20, "quadrature encoders stop well below 2^20 events per "
                                            "revolution, and the firmware's rad per count is a float32"),
    "sensors.pot_range_deg": Bound(None, 180.0, "the potentiometer spans at most +-180 degrees of theta"),
    "sensors.vref_volts": Bound(None, 50.0, "an ADC/DAC reference voltage; beyond 50 V it is no MCU's"),
    "sensors.motor_volts_min": Bound(-1e3, 1e3, _VOLTS),
    "sensors.motor_volts_max": Bound(-1e3, 1e3, _VOLTS),
    "sensors.pot_noise_volts": Bound(None, 10.0, "noise larger than 10 V rms swamps any ADC reference"),
    "plant.dt": Bound(1e-6, 1.0, "a plant step of at least 1 us: the bench keeps every step in memory and "
                      "takes microseconds per step"),
    "plant.step_timeout_s": Bound(1e-3, MAX_DURATION_S, "a watchdog between 1 ms and the longest run"),
    "plant.seed": Bound(0, 2**63 - 1, "numpy's random generators take a non-negative 64-bit seed"),
    "scenario.duration": Bound(None, MAX_DURATION_S, "one hour at most: a run is kept in memory "
                               f"(at most {MAX_PLANT_STEPS:,} plant steps, 112 B each)"),
    "scenario.x0": Bound(-1e3, 1e3, "a start position of a cart on a lab track [m]"),
    "scenario.v_ref.t_s": Bound(0.0, MAX_DURATION_S, "a step time within the longest run; the firmware holds "
                                "it as an int32 task tick"),
    "scenario.v_ref.v_mps": Bound(-100.0, 100.0, "a cart velocity reference [m/s] the float32 firmware previews"),
    "verdict.theta_settle_window_s": Bound(None, MAX_DURATION_S, "a window within the longest run"),
}
"""Numeric bounds, keyed by "section.key"."""

SIZE_BOUNDS: dict[str, int] = {
    "scenario.v_ref": MAX_TABLE_ENTRIES,
    "plant.parameters": MAX_TABLE_ENTRIES,
    "plant.map": MAX_TABLE_ENTRIES,
}
"""Most entries a list or table may have (each is written into the firmware header or an FMU call)."""
