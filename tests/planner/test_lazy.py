"""The lazy refresh: a stale pair the assignment picks is recomputed, never trusted; the incremental assignment
and its duals agree with scipy's solver.  Ground truth: scipy's
``linear_sum_assignment`` on geodesic matrices from a freshly built tangent graph (none of the lazy bookkeeping)."""

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from planner.algorithm import _Planner
from planner.assignment import IncrementalAssignment
from planner.freespace import FreeSpace
from planner.geodesics import TangentGraph

from .test_algorithm import generic_instance


def true_lengths(inst, kernel, starts, goals, filled):
    """Geodesic matrix of F with these goals filled, from a tangent graph built from scratch."""
    from amapf_verify.numbers import get_kernel

    fs = FreeSpace(get_kernel(kernel), inst)
    for q in filled:
        fs.fill(q)
    g = TangentGraph(fs, starts, goals)
    return g.lengths(list(range(len(starts))), list(range(len(goals))))


def optimal_cost(D):
    r, c = linear_sum_assignment(np.where(np.isfinite(D), D, 1e18))
    return D[r, c].sum()


def planner_for(inst, kernel="exact"):
    return _Planner(inst, "relaxed", kernel, record_trace=False, progress=False)


@pytest.mark.parametrize("kernel", ["float", "exact"])
def test_a_planted_stale_pair_that_is_picked_is_recomputed(kernel):
    inst = generic_instance(7, m=6)
    p = planner_for(inst, kernel)
    p.solve_assignment()
    truth = true_lengths(inst, kernel, range(6), range(6), [])
    a = 0
    g = next(q for q in range(6) if q != p.assign[a])
    # plant: the pair looks almost free and is only a lower bound (stale) — the assignment will pick it
    p.D[a, g] = 1e-6
    p.exact_at[a, g] = -1
    p.lap = IncrementalAssignment(p.D, p.rem_starts, p.rem_goals, tol=1e-12 * p.fs.scale)
    p.assign = None
    p.solve_assignment()
    assert p.D[a, g] == pytest.approx(truth[a, g], rel=1e-9)  # recomputed, not the planted value
    cost = sum(truth[s, q] for s, q in p.assign.items())
    assert cost == pytest.approx(optimal_cost(truth), rel=1e-12)
    assert p.counters["columns_recomputed"] >= 1


@pytest.mark.parametrize("kernel", ["float", "exact"])
@pytest.mark.parametrize("seed", [1, 18])
def test_a_stale_pair_whose_path_a_new_disc_blocks_is_recomputed(kernel, seed):
    inst = generic_instance(seed, m=6)
    p = planner_for(inst, kernel)
    p.solve_assignment()
    # fill a goal whose 2r-disc meets the assigned path of another agent (not a legal step of the algorithm:
    # the test forces the lazy bookkeeping to see a blocked exact pair)
    two_r = 2 * p.rf
    found = None
    for a, ga in p.assign.items():
        path = p.path_cache[(a, ga)]
        d = path.float_distance(p.goals_f)
        for q in range(6):
            if q != ga and d[q] < two_r - 0.05:
                found = (a, ga, q)
                break
        if found:
            break
    assert found is not None, "the instance was chosen to have a goal disc across another assigned path"
    a, ga, q = found
    owner = next(b for b, x in p.assign.items() if x == q)
    old = p.D[a, ga]
    p.rem_starts.remove(owner)
    p.rem_goals.remove(q)
    p.fs.fill(q)
    p.lap.remove(owner, q)
    p.assign = None
    p.solve_assignment()
    S, T = list(p.rem_starts), list(p.rem_goals)
    truth = true_lengths(inst, kernel, S, T, [q])
    cost = sum(truth[S.index(s), T.index(x)] for s, x in p.assign.items())
    assert cost == pytest.approx(optimal_cost(truth), rel=1e-12)
    if p.assign.get(a) == ga:  # still chosen: then with its true, longer length
        assert p.D[a, ga] == pytest.approx(truth[S.index(a), T.index(ga)], rel=1e-9)
        assert p.D[a, ga] > old


def test_the_incremental_assignment_and_its_duals_match_scipy():
    rng = np.random.default_rng(3)
    for _ in range(20):
        m = int(rng.integers(2, 25))
        C = rng.uniform(0, 10, (m, m)).round(int(rng.integers(0, 3)))
        A = IncrementalAssignment(C, range(m), range(m), 1e-9)
        for _step in range(min(4, m - 1)):
            sig = A.solve()
            rows, u, cols, v = A.duals()
            sub = C[np.ix_(rows, cols)]
            assert sum(C[i, j] for i, j in sig.items()) == pytest.approx(optimal_cost(sub), abs=1e-9)
            assert (u[:, None] + v[None, :] <= sub + 1e-9).all()
            i = int(rng.choice(rows))
            A.remove(i, sig[i])
            j = int(rng.choice(np.nonzero(A.active_col)[0]))
            C[:, j] += rng.uniform(0, 3, m)  # entries only ever rise
            A.cost_changed([j])
