"""The algorithm: decisions agree across kernels, hypothesis-generated valid instances are solved safely, the
incremental bookkeeping changes nothing, failures are reported (never a plan), output is reproducible."""

import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

import planner
from amapf_verify.model import embedded
from amapf_verify import strategies
from amapf_verify.certify import certify
from amapf_verify.jsonio import dumps
from amapf_verify.model import Instance, load_plan


def decisions(res):
    return [(it["standalone_goal"], it["standalone_agent"], it["blocker"], it["branch"], it["move"]["agent"],
             it["move"]["goal"]) for it in res.trace["iterations"]]


def generic_instance(seed, m=6, obstacles=True):
    """Random valid instance with 2-decimal coordinates and margins ≥ 0.05 above every bound (generic)."""
    rng = np.random.default_rng(seed)
    side = 6.0 * np.sqrt(m) + 6
    obs = [[[side / 2 - 1, side / 2 - 1.5], [side / 2 + 1, side / 2 - 1.5], [side / 2 + 1, side / 2 + 1.5],
            [side / 2 - 1, side / 2 + 1.5]]] if obstacles else []
    pts = []
    while len(pts) < 2 * m:
        p = np.round(rng.uniform(2.4, side - 2.4, 2), 2)
        if obstacles and (abs(p[0] - side / 2) < 1 + 2.3 and abs(p[1] - side / 2) < 1.5 + 2.3):
            continue
        if all(np.hypot(*(p - q)) >= 3.52 for q in pts):
            pts.append(p)
    txt = lambda v: f"{int(round(v * 100))}/100"  # noqa: E731
    return Instance.from_json({"starts": [[txt(x), txt(y)] for x, y in pts[:m]],
                               "goals": [[txt(x), txt(y)] for x, y in pts[m:]],
                               "obstacles": [[[txt(x), txt(y)] for x, y in p] for p in obs],
                               "bounds": [[0, 0], [txt(side), txt(side)]]})


@pytest.mark.parametrize("seed", range(6))
def test_kernels_make_the_same_decisions_on_generic_inputs(seed):
    inst = generic_instance(seed, m=5)
    runs = {k: planner.plan(inst, "relaxed", k) for k in ("float", "exact", "symbolic")}
    for k, res in runs.items():
        assert res.solved, (k, res.error)
    assert decisions(runs["float"]) == decisions(runs["exact"]) == decisions(runs["symbolic"])


@pytest.mark.parametrize("seed", range(4))
def test_incremental_bookkeeping_changes_no_decision(seed):
    """Recomputing every pair and re-solving the assignment at every iteration gives the same moves — or, where
    two optimal assignments tie (geodesics sharing a tangent point make exact ties common), an assignment of the
    same cost at the first iteration where they part."""
    inst = generic_instance(100 + seed, m=8)
    fast = planner.plan(inst, "relaxed", "exact")
    slow = planner.plan(inst, "relaxed", "exact", incremental=False)
    assert fast.solved and slow.solved
    _same_or_tied(fast, slow)


def _same_or_tied(fast, slow):
    for a, b in zip(fast.trace["iterations"], slow.trace["iterations"]):
        assert a["assignment_cost"] == pytest.approx(b["assignment_cost"], rel=1e-12, abs=1e-9)
        if decisions_of(a) != decisions_of(b):
            return
    assert decisions(fast) == decisions(slow)
    assert fast.cost == pytest.approx(slow.cost, rel=1e-12)


def decisions_of(it):
    return (it["standalone_goal"], it["standalone_agent"], it["blocker"], it["branch"], it["move"]["agent"],
            it["move"]["goal"])


@pytest.mark.slow
def test_incremental_bookkeeping_on_an_obstacle_map(bench_planner):
    inst = bench_planner.random_instance(60, 3)
    _same_or_tied(planner.plan(inst, "relaxed", "float"), planner.plan(inst, "relaxed", "float", incremental=False))


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(strategies.instances(max_agents=5))
def test_valid_instances_are_solved_safely(inst):
    res = planner.plan(inst, "relaxed", "exact")
    assert res.solved, res.error
    assert planner.check_moves(inst, res.plan, "exact") == []
    cert = certify(inst, load_plan(res.plan.to_json("exact")), kernel="exact")
    assert cert.certified, cert.violations[:2]
    assert res.cost_bound_ok


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(strategies.instances(max_agents=4, obstacles=False))
def test_exact_and_symbolic_agree_on_near_bound_instances(inst):
    a = planner.plan(inst, "relaxed", "exact")
    b = planner.plan(inst, "relaxed", "symbolic")
    assert a.solved and b.solved
    assert decisions(a) == decisions(b)


def test_the_trace_has_the_documented_fields():
    res = planner.plan(embedded.load("fig3_step6b"), "relaxed", "exact")
    tr = res.trace
    assert tr["format"] == "amapf-verify-trace/1" and tr["algorithm"] == "relaxed" and tr["kernel"] == "exact"
    fields = ["index", "remaining_starts", "remaining_goals", "filled_goals", "assignment", "assignment_cost",
              "standalone_goal", "standalone_agent", "blocker", "blocking_point", "blocking_piece",
              "blocking_ties", "branch", "junction", "junction_piece", "move", "lemma2", "lemma3", "lemma4",
              "standing"]
    for it in tr["iterations"]:
        assert list(it)[:len(fields)] == fields
        assert 0 <= it["move"]["path"] < len(tr["paths"])
        assert len(it["standing"]) == len(it["remaining_starts"]) - 1 + len(it["filled_goals"])
    json.loads(dumps(tr))  # plain JSON


def test_same_input_same_bytes():
    inst = embedded.load("corridor")
    a = planner.plan(inst, "relaxed", "exact")
    b = planner.plan(inst, "relaxed", "exact")
    assert dumps(a.plan.to_json("exact")) == dumps(b.plan.to_json("exact"))
    assert dumps(a.trace) == dumps(b.trace)


def test_requirements_are_enforced():
    inst = Instance.from_json({"starts": [[0, 0], [3, 0]], "goals": [[0, 10], [3, 10]]})
    res = planner.plan(inst, "relaxed", "exact")
    assert not res.solved and res.failure == "requirements" and res.plan is None
    assert "separation" in res.error
    with pytest.raises(planner.RequirementViolation):
        planner.plan(inst, "relaxed", "exact", raise_errors=True)
    near = Instance.from_json({"starts": [[0, 0], ["3.5", 0]], "goals": [[0, 10], ["3.5", 10]]})
    assert planner.plan(near, "relaxed", "exact").solved
    assert planner.plan(near, "original", "exact").failure == "requirements"


def test_no_standalone_goal_stops_with_the_state():
    """Outside the requirements (overlapping goals) no goal is standalone: a Theorem 5 failure, reported with
    the full state and no plan."""
    inst = Instance.from_json({"starts": [[0, 0], [10, 0]], "goals": [[5, "1/2"], [5, "-1/2"]]})
    res = planner.plan(inst, "relaxed", "exact", check=False)
    assert not res.solved and res.plan is None and res.failure == "no_standalone_goal"
    assert "Theorem 5" in res.error
    st = res.counterexample_state
    assert st["format"] == "amapf-verify-counterexample/1"
    assert Instance.from_json(st["instance"]) == inst
    assert st["prefix_plan"]["moves"] == [] and st["remaining_starts"] == [0, 1]
    assert len(st["assignment"]) == 2 and st["conflicts"]
    assert res.counterexample == inst
    with pytest.raises(planner.NoStandaloneGoal):
        planner.plan(inst, "relaxed", "exact", check=False, raise_errors=True)


def test_original_uses_the_blocking_point_even_when_relaxed_would_not():
    """fig3_step6b is outside the original algorithm's requirements; run unchecked the original step 6 moves the
    blocker to γ_j(t) itself (branch recorded as 6a), the relaxed one to γ_j(t′)."""
    inst = embedded.load("fig3_step6b")
    orig = planner.plan(inst, "original", "exact", check=False)
    assert orig.solved and orig.steps["6b"] == 0 and orig.steps["6a"] >= 1


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(strategies.instances(max_agents=5))
def test_float_kernel_solves_valid_instances_too(inst):
    res = planner.plan(inst, "relaxed", "float")
    assert res.solved, res.error
    assert planner.check_moves(inst, res.plan, "float") == []


@pytest.mark.parametrize("kernel", ["float", "exact"])
@pytest.mark.parametrize("scene", ["fig1_step6a", "mixed_shapes", "dense_hex"])
def test_last_exit_skips_only_pieces_that_cannot_meet_the_circle(scene, kernel):
    """last_blocker skips the exact crossings of the pieces the float view puts beyond 2r + margin from a start
    (``near``): over every start and every (start, goal) geodesic of the first graph, the last exit found with the
    mask is the one the exact crossings of every piece give."""
    from planner.algorithm import _Planner, _Recomputed

    p = _Planner(embedded.load(scene), "relaxed", kernel, False, False)
    p.compute_columns(list(p.rem_goals))
    K, checked = p.K, 0
    for a in p.rem_starts:
        for g in p.rem_goals:
            if not np.isfinite(p.D[a, g]):
                continue
            try:
                path = p.path_for(a, g)
            except _Recomputed:  # a column kept without its tree: computed again, then the path
                path = p.path_for(a, g)
            near = p.pieces_near(path, p.rem_starts)
            for col, i in enumerate(p.rem_starts):
                full = p.last_exit(path, p.starts[i])
                masked = p.last_exit(path, p.starts[i], near[:, col])
                assert (full is None) == (masked is None), (a, g, i)
                if full is not None:
                    assert full[0] == masked[0] and K.cmp(full[1], masked[1]) == 0, (a, g, i)
                    checked += 1
    assert checked >= len(p.rem_starts)  # every path leaves its own start's disc, at least
