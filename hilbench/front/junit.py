"""`hilbench run --junit FILE`: the verdict as JUnit XML, one testcase per check.

For a TA grading many students' runs and for CI dashboards: a failed check is a <failure>
with its value and limit, a check the run could not judge (too short) is <skipped>, a run that
ended in a fault or was aborted adds a failed "run_completed" testcase, and the run's metrics
and provenance are <properties> of the suite.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any, Mapping, Sequence
from xml.etree import ElementTree

from hilbench.core.outputs import replaced_atomically
from hilbench.core.status import RunStatus

if TYPE_CHECKING:   # pragma: no cover
    from hilbench.front.api import Result


def add_testsuite(root: ElementTree.Element, suite: str, checks: Sequence[Mapping[str, Any]], status: str,
                  reason: str, properties: Mapping[str, Any], wall_s: float, failure_text: str = "",
                  name: str | None = None) -> ElementTree.Element:
    """One <testsuite> under `root`: run_completed, then a testcase per check (a mapping with
    name, value, limit, passed, judged, description: a verdict JSON's checks)."""
    failures = sum(1 for c in checks if not c["passed"])
    run_failed = status != RunStatus.COMPLETED
    skipped = sum(1 for c in checks if not c.get("judged", True))
    node = ElementTree.SubElement(root, "testsuite", name=name or suite, tests=str(len(checks) + 1),
                                  failures=str(failures + int(run_failed)), errors="0", skipped=str(skipped),
                                  time=f"{wall_s:.3f}")
    props = ElementTree.SubElement(node, "properties")
    for key, value in properties.items():
        text = "" if value is None else json.dumps(value) if isinstance(value, (list, dict)) else str(value)
        ElementTree.SubElement(props, "property", name=str(key), value=text)
    case = ElementTree.SubElement(node, "testcase", classname=suite, name="run_completed", time=f"{wall_s:.3f}")
    if run_failed:
        ElementTree.SubElement(case, "failure", message=f"run {status}: {reason}", type="RunStatus")
    for check in checks:
        case = ElementTree.SubElement(node, "testcase", classname=suite, name=str(check["name"]), time="0")
        text = (f"{check['name']}: {float(check['value']):.6g} (limit {float(check['limit']):g}) "
                f"{check.get('description', '')}")
        if not check.get("judged", True):
            ElementTree.SubElement(case, "skipped", message=text)
        elif not check["passed"]:
            failure = ElementTree.SubElement(case, "failure", message=text, type="VerdictCheck")
            failure.text = failure_text
        else:
            ElementTree.SubElement(case, "system-out").text = text
    return node


def junit_tree(result: "Result", suite: str) -> ElementTree.ElementTree:
    checks = [{"name": name, "value": c.value, "limit": c.limit, "passed": c.passed, "judged": c.judged,
               "description": c.description} for name, c in result.checks.items()]
    root = ElementTree.Element("testsuites")
    add_testsuite(root, suite, checks, str(result.status), result.reason, {**result.provenance, **result.metrics},
                  result.metrics.get("wall_seconds", 0.0), result.table())
    ElementTree.indent(root)
    return ElementTree.ElementTree(root)


def write_junit(path: str | Path, result: "Result", suite: str = "hilbench") -> None:
    """Written whole beside `path` and renamed over it: a full disk leaves no partial XML (a CI
    job reading it would take half a report for a report)."""
    write_tree(path, junit_tree(result, suite))


def write_tree(path: str | Path, tree: ElementTree.ElementTree) -> None:
    """A JUnit tree written beside `path` and renamed over it."""
    with replaced_atomically(Path(path), "JUnit XML") as tmp:
        tree.write(tmp, encoding="utf-8", xml_declaration=True)
