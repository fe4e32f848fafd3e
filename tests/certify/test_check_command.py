"""`amapf-verify check`: exit codes 0 / 1 / 2, the certificate file, --json, --trace."""

import json

from amapf_verify.cli import main

from .helpers import trace_6a


def write(tmp_path, name, obj):
    p = tmp_path / name
    p.write_text(json.dumps(obj))
    return str(p)


INSTANCE = {"radius": 1, "starts": [[0, 0], [4, 0]], "goals": [[0, 6], [4, 6]]}
GOOD = {"radius": 1, "kind": "sequential", "moves": [
    {"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [0, 6]}]}},
    {"agent": 1, "goal": 1, "path": {"start": [4, 0], "pieces": [{"line": [4, 6]}]}}]}


def test_certified_exit_0_and_certificate_file(tmp_path, capsys):
    inst, plan = write(tmp_path, "i.json", INSTANCE), write(tmp_path, "p.json", GOOD)
    cert = tmp_path / "cert.json"
    assert main(["check", inst, plan, "-o", str(cert)]) == 0
    assert "CERTIFIED" in capsys.readouterr().out
    assert json.loads(cert.read_text())["certified"] is True


def test_not_certified_exit_1_json(tmp_path, capsys):
    bad = json.loads(json.dumps(GOOD))
    bad["moves"][0]["path"]["pieces"] = [{"line": [3, 1]}, {"line": [0, 6]}]  # √2 from agent 1's start
    inst, plan = write(tmp_path, "i.json", INSTANCE), write(tmp_path, "p.json", bad)
    assert main(["check", inst, plan, "--json"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["certified"] is False and out["violations"][0]["check"] == "agent_gap"


def test_malformed_exit_2_one_line_no_output(tmp_path, capsys):
    bad = json.loads(json.dumps(GOOD))
    bad["moves"][0]["agent"] = 7
    inst, plan = write(tmp_path, "i.json", INSTANCE), write(tmp_path, "p.json", bad)
    cert = tmp_path / "cert.json"
    assert main(["check", inst, plan, "-o", str(cert)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "p.json" in err[0] and "agent 7 out of range" in err[0]
    assert not cert.exists()
    assert main(["check", inst, str(tmp_path / "missing.json")]) == 2


def test_trace_recheck(tmp_path, capsys):
    inst_obj, trace = trace_6a()
    inst = write(tmp_path, "i.json", inst_obj.to_json())
    plan = write(tmp_path, "p.json", {"radius": 1, "kind": "sequential", "moves": [
        {"agent": 1, "goal": 0, "path": trace["paths"][2]},
        {"agent": 0, "goal": 1, "path": {"start": [0, 0], "pieces": [{"line": [-3, 5]}, {"line": [5, 10]}]}}]})
    good = write(tmp_path, "t.json", trace)
    assert main(["check", inst, plan, "--trace", good]) == 0
    assert "every decision confirmed" in capsys.readouterr().out
    trace["iterations"][0]["branch"] = "6b"
    flipped = write(tmp_path, "t2.json", trace)
    assert main(["check", inst, plan, "--trace", flipped, "--json"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["certified"] is True and out["recheck"]["agrees"] is False
    assert out["recheck"]["disagreements"][0]["decision"] == "branch"
