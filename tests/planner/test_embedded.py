"""Every embedded instance: valid for its algorithm, solved under every kernel, safe (the planner's check and the
independent certifier), and the 6(a)/6(b) instances really take those branches (read from the trace)."""

import pytest

import planner
from amapf_verify.model import embedded
from amapf_verify.certify import certify, recheck_trace
from amapf_verify.model import load_plan
from amapf_verify.model.validation import validate
from planner.algorithm import SEPARATION

NAMES = embedded.names()
SLOW_SYMBOLIC = {"warehouse", "corridor", "movingai_rooms"}  # sympy decisions on nested radicals: seconds each

SLOW_SYMBOLIC |= {"mixed_shapes"}  # two 6(a) steps round polygon corners: ~10 s in sympy


def test_the_issue_s_families_are_shipped():
    for name in ("open_field", "warehouse", "corridor", "dense_hex", "fig1_step6a", "fig3_step6b"):
        assert name in NAMES


@pytest.mark.parametrize("name", NAMES)
def test_valid_for_the_relaxed_algorithm(name):
    assert validate(embedded.load(name), separation=SEPARATION["relaxed"]).valid


@pytest.mark.parametrize("name", NAMES)
def test_solved_safe_and_certified(name, kernel):
    if kernel.name == "symbolic" and name in SLOW_SYMBOLIC:
        pytest.skip("covered by the slow variant")
    _solve_and_certify(name, kernel.name)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(SLOW_SYMBOLIC))
def test_solved_safe_and_certified_symbolic(name):
    _solve_and_certify(name, "symbolic")


def _solve_and_certify(name, kernel):
    inst = embedded.load(name)
    res = planner.plan(inst, "relaxed", kernel)
    assert res.solved, res.error
    assert len(res.plan.moves) == inst.m
    assert planner.check_moves(inst, res.plan, kernel) == []
    assert res.cost_bound_ok
    if kernel != "float":  # float plans touch obstacles up to rounding; the exact certifier judges exact plans
        plan = load_plan(res.plan.to_json(kernel))  # read back exactly, as a checker would
        cert = certify(inst, plan, kernel="exact")
        assert cert.certified, cert.violations[:3]
        report = recheck_trace(inst, res.trace, kernel="exact")
        assert report.agrees, report.disagreements[:3]


def branches(name, algorithm="relaxed", kernel="exact"):
    res = planner.plan(embedded.load(name), algorithm, kernel)
    assert res.solved, res.error
    return [it["branch"] for it in res.trace["iterations"]], res


def test_fig1_takes_step_6a_under_both_algorithms():
    for algorithm in ("relaxed", "original"):
        b, _ = branches("fig1_step6a", algorithm)
        assert "6a" in b


def test_fig3_takes_step_6b_and_its_hypotheses_hold_exactly(reference):
    b, res = branches("fig3_step6b")
    assert "6b" in b
    it = next(it for it in res.trace["iterations"] if it["branch"] == "6b")
    K = reference
    tau = [K.num(c) for c in it["lemma4"]["A"]]
    junction = [K.num(c) for c in it["junction"]]
    s_i = [K.num(c) for c in it["lemma4"]["C"]]
    exit_pt = [K.num(c) for c in it["blocking_point"]]

    def sq(p, q):
        return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2

    assert K.cmp(sq(junction, tau), 4) == 0  # eq. 9: exactly 2r from τ
    assert K.cmp(sq(exit_pt, s_i), 4) == 0  # the exit point is on the blocker's 2r-circle
    assert K.cmp(sq(exit_pt, tau), 4) < 0  # hence 6(b), not 6(a)
    assert K.cmp(sq(junction, s_i), 4) <= 0  # Lemma 4: |BC| ≤ 2
    assert K.cmp(sq(tau, s_i), 12) >= 0  # Lemma 4: |AC| ≥ 2√3
    assert it["lemma3"]["crossings"] == 1 and it["lemma3"]["holds"]


def test_dense_hex_is_packed_just_above_two_root_three(reference):
    inst = embedded.load("dense_hex")
    K = reference
    pts = list(inst.starts) + list(inst.goals)
    least = min((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 for i, a in enumerate(pts) for b in pts[i + 1:])
    assert K.cmp(K.num(least), 12) > 0 and K.cmp(K.num(least), K.num("12.000000001")) < 0
    assert not validate(inst, separation=SEPARATION["original"]).valid  # beyond the original algorithm
    b, _ = branches("dense_hex")
    assert "6a" in b


def test_original_algorithm_on_the_instances_it_accepts():
    for name in NAMES:
        inst = embedded.load(name)
        if validate(inst, separation=SEPARATION["original"]).valid:
            res = planner.plan(inst, "original", "exact")
            assert res.solved, (name, res.error)
            assert res.steps["6b"] == 0
        else:
            res = planner.plan(inst, "original", "exact")
            assert not res.solved and res.failure == "requirements"


def test_filled_goal_wrap_turns_round_a_filled_goal_at_2r(exact_kernel):
    K = exact_kernel
    inst = embedded.load("filled_goal_wrap")
    res = planner.plan(inst, "relaxed", K.name)
    assert res.solved
    filled, wraps = [], 0
    for mv in res.plan.moves:
        cur = mv.path.start
        for pc in mv.path.pieces:
            if type(pc).__name__ == "Arc":
                for g in filled:
                    c = (K.num(inst.goals[g][0]), K.num(inst.goals[g][1]))
                    if K.sign(pc.center[0] - c[0]) == 0 and K.sign(pc.center[1] - c[1]) == 0:
                        rho_sq = (cur[0] - c[0]) ** 2 + (cur[1] - c[1]) ** 2
                        assert K.cmp(rho_sq, 4 * K.num(inst.radius) ** 2) == 0
                        wraps += 1
            cur = pc.to
        filled.append(mv.goal)
    assert wraps >= 1
