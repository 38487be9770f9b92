"""Scenario layer: the acceptance checks of a run and its verdict, from the recorded signals.

Everything is computed from the recorded columns only, so a replayed recording gets the same
verdict as the live run.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np

from hilbench.config.schema import BenchConfig
from hilbench.errors import HilbenchError
from hilbench.scenario.status import RunStatus

METRIC_NAMES = ("theta_max_abs_rad", "theta_final_abs_rad", "v_track_err_mean_mps", "u_max_abs_volts",
                "sim_seconds", "wall_seconds", "realtime_factor", "plant_steps", "control_steps", "overruns")
INSTRUCTION_RATE_HZ = 180e6   # instruction counts shown as the time they would take at 180 MHz, 1 per cycle
SETTLE_WINDOW_S = 1.0   # theta_final is the largest |theta| over the run's last second


@dataclass(frozen=True)
class Check:
    name: str
    passed: bool
    value: float
    limit: float
    description: str


@dataclass(frozen=True)
class Verdict:
    checks: tuple[Check, ...]
    metrics: dict[str, float]
    status: RunStatus = RunStatus.COMPLETED
    reason: str = ""
    extra: dict[str, object] = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return self.status == RunStatus.COMPLETED and all(c.passed for c in self.checks)

    def to_dict(self) -> dict[str, object]:
        return {"verdict": "pass" if self.passed else "fail", "status": str(self.status), "reason": self.reason,
                "checks": [asdict(c) for c in self.checks], "metrics": self.metrics, **self.extra}

    def write_json(self, path: str | Path) -> None:
        try:
            Path(path).write_text(json.dumps(self.to_dict(), indent=2) + "\n", encoding="utf-8")
        except OSError as exc:
            raise HilbenchError(f"{path}: cannot write JSON ({exc.strerror})") from exc

    def report(self) -> str:
        lines = []
        for c in self.checks:
            mark = "PASS" if c.passed else "FAIL"
            lines.append(f"  [{mark}] {c.name:<22} {c.value:>12.6g}  (limit {c.limit:g})  {c.description}")
        m = self.metrics
        lines.append(f"  {m['plant_steps']:.0f} plant steps, {m['control_steps']:.0f} control steps, "
                     f"{m['sim_seconds']:.2f} s simulated in {m['wall_seconds']:.2f} s "
                     f"({m['realtime_factor']:.1f}x real time), {m['overruns']:.0f} overruns")
        if m.get("lateness_s_max", 0.0) > 0.0:
            lines.append(f"  real-time lateness p50 {1e6 * m['lateness_s_p50']:.2f} us, p99 "
                         f"{1e6 * m['lateness_s_p99']:.1f} us, max {1e6 * m['lateness_s_max']:.1f} us; "
                         f"{m['rt_overruns']:.0f} real-time overruns (included above)")
        if "compute_instructions_max" in m:
            lines.append(f"  MPC step: p50 {m['compute_instructions_p50']:.0f}, max {m['compute_instructions_max']:.0f} "
                         f"instructions (an instruction count under QEMU -icount, not a cycle count; "
                         f"{1e6 * m['compute_s_max_at_180mhz_1ipc']:.1f} us at 180 MHz if 1 instruction per cycle)")
        if self.extra.get("not_observable"):
            lines.append(f"  not observable on this rig (no board telemetry): {', '.join(self.extra['not_observable'])}")
        if self.extra.get("faults"):
            faults = self.extra["faults"]
            assert isinstance(faults, dict)
            lines.append("  faults injected: " + ", ".join(f"{k}={v}" for k, v in faults.items()))
        head = "PASS" if self.passed else "FAIL"
        if self.status != RunStatus.COMPLETED:
            head += f" (run {self.status}: {self.reason})"
        return f"verdict: {head}\n" + "\n".join(lines)


def evaluate(config: BenchConfig, plant: Mapping[str, np.ndarray], mcu: Mapping[str, np.ndarray],
             wall_seconds: float, status: RunStatus = RunStatus.COMPLETED, reason: str = "",
             mcu_observable: bool = True) -> Verdict:
    """Checks with the config's limits on the recorded plant and MCU streams.

    mcu_observable=False: the rig cannot see the board's task (a real board behind a shim
    reports no telemetry), so the checks on the MCU stream are left out and named in
    `extra["not_observable"]` instead of failing on an empty stream.
    """
    v_cfg, c = config.verdict, config.controller
    t = plant["t"]
    if t.size == 0:
        return Verdict(checks=(Check("recorded", False, 0.0, 1.0, "no samples were recorded"),),
                       metrics={name: 0.0 for name in METRIC_NAMES}, status=status, reason=reason or "no samples")
    theta, v, v_ref, u = plant["theta"], plant["v"], plant["v_ref"], plant["u_volts"]
    sim_seconds = float(t[-1] - t[0])
    final = t >= t[-1] - SETTLE_WINDOW_S
    compute = mcu["compute_s"]
    control_steps = int(mcu["t"].size)
    compute_overruns = int(np.count_nonzero(compute > c.T))
    # Real-time rigs: ticks whose deadline passed before the loop came to them (0 in lockstep).
    lateness = plant["lateness_s"] if "lateness_s" in plant else np.zeros(t.size)
    rt_overruns = int(np.count_nonzero(plant["rt_overrun"])) if "rt_overrun" in plant else 0
    overruns = compute_overruns + rt_overruns
    not_converged = int(np.count_nonzero(mcu["qp_converged"] == 0))
    expected_ticks = int(np.floor(sim_seconds / c.T + 1e-9))
    metrics = {
        "theta_max_abs_rad": float(np.max(np.abs(theta))),
        "theta_final_abs_rad": float(np.max(np.abs(theta[final]))),
        "v_track_err_mean_mps": float(np.mean(np.abs(v - v_ref))),
        "u_max_abs_volts": float(np.max(np.abs(u))),
        "sim_seconds": sim_seconds,
        "wall_seconds": float(wall_seconds),
        "realtime_factor": sim_seconds / wall_seconds if wall_seconds > 0 else float("inf"),
        "plant_steps": float(max(t.size - 1, 0)),
        "control_steps": float(control_steps),
        "overruns": float(overruns),
        "rt_overruns": float(rt_overruns),
        "lateness_s_p50": float(np.quantile(lateness, 0.5)),
        "lateness_s_p99": float(np.quantile(lateness, 0.99)),
        "lateness_s_max": float(np.max(lateness)),
        "compute_s_max": float(np.max(compute)) if control_steps else 0.0,
        "compute_s_p50": float(np.median(compute)) if control_steps else 0.0,
        "qp_iterations_max": float(np.max(mcu["qp_iterations"])) if control_steps else 0.0,
    }
    # QEMU builds count instructions per step (-icount): an instruction count, not a cycle count.
    instructions = mcu["compute_instructions"] if "compute_instructions" in mcu else np.zeros(0)
    if control_steps and instructions.size and np.all(instructions >= 0):
        metrics["compute_instructions_p50"] = float(np.median(instructions))
        metrics["compute_instructions_max"] = float(np.max(instructions))
        metrics["compute_s_max_at_180mhz_1ipc"] = metrics["compute_instructions_max"] / INSTRUCTION_RATE_HZ
    u_ok = bool(np.all(u >= c.u_min - v_cfg.u_tolerance_volts) and np.all(u <= c.u_max + v_cfg.u_tolerance_volts))
    checks = (
        Check("controller_ran", control_steps >= expected_ticks, control_steps, expected_ticks,
              "the MCU ran the MPC task every period from the trigger on"),
        Check("theta_bounded", metrics["theta_max_abs_rad"] <= v_cfg.theta_max_abs_rad,
              metrics["theta_max_abs_rad"], v_cfg.theta_max_abs_rad, "max |theta| over the run [rad]"),
        Check("theta_settled", metrics["theta_final_abs_rad"] <= v_cfg.theta_final_abs_rad,
              metrics["theta_final_abs_rad"], v_cfg.theta_final_abs_rad, "max |theta| over the last second [rad]"),
        Check("v_tracking", metrics["v_track_err_mean_mps"] <= v_cfg.v_track_err_mean_mps,
              metrics["v_track_err_mean_mps"], v_cfg.v_track_err_mean_mps, "mean |v - v_ref| [m/s]"),
        Check("u_within_bounds", u_ok, metrics["u_max_abs_volts"], max(abs(c.u_min), abs(c.u_max)),
              f"armature voltage within [{c.u_min:g}, {c.u_max:g}] V at every step"),
        Check("compute_in_period", compute_overruns == 0, metrics["compute_s_max"], c.T,
              "longest MPC task compute time [s] against the period"),
        Check("qp_converged", not_converged == 0, not_converged, 0, "ticks whose QP hit the iteration cap"),
    )
    extra: dict[str, object] = {}
    faults = config.faults.active()
    if faults:   # the run's injected faults, by their [faults] keys (README "Fault injection")
        extra["faults"] = faults
    if not mcu_observable:
        mcu_checks = ("controller_ran", "compute_in_period", "qp_converged")
        checks = tuple(ch for ch in checks if ch.name not in mcu_checks)
        extra["not_observable"] = list(mcu_checks)
    return Verdict(checks=checks, metrics=metrics, status=status, reason=reason, extra=extra)
