"""Float plans that certify (issue 19, item 4): the float planner keeps a margin from every bound where the
instance's slack allows it, so its plans pass the *exact* certifier; an instance too tight for any margin is
said to need the exact kernel.  Ground truth: the exact certifier (never the float planner's own checks)."""

from __future__ import annotations

import dataclasses
import json

import pytest

import planner
from amapf_verify.model import embedded
from amapf_verify.certify import certify
from amapf_verify.cli import main
from amapf_verify.model import load_plan, plan_output_json
from amapf_verify.numbers import get_kernel
from amapf_verify.sweep.generate import generated_instance
from planner.algorithm import FLOAT_ROUNDING, RequirementViolation, check_requirements, float_margin
from planner.freespace import instance_scale

E = get_kernel("exact")

#: float plans the exact certifier rejected before the margin (contacts short by 10⁻¹⁷ … 10⁻¹⁵)
FAILED_BEFORE = ["corridor", "filled_goal_wrap", "movingai_rooms"]
SWEEP_FAILED_BEFORE = [(8, "2sqrt3", 0, 8), (8, "2sqrt3", 1, 3), (8, "4", 1, 10)]


def _has_slack(instance, delta) -> bool:
    try:
        check_requirements(dataclasses.replace(instance, radius=E.num(instance.radius) * (1 + E.num(delta))),
                           "relaxed")
        return True
    except RequirementViolation:
        return False


def _float_plan_certifies(instance) -> tuple:
    res = planner.plan(instance, algorithm="relaxed", kernel="float", trace=False, progress=False)
    assert res.solved, res.error
    cert = certify(instance, load_plan(plan_output_json(res.plan, instance)), kernel="exact")
    return cert.certified, res, cert


@pytest.mark.parametrize("name", FAILED_BEFORE)
def test_embedded_float_plans_certify_exactly(name):
    instance = embedded.load(name)
    ok, res, cert = _float_plan_certifies(instance)
    assert res.float_margin["applied"] is True
    assert ok, [v.message for v in cert.violations[:3]]
    assert float(res.plan.radius) == float(instance.radius)  # planned at r', written for the instance's r


@pytest.mark.parametrize("m,sep,obstacles,seed", SWEEP_FAILED_BEFORE, ids=lambda v: str(v))
def test_sweep_float_plans_certify_exactly(m, sep, obstacles, seed):
    instance = generated_instance(m, sep, "sqrt5", obstacles, seed)
    assert _has_slack(instance, "1e-9")  # in the target set: slack ≥ 10⁻⁹ r
    ok, res, cert = _float_plan_certifies(instance)
    assert ok, [v.message for v in cert.violations[:3]]


@pytest.mark.slow
@pytest.mark.parametrize("name", embedded.names())
def test_every_embedded_float_plan_certifies_or_is_said_tight(name):
    instance = embedded.load(name)
    ok, res, _cert = _float_plan_certifies(instance)
    if res.float_margin["applied"]:
        assert ok
    else:
        assert not _has_slack(instance, "1e-9") and "exact kernel" in res.float_margin["reason"]


def test_the_margin_is_exact_and_above_the_rounding_bound():
    instance = embedded.load("corridor")
    margin = float_margin(instance, "relaxed")
    bound = FLOAT_ROUNDING * instance_scale(instance)
    assert margin["applied"] and margin["tolerance"] == bound
    assert margin["radius"] == E.num(instance.radius) + E.num(2 * bound)  # r' = r + 2B, an exact rational
    # a contact the float planner accepts (≥ r' − B, up to a rounding < B) is > r: the margin exceeds the bound
    assert margin["radius"] - E.num(instance.radius) > E.num(bound)


def test_a_tight_instance_is_planned_without_a_margin_and_said_so():
    instance = embedded.load("mixed_shapes")  # an obstacle at exactly the clearance √5·r
    assert not _has_slack(instance, "1e-12")
    margin = float_margin(instance, "relaxed")
    assert margin["applied"] is False and "tight" in margin["reason"] and "exact kernel" in margin["reason"]


def test_plan_says_a_tight_instance_needs_the_exact_kernel(tmp_path, capsys):
    out = tmp_path / "plan.json"
    code = main(["plan", "embedded:mixed_shapes", "--kernel", "float", "-o", str(out)])
    err = capsys.readouterr().err
    if code == 0:  # the float plan happened to certify: written, and nothing to explain
        assert json.loads(out.read_text())["moves"]
        return
    assert code == 1 and not out.exists()
    assert "the instance is tight" in err and "plan it with the exact kernel" in err


def test_plan_writes_the_float_plan_of_an_instance_with_slack(tmp_path):
    out = tmp_path / "plan.json"
    assert main(["plan", "embedded:corridor", "--kernel", "float", "-o", str(out)]) == 0
    assert main(["check", "embedded:corridor", str(out)]) == 0


def test_the_demo_says_a_tight_float_plan_needs_the_exact_kernel():
    """The demo's float-certificate stage: "needs the exact kernel" with the reason, never a bare "failed"."""
    from amapf_verify.pipeline import _certify_float, _plan
    from amapf_verify.report.record import InstanceArtifacts

    instance = embedded.load("mixed_shapes")
    art = InstanceArtifacts(instance)
    _plan(instance, "float", art)
    rec = _certify_float(instance, art)
    assert rec["status"] in ("certified", "needs the exact kernel")
    if rec["status"] != "certified":
        assert "exact kernel" in rec["message"] and rec["float_margin"]["applied"] is False


def test_the_float_trace_is_rechecked_at_the_radius_it_was_planned_at():
    """The float planner's decisions were made at r'; the exact re-check takes r' from the trace (bounded: a
    margin is rounding-sized) and confirms them there, while the plan itself is certified at r."""
    from amapf_verify.certify import recheck_trace
    from amapf_verify.errors import MalformedInput

    instance = embedded.load("corridor")
    res = planner.plan(instance, algorithm="relaxed", kernel="float", progress=False)
    assert res.trace["float_margin"]["planned_radius"] == res.float_margin["planned_radius"]
    report = recheck_trace(instance, json.loads(json.dumps(res.trace)))
    assert report.agrees, report.disagreements[:3]
    assert report.planned_radius == res.float_margin["planned_radius"]
    bad = dict(res.trace, float_margin={"planned_radius": "2"})
    with pytest.raises(MalformedInput, match="planned radius"):
        recheck_trace(instance, bad)


def _slot_instance():
    """Two racks exactly 2r apart (the dense warehouse's rack gaps): at r the slot between them is passable,
    touching both; at the margin's r' = r + 2B it is closed.  Agent 0's straight path runs through it, the other
    four are in the open.  (Built here, exactly: ground truth is the exact certifier.)"""
    from amapf_verify.model import Instance

    starts = [[0, -4]] + [[10 + 4 * k, -4] for k in range(4)]
    goals = [[0, 4]] + [[10 + 4 * k, 4] for k in range(4)]
    return Instance.from_json({"name": "slot_2r", "radius": 1,
                               "obstacles": [[[-3, -1], [-1, -1], [-1, 1], [-3, 1]], [[1, -1], [3, -1], [3, 1], [1, 1]]],
                               "starts": starts, "goals": goals})


def test_margin_closing_a_2r_slot_forgets_only_the_columns_that_use_it():
    """The margin run rejects the slot's edge (the accelerator admits it, its slack ≫ B): that edge is banned and
    only the column whose tree used it is recomputed — before, every column was (m of them: on the dense warehouse
    at m = 1000 that doubled the float plan's time).  The plan still certifies exactly at r."""
    instance = _slot_instance()
    ok, res, cert = _float_plan_certifies(instance)
    assert res.float_margin["applied"] is True
    assert ok, [v.message for v in cert.violations[:3]]
    assert res.counters["edges_rejected"] >= 1  # several tangents run through the slot, one rejected at a time
    # each rejection recomputes the one column whose tree used the edge (before: all m columns, 25 here)
    assert res.counters["columns_recomputed"] <= res.counters["edges_rejected"]


def test_nodes_of_inverts_node_key():
    from planner.freespace import FreeSpace
    from planner.geodesics import TangentGraph

    instance = _slot_instance()
    fs = FreeSpace(get_kernel("float"), instance)
    fs.fill(2)
    graph = TangentGraph(fs, [0, 1, 3, 4], [0, 1, 3, 4])
    keys = [graph.node_key(n) for n in range(graph.N)]
    assert any(k[0] == "BT" for k in keys) and any(k[0] == "PT" for k in keys)
    absent = [("T", "s", 2), ("BT", ("v", 99), ("v", 0), 0, 0, 0), ("PT", ("g", 2), ("v", 0), 0, 0)]
    want = {}
    for n, k in enumerate(keys):
        want.setdefault(k, []).append(n)
    assert graph.nodes_of(keys + absent) == want
