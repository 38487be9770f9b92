"""Grade layer: the report of a grading: OUT/report.html, OUT/grades.csv and OUT/junit/STUDENT.xml.

report.html is one static file (no server, no script from elsewhere, no web font): a class summary
sorted by result (clicking a column head sorts by it, a few lines of inline script), then per
student the ELF's sha256s and memory use, the hand-in figure of the battery's figure scenario
(figures/STUDENT.png beside it), and per scenario the verdict, the one-line reason of a failure,
the task's compute time against the period and every check with its value and limit. Everything a
student's firmware printed is escaped.
"""

from __future__ import annotations

import csv
import enum
import html
import json
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence
from xml.etree import ElementTree

from hilbench.core.outputs import replaced_atomically
from hilbench.front.grade.battery import Battery
from hilbench.front.grade.runner import SCENARIO_KEY, STUDENT_KEY
from hilbench.front.grade.students import F446_FLASH_BYTES, F446_RAM_BYTES, Student
from hilbench.front.sweep.worker import Row

REPORT_NAME = "report.html"
GRADES_NAME = "grades.csv"


class Result(enum.StrEnum):
    """A student's result over the battery (and a row's outcome)."""

    PASS = "pass"
    FAIL = "fail"
    ERROR = "error"


@dataclass(frozen=True)
class StudentSummary:
    student: Student
    rows: tuple[Row, ...]
    result: str
    passed: int
    reason: str               # the first failure's one-line reason
    compute_s_p50: float      # over the student's scenarios: the largest p50 and max [s]
    compute_s_max: float
    margin_min: float         # the smallest compute margin (1 - max / period)

    @property
    def rank(self) -> tuple[int, int, str]:
        order = {Result.PASS: 0, Result.FAIL: 1, Result.ERROR: 2}[self.result]
        return (order, -self.passed, self.student.name)


def file_name(student: str) -> str:
    """A student's name as a file name of the report (bob/firmware -> bob__firmware)."""
    return student.replace("/", "__").replace("\\", "__")


def _verdict(row: Row) -> dict[str, Any]:
    try:
        return json.loads(row.get("verdict_json") or "{}")
    except ValueError:
        return {}


def _nan_max(values: Sequence[float]) -> float:
    good = [v for v in values if isinstance(v, (int, float)) and v == v]
    return max(good) if good else math.nan


def summarize(student: Student, rows: Sequence[Row], scenarios: int) -> StudentSummary:
    outcomes = [r.get("outcome") for r in rows]
    if student.problem or len(rows) < scenarios or Result.ERROR in outcomes or None in outcomes:
        result = Result.ERROR
    elif all(o == Result.PASS for o in outcomes):
        result = Result.PASS
    else:
        result = Result.FAIL
    reason = student.problem
    for row in rows:
        if not reason and row.get("outcome") != Result.PASS:
            reason = f"{row.get(SCENARIO_KEY)}: {row.get('grade_reason') or row.get('error') or row.get('outcome')}"
    ticked = [r for r in rows if r.get("metric.control_steps", 0) > 0]   # a firmware that never ticked: "-"
    margins = [r.get("compute_margin") for r in ticked if isinstance(r.get("compute_margin"), (int, float))]
    margins = [m for m in margins if m == m]
    return StudentSummary(student=student, rows=tuple(rows), result=result, passed=outcomes.count(Result.PASS),
                          reason=reason, compute_s_p50=_nan_max([r.get("metric.compute_s_p50", math.nan) for r in ticked]),
                          compute_s_max=_nan_max([r.get("metric.compute_s_max", math.nan) for r in ticked]),
                          margin_min=min(margins) if margins else math.nan)


def _us(seconds: float) -> str:
    return "-" if seconds != seconds else f"{seconds * 1e6:,.0f} us"


def _pct(fraction: float) -> str:
    return "-" if fraction != fraction else f"{100 * fraction:.0f} %"


def _num(value: Any) -> str:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return html.escape(str(value))
    return f"{value:.4g}"


STYLE = """
body { font-family: system-ui, sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.5em; text-align: left; vertical-align: top; font-size: 0.9em; }
th { background: #f2f2f2; cursor: pointer; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass { background: #dff5df; } .fail { background: #fde2e2; } .error { background: #eee0f8; }
.reason { max-width: 48em; font-family: ui-monospace, monospace; font-size: 0.85em; }
code { font-size: 0.85em; }
section { border-top: 2px solid #888; margin-top: 2em; }
img { max-width: 900px; border: 1px solid #ccc; }
"""

SORT_SCRIPT = """
document.querySelectorAll("table.sortable th").forEach(function (th, col) {
  th.addEventListener("click", function () {
    var body = th.closest("table").tBodies[0], rows = Array.from(body.rows);
    var dir = th.dataset.dir === "asc" ? -1 : 1; th.dataset.dir = dir === 1 ? "asc" : "desc";
    rows.sort(function (a, b) {
      var x = a.cells[col].dataset.key || a.cells[col].textContent, y = b.cells[col].dataset.key || b.cells[col].textContent;
      var nx = parseFloat(x), ny = parseFloat(y);
      return dir * (isNaN(nx) || isNaN(ny) ? x.localeCompare(y) : nx - ny);
    });
    rows.forEach(function (r) { body.appendChild(r); });
  });
});
"""


def render_html(battery: Battery, summaries: Sequence[StudentSummary], out_dir: Path) -> str:
    from hilbench.core.version import __version__

    e = html.escape
    counts = {k: sum(1 for s in summaries if s.result == k) for k in (Result.PASS, Result.FAIL, Result.ERROR)}
    parts = [f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>{e(battery.name)}: grades</title>"
             f"<style>{STYLE}</style></head><body>",
             f"<h1>{e(battery.name)}: {len(summaries)} students</h1>",
             f"<p>{counts[Result.PASS]} pass, {counts[Result.FAIL]} fail, {counts[Result.ERROR]} error; "
             f"{len(battery.scenarios)} scenarios on the emulated STM32F446; battery <code>{e(battery.source)}</code>; "
             f"checks that count: {e(', '.join(battery.checks) if battery.checks else 'all')}; hilbench "
             f"{e(__version__)}, {e(time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime()))}.</p>",
             "<h2>Scenarios</h2><table><thead><tr><th>scenario</th><th>what</th><th>overrides</th><th>schedule</th>"
             "</tr></thead><tbody>"]
    for s in battery.scenarios:
        parts.append(f"<tr><td>{e(s.name)}</td><td>{e(s.description)}</td><td><code>{e(' '.join(s.set))}</code></td>"
                     f"<td><code>{e('; '.join(l for l in s.schedule_text.splitlines() if l.strip()))}</code></td></tr>")
    parts.append("</tbody></table><h2>Class summary</h2><table class='sortable' id='summary'><thead><tr>"
                 "<th>student</th><th>result</th><th>scenarios passed</th>"
                 + "".join(f"<th>{e(s.name)}</th>" for s in battery.scenarios)
                 + "<th>flash</th><th>RAM</th><th>compute p50</th><th>compute max</th><th>margin</th>"
                 "<th>image sha256</th><th>reason</th></tr></thead><tbody>")
    for s in sorted(summaries, key=lambda s: s.rank):
        by_scenario = {r.get(SCENARIO_KEY): r for r in s.rows}
        cells = []
        for scenario in battery.scenarios:
            outcome = by_scenario.get(scenario.name, {}).get("outcome", Result.ERROR)
            cells.append(f"<td class='{e(str(outcome))}'>{e(str(outcome))}</td>")
        anchor = "s-" + file_name(s.student.name)
        parts.append(
            f"<tr><td><a href='#{e(anchor)}'>{e(s.student.name)}</a></td><td class='{s.result}' data-key='{s.rank[0]}'>"
            f"{s.result.upper()}</td><td class='num'>{s.passed}/{len(battery.scenarios)}</td>{''.join(cells)}"
            f"<td class='num' data-key='{s.student.flash_bytes}'>{s.student.flash_bytes / 1024:.1f} KB "
            f"({_pct(s.student.flash_fraction)})</td>"
            f"<td class='num' data-key='{s.student.ram_bytes}'>{s.student.ram_bytes / 1024:.1f} KB "
            f"({_pct(s.student.ram_fraction)})</td>"
            f"<td class='num' data-key='{s.compute_s_p50}'>{_us(s.compute_s_p50)}</td>"
            f"<td class='num' data-key='{s.compute_s_max}'>{_us(s.compute_s_max)}</td>"
            f"<td class='num' data-key='{s.margin_min}'>{_pct(s.margin_min)}</td>"
            f"<td><code>{e(s.student.image_sha256[:16])}</code></td><td class='reason'>{e(s.reason)}</td></tr>")
    parts.append("</tbody></table>")
    for s in sorted(summaries, key=lambda s: s.student.name):
        parts.append(_student_section(battery, s, out_dir))
    parts.append(f"<script>{SORT_SCRIPT}</script></body></html>\n")
    return "".join(parts)


def _student_section(battery: Battery, s: StudentSummary, out_dir: Path) -> str:
    e = html.escape
    st = s.student
    parts = [f"<section id='{e('s-' + file_name(st.name))}'><h2>{e(st.name)}: <span class='{s.result}'>"
             f"{s.result.upper()}</span> ({s.passed}/{len(battery.scenarios)} scenarios)</h2>",
             f"<p>ELF <code>{e(str(st.elf))}</code><br>sha256 <code>{e(st.sha256 or '-')}</code>, image sha256 "
             f"<code>{e(st.image_sha256 or '-')}</code><br>flash {st.flash_bytes:,} of {F446_FLASH_BYTES:,} bytes "
             f"({_pct(st.flash_fraction)}), RAM {st.ram_bytes:,} of {F446_RAM_BYTES:,} bytes ({_pct(st.ram_fraction)})"
             "</p>"]
    if st.problem:
        parts.append(f"<p class='error reason'>{e(st.problem)}</p>")
    figure = next((r.get("figure") for r in s.rows if r.get(SCENARIO_KEY) == battery.figure and r.get("figure")), None)
    if figure:
        rel = os.path.relpath(figure, out_dir)
        parts.append(f"<p>Hand-in figure, scenario {e(battery.figure)}:<br><img src='{e(rel)}' "
                     f"alt='hand-in figure of {e(st.name)}'></p>")
    parts.append("<table><thead><tr><th>scenario</th><th>result</th><th>status</th><th>compute p50 / max</th>"
                 "<th>margin</th><th>checks (value, limit)</th><th>reason</th></tr></thead><tbody>")
    by_scenario = {r.get(SCENARIO_KEY): r for r in s.rows}
    for scenario in battery.scenarios:
        row = by_scenario.get(scenario.name)
        if row is None:
            parts.append(f"<tr><td>{e(scenario.name)}</td><td class='error'>error</td><td colspan='5'>not run</td></tr>")
            continue
        verdict = _verdict(row)
        checks = []
        for c in verdict.get("checks", []):
            counted = battery.checks is None or c["name"] in battery.checks
            mark = "pass" if c["passed"] else "fail"
            checks.append(f"<tr class='{mark if counted else ''}'><td>{e(c['name'])}{'' if counted else ' (not counted)'}"
                          f"</td><td class='num'>{_num(c['value'])}</td><td class='num'>{_num(c['limit'])}</td>"
                          f"<td>{mark}</td></tr>")
        check_table = f"<table>{''.join(checks)}</table>" if checks else "-"
        outcome = str(row.get("outcome"))
        margin = row.get("compute_margin", math.nan)
        ticked = row.get("metric.control_steps", 0) > 0
        parts.append(
            f"<tr><td>{e(scenario.name)}</td><td class='{e(outcome)}'>{e(outcome)}</td><td>{e(str(row.get('status', '')))}"
            f"</td><td class='num'>{_us(row.get('metric.compute_s_p50', math.nan) if ticked else math.nan)} / "
            f"{_us(row.get('metric.compute_s_max', math.nan) if ticked else math.nan)}</td><td class='num'>{_pct(margin)}</td>"
            f"<td>{check_table}</td><td class='reason'>{e(str(row.get('grade_reason') or row.get('error') or ''))}"
            "</td></tr>")
    parts.append("</tbody></table></section>")
    return "".join(parts)


def junit_for(battery: Battery, summary: StudentSummary) -> ElementTree.ElementTree:
    """One student's JUnit file: a testsuite per scenario, a testcase per check that counts."""
    from hilbench.front.junit import add_testsuite

    root = ElementTree.Element("testsuites", name=f"hilbench.grade.{summary.student.name}")
    by_scenario = {r.get(SCENARIO_KEY): r for r in summary.rows}
    for scenario in battery.scenarios:
        row = by_scenario.get(scenario.name, {})
        verdict = _verdict(row)
        checks = [c for c in verdict.get("checks", []) if battery.checks is None or c["name"] in battery.checks]
        status = str(row.get("status") or "error") if row.get("outcome") != Result.ERROR else "error"
        reason = str(row.get("grade_reason") or row.get("error") or summary.student.problem or "not run")
        props = {"student": summary.student.name, "scenario": scenario.name, "outcome": row.get("outcome", "error"),
                 "elf_sha256": summary.student.sha256, "elf_image_sha256": summary.student.image_sha256,
                 "flash_bytes": summary.student.flash_bytes, "ram_bytes": summary.student.ram_bytes,
                 "compute_s_p50": row.get("metric.compute_s_p50"), "compute_s_max": row.get("metric.compute_s_max"),
                 "compute_margin": row.get("compute_margin")}
        add_testsuite(root, f"hilbench.grade.{summary.student.name}.{scenario.name}", checks, status, reason, props,
                      float(row.get("run_wall_seconds") or 0.0), reason)
    ElementTree.indent(root)
    return ElementTree.ElementTree(root)


def write_reports(out_dir: Path, battery: Battery, students: Sequence[Student], rows: Sequence[Row]) -> Path:
    """report.html, grades.csv and junit/*.xml in out_dir (each written whole and renamed into place)."""
    from hilbench.front.junit import write_tree

    summaries = [summarize(st, [r for r in rows if r.get(STUDENT_KEY) == st.name], len(battery.scenarios))
                 for st in students]
    report = out_dir / REPORT_NAME
    text = render_html(battery, summaries, out_dir)
    with replaced_atomically(report, "grading report") as tmp:
        tmp.write_text(text, encoding="utf-8")
    with replaced_atomically(out_dir / GRADES_NAME, "grades CSV") as tmp:
        with open(tmp, "w", newline="", encoding="utf-8") as f:
            writer = csv.writer(f)
            writer.writerow(["student", "result", "scenarios_passed", "scenarios", "elf_image_sha256", "flash_bytes",
                             "ram_bytes", "compute_s_p50", "compute_s_max", "compute_margin_min", "reason"])
            for s in sorted(summaries, key=lambda s: s.rank):
                writer.writerow([s.student.name, s.result, s.passed, len(battery.scenarios), s.student.image_sha256,
                                 s.student.flash_bytes, s.student.ram_bytes, s.compute_s_p50, s.compute_s_max,
                                 s.margin_min, s.reason])
    junit_dir = out_dir / "junit"
    junit_dir.mkdir(parents=True, exist_ok=True)
    for s in summaries:
        write_tree(junit_dir / f"{file_name(s.student.name)}.xml", junit_for(battery, s))
    return report
