"""``--algorithm last-exit``: step 6 always joins γ_j at the last exit point, at separation 2√2 r.

The instance below (a sweep packing at exactly 2√2, m = 3) has a step whose exit point lies inside B(τ, 2r): the
relaxed algorithm would take 6(b) there; last-exit joins at the exit point, records the move as "6b" with its
Lemma 5 points, and the plan is certified.  Ground truth: the exact certifier and the exact decision re-check.
"""

from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings

import planner
from amapf_verify import strategies
from amapf_verify.certify import certify, recheck_trace
from amapf_verify.model import Instance, load_plan, snap_to_exact
from amapf_verify.model.validation import validate
from proofs.per_run import check_trace

TIGHT = {"radius": 1, "obstacles": [],
         "starts": [["1767767/1250000", "12247449/5000000"], ["1767767/250000", "12247449/5000000"],
                    [0, "12247449/2500000"]],
         "goals": [["5303301/625000", 0], [0, 0], ["12374369/1250000", "12247449/5000000"]]}


def decisions(res):
    return [(it["standalone_goal"], it["standalone_agent"], it["blocker"], it["branch"], it["move"]["agent"],
             it["move"]["goal"]) for it in res.trace["iterations"]]


def _certified(inst, res):
    plan = snap_to_exact(res.plan, inst) if res.plan.kernel == "float" else load_plan(res.plan.to_json(res.kernel))
    return certify(inst, plan, kernel="exact")


@pytest.mark.parametrize("kernel", ["float", "exact", "symbolic"])
def test_a_junction_inside_the_goal_disc_is_the_exit_point(kernel):
    inst = Instance.from_json(TIGHT)
    assert validate(inst, separation="last-exit").valid and not validate(inst, separation="relaxed").valid
    res = planner.plan(inst, "last-exit", kernel)
    assert res.solved, res.error
    assert res.steps["6b"] == 1
    it = next(i for i in res.trace["iterations"] if i["branch"] == "6b")
    assert it["junction"] == it["blocking_point"] == it["lemma5"]["P"]
    cert = _certified(inst, res)
    assert cert.certified, cert.violations[:2]
    rc = recheck_trace(inst, res.trace, kernel="exact")
    assert rc.agrees, rc.disagreements[:2]
    assert res.cost_bound_ok
    if kernel != "float":
        rep = check_trace(res.trace, TIGHT)
        assert rep["checked"]["lemma5"] == 1 and rep["violations"] == [] and rep["lemma_failures"] == []


def test_kernels_make_the_same_decisions():
    inst = Instance.from_json(TIGHT)
    runs = [planner.plan(inst, "last-exit", k) for k in ("float", "exact", "symbolic")]
    assert decisions(runs[0]) == decisions(runs[1]) == decisions(runs[2])


def test_the_relaxed_rule_differs_there():
    inst = Instance.from_json(TIGHT)
    rel = planner.plan(inst, "relaxed", "exact", check=False)
    le = planner.plan(inst, "last-exit", "exact")
    i_rel = next(i for i in rel.trace["iterations"] if i["branch"] == "6b")
    i_le = next(i for i in le.trace["iterations"] if i["branch"] == "6b")
    assert i_rel["junction"] != i_le["junction"] and i_rel["lemma4"] and "lemma5" not in i_rel


def test_requirements_are_2_sqrt_2():
    inst = Instance.from_json(TIGHT)
    assert not planner.plan(inst, "relaxed", "exact").solved  # below 2√3
    def shrink(p):  # every distance × 999/1000: the least one falls below 2√2
        return [str(Fraction(str(v)) * Fraction(999, 1000)) for v in p]

    below = dict(TIGHT, starts=[shrink(p) for p in TIGHT["starts"]], goals=[shrink(p) for p in TIGHT["goals"]])
    r = planner.plan(Instance.from_json(below), "last-exit", "exact")
    assert not r.solved and r.failure == "requirements"


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(strategies.instances(max_agents=5, separation_sq=8))
def test_instances_at_2_sqrt_2_are_solved_safely(inst):
    res = planner.plan(inst, "last-exit", "exact")
    assert res.solved, res.error
    cert = _certified(inst, res)
    assert cert.certified, cert.violations[:2]
    assert recheck_trace(inst, res.trace, kernel="exact").agrees
    rep = check_trace(res.trace, inst.to_json())
    assert rep["violations"] == [] and rep["lemma_failures"] == [], rep["violations"][:2]
    assert res.cost_bound_ok
