"""``amapf-verify plan``: exit codes, outputs written only when safe and complete, ``--json`` fields."""

import json

import pytest

from amapf_verify.cli import main
from amapf_verify.model import load_plan


@pytest.fixture
def inst_file(tmp_path):
    def write(obj, name="inst.json"):
        p = tmp_path / name
        p.write_text(json.dumps(obj))
        return str(p)
    return write


def test_solved_writes_plan_and_trace(tmp_path, capsys):
    out, tr = tmp_path / "plan.json", tmp_path / "trace.json"
    rc = main(["plan", "embedded:fig3_step6b", "-o", str(out), "--trace", str(tr), "--json"])
    assert rc == 0
    summary = json.loads(capsys.readouterr().out)
    assert set(summary) >= {"solved", "cost", "lower_bound", "steps", "seconds", "cost_bound_ok"}
    assert summary["solved"] and summary["steps"]["6b"] == 1 and summary["cost_bound_ok"]
    # the work done and where the time went
    assert summary["counters"]["columns_computed"] >= 4 and summary["counters"]["graph_builds"] >= 1
    assert {"geodesics", "assignment", "paths", "first_iteration"} <= set(summary["phases"])
    plan = load_plan(str(out))
    assert plan.kernel == "exact" and plan.algorithm == "relaxed" and len(plan.moves) == 4
    assert json.loads(tr.read_text())["format"] == "amapf-verify-trace/1"


def test_original_exact(tmp_path, capsys):
    out = tmp_path / "plan.json"
    assert main(["plan", "embedded:corridor", "--algorithm", "original", "-o", str(out)]) == 0
    assert json.loads(out.read_text())["algorithm"] == "original"


def test_float_plan_is_written_only_if_the_exact_certifier_accepts_it(tmp_path, capsys):
    """The float planner's corridor plan touches an obstacle at rounding size: the certifier decides, not floats."""
    from amapf_verify.certify import certify
    from amapf_verify.model import plan_output_json, Plan
    import planner

    from amapf_verify.model import embedded
    inst = embedded.load("corridor")
    res = planner.plan(inst, algorithm="original", kernel="float")
    expected = certify(inst, Plan.from_json(plan_output_json(res.plan, inst)), kernel="exact").certified
    out = tmp_path / "plan.json"
    code = main(["plan", "embedded:corridor", "--algorithm", "original", "--kernel", "float", "-o", str(out)])
    assert code == (0 if expected else 1)
    assert out.exists() == expected
    if not expected:
        assert "independent certifier rejects" in capsys.readouterr().err


def test_requirement_violation_exits_1_without_output(tmp_path, capsys, inst_file):
    path = inst_file({"starts": [[0, 0], [3, 0]], "goals": [[0, 10], [3, 10]]})
    out = tmp_path / "plan.json"
    assert main(["plan", path, "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert "separation" in err and "Traceback" not in err
    assert not out.exists()


def test_original_refuses_relaxed_only_instance(tmp_path, capsys):
    out = tmp_path / "plan.json"
    assert main(["plan", "embedded:dense_hex", "--algorithm", "original", "-o", str(out), "--json"]) == 1
    assert json.loads(capsys.readouterr().out)["solved"] is False
    assert not out.exists()


@pytest.mark.parametrize("obj", [{"starts": [[0, 0]]}, {"starts": [[0, 0]], "goals": [["x", 1]]}, "not json"])
def test_malformed_input_exits_2(tmp_path, capsys, inst_file, obj):
    path = inst_file(obj) if isinstance(obj, dict) else str(tmp_path / "bad.json")
    if not isinstance(obj, dict):
        (tmp_path / "bad.json").write_text(obj)
    out = tmp_path / "plan.json"
    assert main(["plan", path, "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert not out.exists()


def test_unknown_embedded_name_exits_2(tmp_path, capsys):
    assert main(["plan", "embedded:nope", "-o", str(tmp_path / "p.json")]) == 2


def test_no_standalone_goal_writes_the_state_and_no_plan(tmp_path, capsys, inst_file, monkeypatch):
    """Reaching Theorem 5's failure needs an input outside the requirements, so the requirement gate is lifted
    for this test only; the command must then save the state and write no plan."""
    import planner.algorithm

    monkeypatch.setattr(planner.algorithm, "check_requirements", lambda instance, algorithm: None)
    path = inst_file({"starts": [[0, 0], [10, 0]], "goals": [[5, "1/2"], [5, "-1/2"]]})
    out = tmp_path / "plan.json"
    assert main(["plan", path, "-o", str(out), "--json"]) == 1
    summary = json.loads(capsys.readouterr().out)
    assert summary["solved"] is False and "Theorem 5" in summary["error"]
    state = json.loads((tmp_path / "plan.counterexample.json").read_text())
    assert state["format"] == "amapf-verify-counterexample/1"
    assert not out.exists()
