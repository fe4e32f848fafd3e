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
    assert data["figures"] and all(f["file"].endswith(".png") for f in data["figures"])
    assert "CERTIFIED" in (REFERENCE / "report.md").read_text(encoding="utf-8")


@pytest.mark.slow
def test_regenerating_the_reference_reproduces_it(tmp_path):
    """The one command of reports/README.md: the same JSON, and the figures and the HTML it lists (which are
    generated, not committed)."""
    code = main(["demo", "--out", str(tmp_path / "ref")])
    new = json.loads((tmp_path / "ref" / "report.json").read_text(encoding="utf-8"))
    old = json.loads((REFERENCE / "report.json").read_text(encoding="utf-8"))
    assert comparable(new, budget_dependent=False) == comparable(old, budget_dependent=False)
    assert code == 0
    assert {f["file"] for f in new["figures"]} <= {p.name for p in (tmp_path / "ref").glob("*.png")}
    html = (tmp_path / "ref" / "report.html").read_text(encoding="utf-8")
    assert "CERTIFIED" in html and html.count("data:image/png;base64,") == len(new["figures"])
