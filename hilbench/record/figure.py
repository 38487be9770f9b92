"""Record layer: the figure a student hands in, from a recording (`replay --png`) or a run (`run --png`).

One page, drawn headless with matplotlib (no pyplot, no global state):
- the title: the config's name and PASS/FAIL; below it the design (hash, horizon N, period T,
  weights Qy and Ru), the controller and the run's status, and the failed checks if any;
- the plant's states and input against time, each with the verdict's limits drawn on it: the
  +-theta_max band and the settling box over the last second on theta, the reference and the
  mean tracking error on v, the voltage bounds on u; each limit says whether it held;
- the observer's error: its estimate mu(k+1|k) (the MCU stream's `mu_<state>`) minus the
  plant's true state one task period later, per state, in that state's unit;
- every change made to the running experiment (calibrations, pushes: the events that are not
  the run's own, `channels.is_change`) as a numbered line on every time axis, listed under the
  plots; overruns, faults, aborts and recorder failures as red lines.

The format follows the file's extension: .png, .pdf, .svg (and the others matplotlib writes).
"""

from __future__ import annotations

from datetime import datetime, timezone
from pathlib import Path
from typing import TYPE_CHECKING, Any, Mapping, Sequence

import numpy as np

from hilbench.core.errors import ConfigError, HilbenchError, RecordingError
from hilbench.record.base import Event
from hilbench.record.channels import ESTIMATE_PREFIX, PROBLEM_EVENT_KINDS, STATE_UNITS, is_change
from hilbench.core.outputs import check_writable, replaced_atomically
from hilbench.record.interrupts import uninterrupted
from hilbench.record.measurement import FileExport, Measurement
from hilbench.core.status import RunStatus

if TYPE_CHECKING:   # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from hilbench.record.replay import Recording

PNG_DPI = 130
PASS_COLOR, FAIL_COLOR, LIMIT_COLOR = "#1a7f37", "#c62828", "#c62828"
CHANGE_COLOR, PROBLEM_COLOR = "#7b1fa2", "#d32f2f"
SETTLE_WINDOW_S = 1.0            # theta_settled looks at the last second (scenario/verdict.py)
MAX_LISTED_CHANGES = 10
RMS_WINDOW_S = 0.5               # the observer panels' moving RMS envelope
STATE_SYMBOLS = {"v": "v", "omega": r"\omega", "x": "x", "theta": r"\theta", "current": "i"}
OBSERVER_STATES = ("theta", "omega", "v", "x", "current")
STYLE = {"font.size": 9, "axes.titlesize": 10, "axes.titleweight": "bold", "axes.titlelocation": "left",
         "axes.labelsize": 9, "axes.spines.top": False, "axes.spines.right": False, "axes.grid": True,
         "grid.alpha": 0.35, "grid.linewidth": 0.6, "legend.fontsize": 8, "legend.framealpha": 0.85,
         "xtick.labelsize": 8, "ytick.labelsize": 8, "lines.linewidth": 1.1, "svg.fonttype": "path"}
# What ran where, by (controller, target) as RunInfo names them.
RUN_DESCRIPTIONS = {("c", "emulated"): "C firmware (host build) on the emulated MCU",
                    ("python", "emulated"): "Python oracle of the firmware on the emulated MCU",
                    ("c", "qemu"): "C firmware's ARM ELF in qemu-system-arm"}


def supported_formats() -> dict[str, str]:
    """File extensions matplotlib writes (png, pdf, svg, ...) and what they are."""
    from matplotlib.backend_bases import FigureCanvasBase

    return FigureCanvasBase.get_supported_filetypes()


def figure_format(path: Path, error: type[HilbenchError] = RecordingError) -> str:
    """The format named by the file's extension; a clear error for one matplotlib cannot write."""
    formats = supported_formats()
    ext = path.suffix.lower().lstrip(".")
    if ext not in formats:
        problem = f"cannot write a figure as .{ext}" if ext else "no file extension to choose the figure's format by"
        raise error(f"{path}: {problem}; use one of {', '.join('.' + f for f in sorted(formats))} "
                    f"(e.g. .png, .pdf, .svg)")
    return ext


# -- what to draw ---------------------------------------------------------------------------------

def _matrix_text(matrix: Sequence[Sequence[float]]) -> str:
    if len(matrix) == 1 and len(matrix[0]) == 1:
        return f"{matrix[0][0]:g}"
    return "[" + "; ".join(" ".join(f"{v:g}" for v in row) for row in matrix) + "]"


def _checks(measurement: Measurement) -> dict[str, Mapping[str, Any]]:
    checks = (measurement.verdict or {}).get("checks", [])
    return {str(c.get("name")): c for c in checks if isinstance(c, Mapping)}


def title_lines(measurement: Measurement) -> tuple[str, str, str]:
    """(headline with PASS/FAIL, the design line, the run line)."""
    m, verdict = measurement, measurement.verdict or {}
    checks = _checks(m)
    failed = [name for name, c in checks.items() if not c.get("passed")]
    head = "PASS" if m.passed else "FAIL" if verdict else "NO VERDICT"
    headline = f"{m.config_name} — {head}"
    if checks:
        headline += f"  ({len(checks) - len(failed)}/{len(checks)} checks passed)"
    if m.config is not None:
        c = m.config.controller
        design = (f"design {m.design_hash}   N = {c.horizon},  T = {1e3 * c.T:g} ms,  Qy = {_matrix_text(c.Qy)},  "
                  f"Ru = {_matrix_text(c.Ru)},  u in [{c.u_min:g}, {c.u_max:g}] V")
    else:
        design = f"design {m.design_hash} (the recorded config could not be rebuilt)"
    redesigns = [number for number, e in enumerate((e for e in m.events if is_change(e.kind)), start=1)
                 if "(design " in e.message]
    if redesigns:
        # The config is the one the run started with: say so, and point at the numbered changes.
        design = f"at start: {design}  ·  redesigned during the run: change {', '.join(map(str, redesigns))}"
    if m.target == "rig":
        ran = f"the board's own firmware, real time over {m.transport}"
    else:
        ran = RUN_DESCRIPTIONS.get((m.controller, m.target), f"controller {m.controller} on {m.target} ({m.transport})")
    run = f"{ran}  ·  run {m.status}"
    reason = str(verdict.get("reason") or "")
    if m.status != RunStatus.COMPLETED and reason:
        run += f" ({reason})"
    if failed:
        run += f"  ·  failed: {', '.join(failed)}"
    return headline, design, run


def estimation_errors(measurement: Measurement) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Per state: (t_k + T, mu_state(k+1|k) - state(t_k + T)) for the ticks whose target row exists.

    The MCU stream's mu_<state> is the observer's prediction, made at tick k, of the state at
    the next tick; the plant stream has the true state on the plant raster.
    """
    plant, mcu = measurement.streams.get("plant", {}), measurement.streams.get("mcu", {})
    if "t" not in plant or "t" not in mcu or plant["t"].size == 0 or mcu["t"].size == 0:
        return {}
    dt, period = measurement.plant_dt_s, measurement.task_period_s
    plant_steps = np.rint(np.asarray(plant["t"]) / dt).astype(np.int64)
    target = np.rint((np.asarray(mcu["t"]) + period) / dt).astype(np.int64)
    idx = np.minimum(np.searchsorted(plant_steps, target), plant_steps.size - 1)
    found = plant_steps[idx] == target
    out = {}
    for state in OBSERVER_STATES:
        column = ESTIMATE_PREFIX + state
        if column in mcu and state in plant:
            out[state] = (target[found] * dt, np.asarray(mcu[column])[found] - np.asarray(plant[state])[idx[found]])
    return out


def _limit_note(ax: "Axes", text: str, check: Mapping[str, Any] | None, loc: str = "upper left") -> None:
    """A small box in the axes saying what the check measured against its limit, and whether it held."""
    if check is None:
        return
    passed = bool(check.get("passed"))
    mark = "✓" if passed else "✗"
    y, va = (0.96, "top") if loc.startswith("upper") else (0.04, "bottom")
    x, ha = (0.01, "left") if loc.endswith("left") else (0.99, "right")
    ax.text(x, y, f"{mark} {text}", transform=ax.transAxes, ha=ha, va=va, fontsize=8, zorder=8,
            color=PASS_COLOR if passed else FAIL_COLOR,
            bbox={"boxstyle": "round,pad=0.3", "facecolor": "white", "edgecolor": "0.8", "alpha": 0.9})


def _violations(ax: "Axes", t: np.ndarray, y: np.ndarray, low: float, high: float) -> bool:
    """The samples outside [low, high] drawn over the signal in red; whether there were any."""
    y = np.asarray(y, dtype=float)
    outside = (y < low) | (y > high)
    if not (t.size and np.any(outside)):
        return False
    ax.plot(t, np.where(outside, y, np.nan), color=FAIL_COLOR, lw=1.8, marker="o", ms=1.6, zorder=5,
            label=f"outside the limit ({int(np.count_nonzero(outside))} samples)")
    return True


def _symmetric_ylim(ax: "Axes", y: np.ndarray, at_least: float) -> None:
    """Symmetric y limits that show the limits drawn and every sample."""
    finite = np.abs(np.asarray(y, dtype=float))
    finite = finite[np.isfinite(finite)]
    reach = max(at_least, 1.08 * float(np.max(finite))) if finite.size else at_least
    ax.set_ylim(-reach, reach)


def _time_axis(ax: "Axes", t_end: float) -> None:
    ax.set_xlim(0.0, max(t_end, 1e-3))
    ax.margins(x=0)


def _mark_events(axes: Sequence["Axes"], numbered: Sequence["Axes"], changes: Sequence[tuple[int, Event]],
                 problems: Sequence[Event]) -> None:
    for ax in axes:
        for _, event in changes:
            ax.axvline(float(event.t_s), color=CHANGE_COLOR, lw=1.0, ls="--", alpha=0.85, zorder=6)
        for event in problems:
            ax.axvline(float(event.t_s), color=PROBLEM_COLOR, lw=1.0, ls=":", alpha=0.9, zorder=6)
    for ax in numbered:
        for number, event in changes:
            ax.text(float(event.t_s), 1.0, f" {number}", transform=ax.get_xaxis_transform(), color=CHANGE_COLOR,
                    fontsize=7, fontweight="bold", va="bottom", ha="left", clip_on=False)


def _si_scale(magnitude: float) -> tuple[float, str]:
    """A factor and prefix that bring a small error to readable numbers (0.004 A -> 4 mA)."""
    if magnitude >= 0.05:
        return 1.0, ""
    if magnitude >= 5e-5:
        return 1e3, "m"
    return 1e6, "µ"


def _observer_panel(ax: "Axes", state: str, error: tuple[np.ndarray, np.ndarray] | None) -> None:
    """One state's estimation error, scaled to its size; a start transient far above the rest is
    left off the scale and its peak written instead, so the steady error stays visible."""
    symbol, unit = STATE_SYMBOLS[state], STATE_UNITS[state]
    ax.axhline(0.0, color="0.5", lw=0.7)
    if error is not None:   # a firmware's own task line says no observer state: NaN samples (--target f446)
        finite = np.isfinite(error[1])
        error = (error[0][finite], error[1][finite])
    if error is None or error[1].size == 0:
        ax.set_title(rf"$\hat{{{symbol}}} - {symbol}$  [{unit}]", fontsize=9)
        ax.text(0.5, 0.5, "the MCU stream has no observer estimates (a board without telemetry?)",
                transform=ax.transAxes, ha="center", color="0.4")
        ax.set_yticks([])
        return
    te, err = error
    magnitude = np.abs(err)
    typical = float(np.quantile(magnitude, 0.995))
    peak_i = int(np.argmax(magnitude))
    limit = 1.3 * typical if typical > 0 else max(float(magnitude[peak_i]), 1e-12)
    factor, prefix = _si_scale(limit)
    ax.set_title(rf"$\hat{{{symbol}}} - {symbol}$  [{prefix}{unit}]", fontsize=9)
    ax.plot(te, err * factor, color="0.72", lw=0.7)
    window = max(1, min(err.size, int(round(RMS_WINDOW_S / max(float(np.median(np.diff(te))), 1e-9)))
                        if te.size > 1 else 1))
    moving_rms = np.sqrt(np.convolve(err ** 2, np.ones(window) / window, mode="same")) * factor
    ax.plot(te, moving_rms, color="0.15", lw=0.9)
    ax.plot(te, -moving_rms, color="0.15", lw=0.9)
    ax.set_ylim(-limit * factor, limit * factor)
    rms = float(np.sqrt(np.mean(err ** 2))) * factor
    note = f"RMS {rms:.2g} {prefix}{unit}"
    if magnitude[peak_i] > limit:
        note += f"\npeak {err[peak_i] * factor:.3g} {prefix}{unit} at t = {te[peak_i]:.2f} s (off scale)"
    ax.text(0.98, 0.96, note, transform=ax.transAxes, ha="right", va="top", fontsize=7, color="0.2", zorder=8,
            bbox={"boxstyle": "round,pad=0.25", "facecolor": "white", "edgecolor": "none", "alpha": 0.85})


def _note_columns(changes: Sequence[tuple[int, Event]], problems: Sequence[Event]) -> list[list[tuple[str, str]]]:
    """The legend of the event lines as columns of (text, colour): the numbered changes, the problems."""
    columns = []
    if changes:
        left = [("Changes during the run (numbered dashed lines):", CHANGE_COLOR)]
        left += [(f"{n}: t = {float(e.t_s):.3f} s  {e.kind}: {e.message}", "0.15") for n, e in changes[:MAX_LISTED_CHANGES]]
        if len(changes) > MAX_LISTED_CHANGES:
            left.append((f"... and {len(changes) - MAX_LISTED_CHANGES} more changes", "0.15"))
        columns.append(left)
    if problems:
        right = [("Problems during the run (red dotted lines):", PROBLEM_COLOR)]
        right += [(f"t = {float(e.t_s):.3f} s  {e.kind}: {e.message}", PROBLEM_COLOR) for e in problems[:MAX_LISTED_CHANGES]]
        if len(problems) > MAX_LISTED_CHANGES:
            right.append((f"... and {len(problems) - MAX_LISTED_CHANGES} more", PROBLEM_COLOR))
        columns.append(right)
    return columns


def _notes(sub: Any, columns: Sequence[Sequence[tuple[str, str]]], footer: str) -> None:
    """The event legend in up to two columns, and a last row with where the figure came from."""
    rows = max((len(c) for c in columns), default=0) + 1
    for x, column in zip((0.01, 0.5), columns):
        for i, (text, color) in enumerate(column):
            sub.text(x, 1.0 - (i + 0.7) / rows, text, fontsize=8.5 if i == 0 else 8, va="center",
                     fontweight="bold" if i == 0 else "normal", color=color)
    sub.text(0.995, 0.5 / rows, footer, ha="right", va="center", fontsize=7, color="0.5")


def draw_figure(measurement: Measurement) -> "Figure":
    """The hand-in figure of a measurement (a matplotlib Figure, not shown anywhere)."""
    import matplotlib
    from matplotlib.figure import Figure

    m = measurement
    p = m.streams.get("plant", {})
    t = np.asarray(p.get("t", np.zeros(0)))
    t_end = float(t[-1]) if t.size else 0.0
    checks = _checks(m)
    verdict_cfg = m.config.verdict if m.config is not None else None
    ctrl = m.config.controller if m.config is not None else None
    changes = list(enumerate((e for e in m.events if is_change(e.kind)), start=1))
    problems = [e for e in m.events if e.kind in PROBLEM_EVENT_KINDS]

    with matplotlib.rc_context(STYLE):
        notes = _note_columns(changes, problems)
        note_rows = max((len(c) for c in notes), default=0) + 1
        fig = Figure(figsize=(13.0, 10.2 + 0.17 * note_rows), layout="constrained")
        headline, design, run = title_lines(m)
        fig.suptitle(headline, fontsize=15, fontweight="bold", color=PASS_COLOR if m.passed else FAIL_COLOR)
        subs = fig.subfigures(3, 1, height_ratios=[3.0, 1.05, 0.055 * note_rows])
        top, bottom = subs[0], subs[1]
        top.suptitle(f"{design}\n{run}", fontsize=9.5, color="0.2")
        grid = top.subplots(3, 2, sharex=True)
        (ax_theta, ax_omega), (ax_v, ax_x), (ax_u, ax_i) = grid

        def plot(ax: "Axes", column: str, title: str, ylabel: str, color: str) -> None:
            ax.set_title(title)
            ax.set_ylabel(ylabel)
            if column in p and t.size:
                ax.plot(t, p[column], color=color, label=ylabel.split(" [")[0], zorder=3)

        plot(ax_theta, "theta", "Pendulum angle θ", "θ [rad]", "tab:blue")
        if verdict_cfg is not None:
            lim = verdict_cfg.theta_max_abs_rad
            bounded = checks.get("theta_bounded")
            color = LIMIT_COLOR if bounded is not None and not bounded.get("passed") else "0.35"
            ax_theta.axhspan(-lim, lim, color=PASS_COLOR, alpha=0.06, lw=0, zorder=0)
            for sign in (-1, 1):
                ax_theta.axhline(sign * lim, color=color, ls="--", lw=1.0, zorder=2,
                                 label=f"±{lim:g} rad limit" if sign > 0 else None)
            if t.size:
                settle = verdict_cfg.theta_final_abs_rad
                t0 = max(0.0, t_end - SETTLE_WINDOW_S)
                settled = checks.get("theta_settled")
                box = FAIL_COLOR if settled is not None and not settled.get("passed") else "tab:orange"
                ax_theta.fill_between([t0, t_end], -settle, settle, color=box, alpha=0.35, lw=0, zorder=2,
                                      label=f"settled: ±{settle:g} rad, last {SETTLE_WINDOW_S:g} s")
            if "theta" in p:
                _violations(ax_theta, t, p["theta"], -lim, lim)
                _symmetric_ylim(ax_theta, p["theta"], 1.25 * lim)
            if bounded is not None:
                _limit_note(ax_theta, f"max |θ| = {bounded['value']:.3g} rad (limit {bounded['limit']:g})", bounded)
            settled = checks.get("theta_settled")
            if settled is not None:
                _limit_note(ax_theta, f"final |θ| = {settled['value']:.2g} rad (limit {settled['limit']:g})",
                            settled, loc="lower left")
            ax_theta.legend(loc="upper right").set_zorder(9)

        plot(ax_omega, "omega", "Pendulum rate ω", "ω [rad/s]", "tab:cyan")

        plot(ax_v, "v", "Cart velocity v and reference v*", "v [m/s]", "tab:green")
        if "v_ref" in p and t.size:
            ax_v.plot(t, p["v_ref"], color="black", ls="--", lw=1.0, label="v* reference", zorder=4)
            ax_v.legend(loc="lower right").set_zorder(9)
        tracking = checks.get("v_tracking")
        if tracking is not None:
            _limit_note(ax_v, f"mean |v − v*| = {tracking['value']:.3g} m/s (limit {tracking['limit']:g})", tracking)

        plot(ax_x, "x", "Cart position x", "x [m]", "tab:olive")

        plot(ax_u, "u_volts", "Armature voltage u", "u [V]", "tab:purple")
        if ctrl is not None:
            within = checks.get("u_within_bounds")
            color = LIMIT_COLOR if within is not None and not within.get("passed") else "0.35"
            for bound, name in ((ctrl.u_max, "u_max"), (ctrl.u_min, "u_min")):
                ax_u.axhline(bound, color=color, ls="--", lw=1.0, zorder=2)
                ax_u.annotate(f"{name} = {bound:g} V", (1.0, bound), xycoords=("axes fraction", "data"),
                              xytext=(-4, 3 if bound > 0 else -3), textcoords="offset points", ha="right",
                              va="bottom" if bound > 0 else "top", fontsize=7, color=color)
            if "u_volts" in p:
                tolerance = verdict_cfg.u_tolerance_volts if verdict_cfg is not None else 0.0
                if _violations(ax_u, t, p["u_volts"], ctrl.u_min - tolerance, ctrl.u_max + tolerance):
                    ax_u.legend(loc="upper center").set_zorder(9)
                _symmetric_ylim(ax_u, p["u_volts"], 1.3 * max(abs(ctrl.u_min), abs(ctrl.u_max)))
            if within is not None:
                _limit_note(ax_u, f"max |u| = {within['value']:.3g} V (bounds {ctrl.u_min:g} / {ctrl.u_max:g} V)",
                            within)

        plot(ax_i, "current", "Motor current i", "i [A]", "tab:red")
        for ax in (ax_u, ax_i):
            ax.set_xlabel("time t [s]")

        # Observer error: one small axes per state, each in its own unit.
        errors = estimation_errors(m)
        states = [s for s in OBSERVER_STATES if s in errors] or ["theta"]
        bottom.suptitle("Observer error: estimate μ(k+1|k) minus the plant's true state at t_k + T   "
                        f"(grey: every tick, black: ±RMS over {RMS_WINDOW_S:g} s)",
                        fontsize=10, fontweight="bold", x=0.01, ha="left")
        err_axes = np.atleast_1d(bottom.subplots(1, len(states), sharex=True))
        for ax, state in zip(err_axes, states):
            _observer_panel(ax, state, errors.get(state))
        bottom.supxlabel("time t [s]", fontsize=9)

        time_axes = [*grid.ravel(), *err_axes]
        for ax in time_axes:
            _time_axis(ax, t_end)
        _mark_events(time_axes, [ax_theta, ax_omega], changes, problems)

        started = (datetime.fromtimestamp(m.started_unix_s, tz=timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
                   if m.started_unix_s is not None else "unknown time")
        source = Path(m.config_source).name if m.config_source else "?"
        _notes(subs[2], notes, f"hilbench {m.hilbench_version} · config {source} · seed {m.seed} · "
               f"run started {started}")
    return fig


def _checked(path: str | Path, error: type[HilbenchError] = RecordingError) -> tuple[Path, str]:
    path = Path(path)
    fmt = figure_format(path, error)
    return check_writable(path, f"{fmt.upper()} figure"), fmt


def write_figure(measurement: Measurement, path: str | Path) -> Path:
    """Draw the figure into `path`, in the format its extension names (replaced whole)."""
    path, fmt = _checked(path)
    fig = draw_figure(measurement)
    headline, design, _ = title_lines(measurement)
    metadata = {"Title": f"{headline}; {design}"} if fmt in ("png", "pdf", "svg") else None
    with uninterrupted(), replaced_atomically(path, f"{fmt.upper()} figure") as tmp:
        fig.savefig(tmp, format=fmt, dpi=PNG_DPI, metadata=metadata)
    return path


def export_figure(recording: "Recording", path: str | Path) -> Path:
    """`hilbench replay --png`: the figure of a recording read back (its verdict re-evaluated)."""
    path, _ = _checked(path)
    return write_figure(Measurement.from_recording(recording), path)


def figure_export(path: str | Path) -> FileExport:
    """`hilbench run --png`: the run's figure, drawn when the run ends (an `ExportRecorder` export).
    The path and its extension are checked now, before anything runs."""
    path, _ = _checked(path, ConfigError)
    return FileExport(path, write_figure, "figure")
