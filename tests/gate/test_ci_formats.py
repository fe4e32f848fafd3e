"""CI formats (issue 14, item 6): JUnit XML from certify and check --batch; progress lines in non-terminal logs."""

from __future__ import annotations

import io
import json
import time
import xml.etree.ElementTree as ET

from amapf_verify.cli import main
from amapf_verify.progress import Progress, counter

INSTANCE = {"radius": 1, "starts": [[0, 0], [4, 0]], "goals": [[0, 6], [4, 6]]}
GOOD = {"radius": 1, "kind": "sequential", "moves": [
    {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [0, 6]}]}},
    {"agent": 1, "goal": 1, "path": {"start": [4, 0], "pieces": [{"line": [4, 6]}]}}]}
BAD = {"radius": 1, "kind": "sequential", "moves": [  # drives over agent 1's start
    {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [4, 1]}, {"line": [0, 6]}]}},
    {"agent": 1, "goal": 1, "path": {"start": [4, 0], "pieces": [{"line": [4, 6]}]}}]}


def _cases(path):
    root = ET.parse(path).getroot()
    suite = root.find("testsuite")
    out = {}
    for tc in suite.findall("testcase"):
        kids = list(tc)
        out[(tc.get("classname"), tc.get("name"))] = (kids[0].tag, kids[0].get("message")) if kids else ("passed", "")
    return suite, out


def _batch(tmp_path):
    folder = tmp_path / "batch"
    (folder / "nested").mkdir(parents=True)
    for name, plan in (("good", GOOD), ("bad", BAD)):
        (folder / f"{name}.json").write_text(json.dumps(INSTANCE))
        (folder / f"{name}.plan.json").write_text(json.dumps(plan))
    (folder / "nested" / "instance.json").write_text(json.dumps(INSTANCE))
    (folder / "nested" / "plan.json").write_text(json.dumps(GOOD))
    return folder


def test_check_batch_folder_with_junit(tmp_path, capsys):
    folder = _batch(tmp_path)
    xml = tmp_path / "junit.xml"
    assert main(["check", "--batch", str(folder), "--junit-xml", str(xml)]) == 1
    out = capsys.readouterr().out
    assert "2/3 certified" in out
    suite, cases = _cases(xml)
    assert suite.get("tests") == "3" and suite.get("failures") == "1" and suite.get("errors") == "0"
    assert cases[("check", "good.plan.json")][0] == "passed"
    assert cases[("check", "nested/plan.json")][0] == "passed"
    kind, message = cases[("check", "bad.plan.json")]
    assert kind == "failure" and "agent_gap" in message and "agent 0" in message


def test_check_batch_list_file_and_a_malformed_pair(tmp_path, capsys):
    folder = _batch(tmp_path)
    (folder / "broken.plan.json").write_text("{")
    listing = tmp_path / "pairs.txt"
    listing.write_text("# instance plan\nbatch/good.json batch/good.plan.json\n"
                       "batch/good.json batch/broken.plan.json  # malformed\n")
    xml = tmp_path / "junit.xml"
    assert main(["check", "--batch", str(listing), "--junit-xml", str(xml), "--json"]) == 2
    result = json.loads(capsys.readouterr().out)
    assert result["certified"] == 1 and result["total"] == 2
    suite, cases = _cases(xml)
    assert cases[("check", "batch/broken.plan.json")][0] == "error"
    assert cases[("check", "batch/good.plan.json")][0] == "passed"


def test_check_batch_refuses_mixed_arguments(tmp_path, capsys):
    folder = _batch(tmp_path)
    assert main(["check", str(folder / "good.json"), "--batch", str(folder)]) == 2
    assert main(["check", "--batch", str(tmp_path / "nothing")]) == 2


def test_check_junit_for_one_pair(tmp_path, capsys):
    folder = _batch(tmp_path)
    xml = tmp_path / "one.xml"
    assert main(["check", str(folder / "bad.json"), str(folder / "bad.plan.json"), "--junit-xml", str(xml)]) == 1
    _, cases = _cases(xml)
    assert list(cases.values())[0][0] == "failure"


def test_certify_junit(tmp_path, capsys):
    inst = tmp_path / "two.json"
    inst.write_text(json.dumps(INSTANCE))
    xml = tmp_path / "certify.xml"
    assert main(["certify", "--suite", str(inst), "--no-prove", "--junit-xml", str(xml)]) == 0
    suite, cases = _cases(xml)
    assert cases[("certify.instances", "two")][0] == "passed"
    claims = {name: v for (cls, name), v in cases.items() if cls == "certify.claims"}
    assert len(claims) == 12 and claims["Theorem 6"][0] == "passed"  # the paper's 10, Lemma 5, Theorem 6′
    assert claims["Lemma 1"][0] == "skipped"  # --no-prove: not proved, and not a failure either


def test_progress_lines_in_a_log():
    log = io.StringIO()
    p = Progress(stream=log, interval=0.05)
    p("instance a: plan")
    p("instance a: certify")  # within the interval: not printed
    time.sleep(0.2)  # a long stage: the heartbeat speaks
    p("  instance a: certify: failed")  # problems always print
    text = log.getvalue()
    assert "instance a: plan" in text and "still running: instance a: certify" in text and "failed" in text
    assert text.count("instance a: certify (") >= 1 and "] instance a: certify\n" not in text


def test_counter_prints_an_eta_in_a_log():
    log = io.StringIO()
    with counter(4, "certify", unit="move", stream=log, interval=0.0) as tick:
        for _ in range(4):
            tick()
    assert "certify: 1/4 moves (25%)" in log.getvalue() and "ETA" in log.getvalue()
