"""The demo / certify commands end to end on real parts, determinism of the report model, CLI errors."""

import json

import pytest

from amapf_verify.cli import main
from amapf_verify.pipeline import check_instance
from amapf_verify.report import comparable, strip_seconds

from report_helpers import small_instance


def test_certify_suite_folder(tmp_path, capsys):
    """The hand-made instance is valid (closest points 10 apart ≥ 2√3; the obstacle [4,6]² is √32 > √5 from every
    start and goal) and easy; it must be certified, exit 0."""
    suite = tmp_path / "suite"
    suite.mkdir()
    (suite / "two.json").write_text(json.dumps(small_instance().to_json()))
    code = main(["certify", "--suite", str(suite), "--no-prove", "--json"])
    out = json.loads(capsys.readouterr().out)
    rec = out["instances"][0]
    assert rec["name"] == "two" and rec["m"] == 2
    assert rec["validation"]["status"] == "ok" and rec["validation"]["valid"] is True
    assert code == 0 and out["certified"] is True
    assert rec["certificate"]["status"] == "certified"
    assert rec["plans"]["exact"]["within_bound"] is True


def test_certify_table_and_bad_suite(tmp_path, capsys):
    assert main(["certify", "--suite", str(tmp_path / "nothing-here")]) == 2
    assert "suite not found" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert main(["certify", "--suite", str(tmp_path / "empty")]) == 2
    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "x.json").write_text('{"starts": [[0, 0]], "goals": []}')
    assert main(["certify", "--suite", str(tmp_path / "bad")]) == 2
    assert "1 starts but 0 goals" in capsys.readouterr().err


def test_same_instance_same_record():
    """Two runs of every per-instance stage give the same record, timings aside."""
    a, _ = check_instance("two", small_instance())
    b, _ = check_instance("two", small_instance())
    assert strip_seconds(a) == strip_seconds(b)
    assert json.dumps(strip_seconds(a)) == json.dumps(strip_seconds(b))


@pytest.mark.slow
def test_embedded_instances_deterministic():
    planner_embedded = __import__("amapf_verify.model.embedded", fromlist=["x"])
    names = planner_embedded.names()
    if not names:
        pytest.skip("the planner ships no embedded instances yet")
    smallest = min(names, key=lambda n: planner_embedded.load(n).m)
    inst = planner_embedded.load(smallest)
    a, _ = check_instance(smallest, inst)
    b, _ = check_instance(smallest, inst)
    assert comparable({"instances": [a]}) == comparable({"instances": [b]})


def test_demo_bad_arguments(capsys):
    assert main(["demo", "--search-examples", "0"]) == 2
    assert "--search-examples" in capsys.readouterr().err
