"""JUnit XML, the format CI dashboards read (GitLab, Jenkins, GitHub test reporters).

One ``<testsuite>`` per run; a case is ``passed``, ``failure`` (a claim or plan fails: exit-1 kind), ``error``
(malformed input or a crash) or ``skipped`` (not available / undecided), with its message.  Written with the
standard library's ElementTree and the atomic writer of :mod:`amapf_verify.outputs`.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

from .outputs import write_atomic

OUTCOMES = ("passed", "failure", "error", "skipped")


@dataclass
class Case:
    classname: str
    name: str
    outcome: str = "passed"
    message: str = ""
    seconds: float = 0.0
    details: str = ""


def to_xml(suite: str, cases: "list[Case]", seconds: float = 0.0) -> str:
    counts = {o: sum(1 for c in cases if c.outcome == o) for o in OUTCOMES}
    root = ET.Element("testsuites", name=suite, tests=str(len(cases)), failures=str(counts["failure"]),
                      errors=str(counts["error"]), skipped=str(counts["skipped"]), time=f"{seconds:.3f}")
    ts = ET.SubElement(root, "testsuite", name=suite, tests=str(len(cases)), failures=str(counts["failure"]),
                       errors=str(counts["error"]), skipped=str(counts["skipped"]), time=f"{seconds:.3f}")
    for c in cases:
        if c.outcome not in OUTCOMES:
            raise ValueError(f"unknown outcome {c.outcome!r}")
        tc = ET.SubElement(ts, "testcase", classname=c.classname, name=c.name, time=f"{c.seconds:.3f}")
        if c.outcome != "passed":
            child = ET.SubElement(tc, c.outcome, message=c.message[:1000])
            child.text = c.details or c.message
        elif c.message:  # a passed case with a label (check --tolerance: "certified within TOL·r, not exactly")
            ET.SubElement(tc, "system-out").text = c.message
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"


def write_junit(path, suite: str, cases: "list[Case]", seconds: float = 0.0) -> None:
    write_atomic(path, to_xml(suite, cases, seconds))
