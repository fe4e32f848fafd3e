"""A certified lower bound on a timed plan's cost (issue 20.5), and the gap to it.

The cost is the sum over agents of the time each one reaches its goal, counted from the plan's first time T0 (CCBS's
flowtime when T0 = 0); an agent that never moves costs 0.  Lower bounds, both in free space with the obstacles
ignored — the straight segment is the single agent's shortest path there, exactly, and a lower bound of it among
obstacles or on any graph (a roadmap, a grid) whose edges are straight:

* **labeled**: Σ_i |s_i − g_i| / max_speed — each agent alone, on its own goal;
* **anonymous**: the optimal assignment's Σ |s_i − g_σ(i)| / max_speed.  By LP duality any u (over starts) and
  v_j = min_i (|s_i − g_j| − u_i) give Σu + Σv ≤ every assignment's cost, so the bound is rigorous for any u; u comes
  from the dual LP solved in doubles (scipy's HiGHS), which only makes it tight.  The distances enter as arb balls'
  lower ends, so rounding can only lower the bound.

The certifier never imports the planner: the planner's geodesics (which would give a tighter bound among obstacles)
are its own business, not evidence here.
"""

from __future__ import annotations

import math

import flint
import numpy as np

#: above this many agents the dual LP (n² constraints) is skipped and u = 0 is used: v_j = the nearest start's
#: distance to goal j, still a valid bound
LP_MAX_AGENTS = 400


def _ball(q) -> "flint.arb":
    from ..numbers.arb import to_arb

    return to_arb(q)


def _distances(starts, goals) -> list:
    """[[arb ball of |s_i − g_j|]] from the exact rational points."""
    out = []
    for s in starts:
        row = []
        for g in goals:
            dx, dy = _ball(s[0] - g[0]), _ball(s[1] - g[1])
            row.append((dx * dx + dy * dy).nonnegative_part().sqrt())
        out.append(row)
    return out


def _dual_starts(d_mid: np.ndarray) -> np.ndarray:
    """u of the assignment's dual LP (max Σu + Σv, u_i + v_j ≤ d_ij) in doubles, or zeros when too big or failed."""
    n = d_mid.shape[0]
    if n == 0 or n > LP_MAX_AGENTS:
        return np.zeros(n)
    from scipy.optimize import linprog
    from scipy.sparse import coo_matrix

    rows = np.arange(n * n)
    i, j = np.divmod(rows, n)
    A = coo_matrix((np.ones(2 * n * n), (np.concatenate([rows, rows]), np.concatenate([i, n + j]))),
                   shape=(n * n, 2 * n))
    res = linprog(-np.ones(2 * n), A_ub=A.tocsr(), b_ub=d_mid.ravel(), bounds=(None, None), method="highs")
    return res.x[:n] if res.status == 0 else np.zeros(n)


def cost_bound(instance, plan) -> dict | None:
    """{"cost", "lower_bound", "gap", "relative_gap", "bound", "agents"}: floats rounded outward (cost exact text
    too), or None for a sequential plan (it has no durations)."""
    from ..numbers import get_kernel

    if plan.kind != "timed":
        return None
    K = get_kernel("exact")
    starts = [(K.num(x), K.num(y)) for x, y in instance.starts]
    goals = [(K.num(x), K.num(y)) for x, y in instance.goals]
    V = K.num(plan.max_speed)
    old = flint.ctx.prec
    flint.ctx.prec = 128
    try:
        firsts = [K.num(mv.times[0]) for mv in plan.moves]
        t0 = min(firsts, key=lambda t: K.interval(t)[0]) if firsts else K.zero
        for t in firsts:  # the exact minimum (doubles only choose a candidate)
            if K.cmp(t, t0) < 0:
                t0 = t
        arrival = {}
        for mv in plan.moves:
            arrival.setdefault(mv.agent, K.num(mv.times[-1]) - t0)  # a second move is a violation anyway
        cost = sum(arrival.values(), K.zero)
        if plan.agents == "labeled":
            n = min(len(starts), len(goals))
            dist = [_distances([starts[i]], [goals[i]])[0][0] for i in range(n)]
            lower = sum(dist, flint.arb(0))
            how = "straight line from each agent's start to its own goal, obstacles ignored, / max_speed"
        else:
            d = _distances(starts, goals)
            mid = np.array([[float(x.mid()) for x in row] for row in d]).reshape(len(starts), len(goals))
            u = _dual_starts(mid) if mid.shape[0] == mid.shape[1] else np.zeros(len(starts))
            ub = [flint.arb(float(x)) for x in u]  # doubles: exact balls
            v = []
            for j in range(len(goals)):
                v.append(min((d[i][j] - ub[i]).lower() for i in range(len(starts))) if starts else flint.arb(0))
            lower = sum(ub, flint.arb(0)) + sum(v, flint.arb(0))
            how = ("optimal assignment of straight-line distances (LP dual bound), obstacles ignored, / max_speed")
        lower = (lower / _ball(V)).lower()
        gap = _ball(cost) - lower
    finally:
        flint.ctx.prec = old
    lo = math.nextafter(float(lower), -math.inf)
    c_float = K.to_float(cost)
    return {"cost": K.to_str(cost), "cost_float": c_float, "lower_bound_float": max(lo, 0.0),
            "gap_float": math.nextafter(float(gap.upper()), math.inf),
            "relative_gap_float": (c_float - lo) / lo if lo > 0 else None, "bound": how,
            "agents": plan.agents, "counted_from": K.to_str(t0)}
