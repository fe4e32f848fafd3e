"""The committed reference report (reports/reference/, made by `amapf-verify demo --out reports/reference`) is
what the demo produces today: regenerate it and compare the JSON, timings and library versions aside, and which
proof engines answered within their time budget aside (that depends on the machine's speed; the verdicts do not)."""

import json
from pathlib import Path

import pytest

from amapf_verify.cli import main
from amapf_verify.report import comparable

REFERENCE = Path(__file__).resolve().parents[2] / "reports" / "reference"


def test_reference_report_is_committed_and_certified():
    data = json.loads((REFERENCE / "report.json").read_text(encoding="utf-8"))
    assert data["format"] == "amapf-verify-report/1" and data["certified"] is True
    assert {f["file"] for f in data["figures"]} <= {p.name for p in REFERENCE.glob("*.png")}
    html = (REFERENCE / "report.html").read_text(encoding="utf-8")
    assert "CERTIFIED" in html and html.count("data:image/png;base64,") == len(data["figures"])


@pytest.mark.slow
def test_regenerating_the_reference_reproduces_it(tmp_path):
    code = main(["demo", "--out", str(tmp_path / "ref")])
    new = json.loads((tmp_path / "ref" / "report.json").read_text(encoding="utf-8"))
    old = json.loads((REFERENCE / "report.json").read_text(encoding="utf-8"))
    assert comparable(new, budget_dependent=False) == comparable(old, budget_dependent=False)
    assert code == 0
