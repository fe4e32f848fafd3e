"""Pipeline stages: crashes reported as errors, and the stages over the real parts."""

import importlib
import sys

import pytest
from gmpy2 import mpq

from amapf_verify.model import Line, Move, Path, Plan
from amapf_verify.pipeline import Progress, _cost_bound, run_stage

from report_helpers import small_instance, small_plan


def test_a_stage_that_hits_a_missing_library_is_an_error(tmp_path, monkeypatch):
    (tmp_path / "broken_part_for_test.py").write_text("import no_such_third_party_library_xyz\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    rec = run_stage(lambda: importlib.import_module("broken_part_for_test"), Progress(False), "x")
    assert rec["status"] == "error" and "no_such_third_party_library_xyz" in rec["message"]
    sys.modules.pop("broken_part_for_test", None)


def test_run_stage_records_status_and_seconds():
    rec = run_stage(lambda: {"status": "ok", "n": 1}, Progress(False), "ok stage")
    assert rec["status"] == "ok" and rec["n"] == 1 and rec["seconds"] >= 0

    def boom():
        raise ZeroDivisionError("planted")

    rec = run_stage(boom, Progress(False), "crash")
    assert rec["status"] == "error" and rec["message"] == "ZeroDivisionError: planted" and "where" in rec


def test_cost_bound_exact_and_float():
    within = _cost_bound(mpq(21), mpq(14), 2, mpq(1))  # excess 7 ≤ 8
    assert within["within_bound"] is True and within["excess"]["exact"] == "7" and within["compared_in"] == "exact"
    over = _cost_bound(mpq(23), mpq(14), 2, mpq(1))  # excess 9 > 8
    assert over["within_bound"] is False
    exactly = _cost_bound(mpq(22), mpq(14), 2, mpq(1))  # excess 8 = 8: the bound is ≤
    assert exactly["within_bound"] is True
    floats = _cost_bound(20.5, 14.0, 2, mpq(1))
    assert floats["within_bound"] is True and floats["compared_in"] == "float"


def test_certify_stage_with_the_real_certifier():
    from amapf_verify.pipeline import _certify

    rec = _certify(small_instance(), small_plan())
    assert rec["status"] == "certified"
    # by hand: agent 0 walks x = 0 while agent 1 stands at (10, 0): closest centres 10 apart, gap 10 − 2r = 8;
    # the closest approach to the obstacle [4,6]² is 4 (agent 0 at x = 0), clearance gap 4 − r = 3
    assert rec["min_agent_gap"]["exact"] == "8" and rec["min_agent_gap"]["distance"]["exact"] == "10"
    assert rec["min_clearance"]["exact"] == "3"
    # bend agent 0 through the obstacle: the certifier must reject, and the stage must say failed
    bad = small_plan()
    through = Move(0, 0, Path((mpq(0), mpq(0)), [Line((mpq(5), mpq(5))), Line((mpq(0), mpq(10)))]))
    bad = Plan(moves=[through, bad.moves[1]], radius=1)
    rec = _certify(small_instance(), bad)
    assert rec["status"] == "failed" and rec["violations"] > 0 and rec["min_clearance"]["float"] < 0
