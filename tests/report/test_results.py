"""`amapf-verify report RESULTS...`: recognising stored results, re-rendering report folders, malformed input."""

import json

import pytest

from amapf_verify.cli import main
from amapf_verify.report import InstanceArtifacts, write_report
from amapf_verify.report.results import classify

from report_helpers import report_model, small_instance, small_plan


def test_classify_by_content():
    assert classify({"format": "amapf-verify-report/1"}) == "report"
    assert classify({"format": "amapf-verify-trace/1", "iterations": []}) == "trace"
    assert classify({"certified": True, "violations": []}) == "certificate"
    assert classify({"agrees": False, "disagreements": [{}]}) == "recheck"
    assert classify({"results": [{"lemma": "lemma2", "status": "certified"}]}) == "proofs"
    assert classify({"lemma": "lemma4", "status": "refuted"}) == "proof"
    assert classify({"target": "collision", "examined": 5, "counterexamples": []}) == "search"
    assert classify({"target": "lemma", "found": True, "kind": "lemma", "summary": "x"}) == "search verdict"
    assert classify({"checked": {"lemma4": 1}, "violations": ["v"], "lemma_failures": []}) == "lemma checks"
    assert classify({"moves": []}) == "plan"
    assert classify({"starts": [], "goals": []}) == "instance"
    assert classify({"something": 1}) == "unknown"
    assert classify([1, 2]) == "unknown"


def test_rerender_a_report_folder(tmp_path):
    arts = {"two agents": InstanceArtifacts(small_instance(), plans={"exact": small_plan()})}
    write_report(report_model(), arts, tmp_path / "first")
    assert main(["report", str(tmp_path / "first"), "--out", str(tmp_path / "again")]) == 0
    again = json.loads((tmp_path / "again" / "report.json").read_text())
    assert again["certified"] is True
    assert [r["name"] for r in again["instances"]] == ["two agents"]
    assert (tmp_path / "again" / "plan-two_agents.png").is_file()  # redrawn from the stored plan artifact
    assert {c["claim"] for c in again["claims"]} >= {"Lemma 4", "Theorem 6"}


def test_proofs_and_search_results(tmp_path):
    (tmp_path / "p.json").write_text(json.dumps({"results": [
        {"lemma": "lemma2", "status": "certified", "method": "z3", "seconds": 0.1, "counterexample": None},
        {"lemma": "lemma4", "status": "refuted", "method": "bnb", "seconds": 0.1,
         "counterexample": {"A": [0, 0], "B": [2, 0], "C": ["3", "sqrt(3)"], "D": ["3", "-sqrt(3)"]}}]}))
    (tmp_path / "s.json").write_text(json.dumps({"target": "collision", "examined": 40, "seconds": 3,
                                                 "counterexamples": []}))
    assert main(["report", str(tmp_path / "p.json"), str(tmp_path / "s.json"), "--out", str(tmp_path / "o")]) == 1
    rep = json.loads((tmp_path / "o" / "report.json").read_text())
    assert rep["certified"] is False
    assert {c["claim"]: c["verdict"] for c in rep["claims"]}["Lemma 4"] == "refuted"
    assert rep["search"]["examined"] == 40 and rep["search"]["found"] == 0
    assert (tmp_path / "o" / "counterexample-0.png").is_file()


def test_certificates_from_the_certifier(tmp_path):
    from amapf_verify.certify import certify

    cert = certify(small_instance(), small_plan()).to_json()
    (tmp_path / "c.json").write_text(json.dumps(cert))
    assert main(["report", str(tmp_path / "c.json"), "--out", str(tmp_path / "o")]) == 0
    rep = json.loads((tmp_path / "o" / "report.json").read_text())
    assert rep["results"][0]["kind"] == "plan certificate" and rep["results"][0]["status"] == "certified"
    cert["certified"], cert["violations"] = False, [{"check": "agent_gap"}]
    (tmp_path / "c.json").write_text(json.dumps(cert))
    assert main(["report", str(tmp_path / "c.json"), "--out", str(tmp_path / "o2")]) == 1


def test_counterexample_folder(tmp_path):
    ce = tmp_path / "store" / "ce-0001"
    ce.mkdir(parents=True)
    (ce / "instance.json").write_text(json.dumps(small_instance().to_json()))
    (ce / "plan.json").write_text(json.dumps(small_plan().to_json()))
    (ce / "verdict.json").write_text(json.dumps({"target": "lemma", "found": True, "kind": "lemma",
                                                 "summary": "lemma4 hypothesis fails"}))
    (ce / "lemma_checks.json").write_text(json.dumps({"checked": {"lemma4": 2}, "violations": ["lemma4 hyp"],
                                                      "lemma_failures": []}))
    assert main(["report", str(tmp_path / "store"), "--out", str(tmp_path / "o")]) == 1
    rep = json.loads((tmp_path / "o" / "report.json").read_text())
    assert sorted(r["kind"] for r in rep["results"]) == ["counterexample", "per-run lemma checks"]
    assert rep["figures"][-1]["file"] == "counterexample-0.png"
    assert rep["figures"][-1]["caption"].startswith("lemma4 hypothesis fails")
    # the same instance without a verdict saying "found" is drawn as an instance, not a counterexample
    plain = tmp_path / "plain"
    plain.mkdir()
    (plain / "instance.json").write_text(json.dumps(small_instance().to_json()))
    assert main(["report", str(plain), "--out", str(tmp_path / "o2")]) == 0


def test_malformed_results_exit_2_and_write_nothing(tmp_path, capsys):
    (tmp_path / "x.json").write_text('{"hello": 1}')
    assert main(["report", str(tmp_path / "x.json"), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "x.json" in err and "not a result" in err
    (tmp_path / "bad.json").write_text('{"starts": [[0, NaN]], "goals": []}')
    assert main(["report", str(tmp_path / "bad.json"), "--out", str(tmp_path / "o")]) == 2
    assert main(["report", str(tmp_path / "missing.json"), "--out", str(tmp_path / "o")]) == 2
    assert not (tmp_path / "o").exists()
