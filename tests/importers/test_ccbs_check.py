"""A CCBS run imports in one command and checks in one command; the verdicts on the hand-written fixtures are
argued here, by hand, from the fixture geometry (tests/importers/data/ccbs/README.md):

* grid4 (r = 1/2, 4-connected): agents in adjacent rows move in lockstep, 1 = 2r apart, and every agent runs along
  a wall or the map's edge 1/2 = r away; the agent of row 2 stays at its goal beside a blocked cell; every duration
  equals its length (1) — CERTIFIED, closest agents and obstacles at gap exactly 0.
* grid8 (r = 0.3): all pairs ≥ 1 apart (rows/columns separate them), every obstacle ≥ 1/2 away; but agent 0's last
  diagonal lasts 1.4142135623730949 < √2 (CCBS's printed double): faster than speed 1 — only a speed violation.
* grid16 / grid32 (r = 1/4): agent 0 stays in rows 0–1, agent 1 in rows 2–3 (≥ 1 apart); the knight moves keep
  ≥ 1/2 from the blocked cell, grid32's (−1, −3) move passes the corner (2.5, 4.5) of cell (2, 5) at 1/√10 > 1/4;
  durations 2.2360679774997898 > √5, 3.1622776601683795 > √10 — CERTIFIED.
* roadmap (r = 1/4): agents on the square's sides stay ≥ 3 apart; agent 1 runs from n3 to the centre while agent 2
  runs along the top, squared distance (4 − 1.8t)² + (0.6t)² ≥ 1.6 > 1/4 — CERTIFIED.
* pass_overlap / pass_touch (r = 1/4): two agents pass head-on on parallel edges d apart, at t = 5 exactly d apart:
  d = 0.49999999975 = 2r − 10⁻⁹·r is a violation of depth exactly 10⁻⁹ r; d = 1/2 = 2r is an exact touch —
  CERTIFIED.
"""

import json
from fractions import Fraction as Fr
from pathlib import Path

import pytest

from amapf_verify.cli import main

DATA = Path(__file__).parent / "data" / "ccbs"
CERTIFIED = ["grid4", "grid16", "grid32", "roadmap", "pass_touch"]


def import_run(name, folder: Path):
    shared = "pass" if name.startswith("pass") else name
    inst, plan = folder / f"{name}.json", folder / f"{name}.plan.json"
    code = main(["import", "ccbs", str(DATA / f"{name}_map.xml"), str(DATA / f"{shared}_task.xml"),
                 str(DATA / f"{name}_log.xml"), "--config", str(DATA / f"{shared}_config.xml"),
                 "-o", str(inst), "--plan", str(plan)])
    assert code == 0
    return inst, plan


def certificate(name, tmp_path, capsys, *flags):
    inst, plan = import_run(name, tmp_path)
    capsys.readouterr()
    code = main(["check", str(inst), str(plan), "--json", *flags])
    return code, json.loads(capsys.readouterr().out)


@pytest.mark.parametrize("name", CERTIFIED)
def test_fixtures_that_certify(name, tmp_path, capsys):
    code, cert = certificate(name, tmp_path, capsys)
    assert code == 0 and cert["certified"] and cert["violations"] == []


@pytest.mark.parametrize("name", ["grid4", "pass_touch"])
def test_an_exact_touch_at_2r_certifies_with_gap_zero(name, tmp_path, capsys):
    _, cert = certificate(name, tmp_path, capsys)
    assert Fr(cert["min_agent_gap"]["gap"]) == 0 and Fr(cert["min_agent_gap"]["distance"]) == 2 * Fr(cert["radius"])


def test_grid4_touches_the_walls_at_exactly_r(tmp_path, capsys):
    _, cert = certificate("grid4", tmp_path, capsys)
    assert Fr(cert["min_clearance"]["gap"]) == 0


def test_an_overlap_of_1e_9_r_between_moving_agents_is_caught_with_its_depth(tmp_path, capsys):
    code, cert = certificate("pass_overlap", tmp_path, capsys)
    assert code == 1 and not cert["certified"]
    (v,) = cert["violations"]
    r = Fr(cert["radius"])
    assert v["check"] == "agent_gap" and {v["agent"], v["other_agent"]} == {0, 1}
    assert v["time"] == [5.0, 5.0]
    assert Fr(v["gap"]) == Fr("0.49999999975") - 2 * r == -Fr("1e-9") * r  # exact shortfall: 10⁻⁹ r
    assert v["depth_r"] == pytest.approx(1e-9, rel=1e-12)


def test_ccbs_s_rounded_diagonal_is_a_speed_violation_only(tmp_path, capsys):
    code, cert = certificate("grid8", tmp_path, capsys)
    assert code == 1
    (v,) = cert["violations"]
    assert v["check"] == "speed" and v["move"] == 0 and v["piece"] == 2
    assert 0 < v["depth_r"] < 1e-15  # √2 − 1.4142135623730949 ≈ 1.5e-16 cells, in units of r = 0.3


def test_batch_and_junit_accept_the_imported_pairs(tmp_path, capsys):
    runs = tmp_path / "runs"
    runs.mkdir()
    names = CERTIFIED + ["grid8", "pass_overlap"]
    for name in names:
        import_run(name, runs)
    junit = tmp_path / "ccbs.xml"
    code = main(["check", "--batch", str(runs), "--junit-xml", str(junit)])
    assert code == 1
    import xml.etree.ElementTree as ET

    cases = {c.get("name"): c for c in ET.parse(junit).getroot().iter("testcase")}
    assert len(cases) == len(names)
    failed = {name for name, c in cases.items() if c.find("failure") is not None}
    assert {n.split(".")[0].split("/")[-1] for n in failed} == {"grid8", "pass_overlap"}


def test_snap_makes_ccbs_s_rounded_durations_exact_and_certifies(tmp_path, capsys):
    code, cert = certificate("grid8", tmp_path, capsys, "--snap")
    assert code == 0 and cert["certified"] and cert["violations"] == []


def test_tolerance_labels_the_1e_9_r_pass_and_never_calls_it_certified(tmp_path, capsys):
    code, cert = certificate("pass_overlap", tmp_path, capsys, "--tolerance", "1e-6")
    assert not cert["certified"] and cert["verdict"] == "certified_within_tolerance"
    code, cert = certificate("pass_overlap", tmp_path, capsys, "--tolerance", "1e-10")
    assert code == 1 and not cert["certified"] and cert["verdict"] != "certified_within_tolerance"
