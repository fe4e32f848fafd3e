"""Cyclic blocking: the configurations where Theorem 5 can fail, searched for on purpose (issue 12, item 5).

No goal is standalone iff every goal is within 2r of another optimal path; the blocking map then has a cycle
(docs/proofs.md, "Theorem 5").  This module generates 2- and 3-cycles directly:

* :func:`cycle_configuration` — l goals and l starts from a vector of parameters: a perturbed regular l-cycle
  (goals on a regular polygon, each start beyond the far side of the next two goals, as in the hexagram), scaled
  so that the least pairwise distance is exactly the separation (so every parameter vector is *valid*);
* :func:`free_slack` — the standalone slack of the min-sum assignment in free space, floats (it only steers):
  max over goals of (distance to the nearest other assigned segment) − 2r; < 0 means no goal is standalone;
* :func:`cycle_instances` — a hypothesis strategy of exact instances (rounded, validated exactly at the
  separation), optionally with a small triangular obstacle whose corner bends a path near its goal
  (clearance √5 validated exactly);
* :func:`optimise` — a numeric optimiser (scipy Nelder–Mead from seeded starts) of the free-space slack;
  a negative optimum is rounded to an exact instance and *checked exactly* (:mod:`amapf_verify.certify.theorem5`);
* :func:`slack_statistics` — the least slack found per separation and cycle length.

Floats only propose: every reported counterexample is re-decided exactly.
"""

from __future__ import annotations

import math
import random

import numpy as np

from ..model.constants import CLEARANCE, LEMMA2_SHARP_SEPARATION, RELAXED_SEPARATION, THEOREM5_FREE_SEPARATION

#: parameters per cycle agent: goal offset (2), start offset (2)
PARAMS_PER_AGENT = 4


def cycle_configuration(params, length: int, sep: float):
    """(starts, goals) as float arrays, least pairwise distance exactly ``sep`` (a rescaling of the template)."""
    p = np.asarray(params, dtype=float).reshape(length, PARAMS_PER_AGENT)
    R = 1.0
    ang = [2 * math.pi * k / length + math.pi / 2 for k in range(length)]
    goals = np.array([[R * math.cos(a), R * math.sin(a)] for a in ang]) + 0.35 * p[:, 0:2]
    if length == 2:  # two goals side by side, starts beyond them so that each path passes the other goal
        starts = np.array([[2.2 * R * math.cos(a + math.pi / 2), 2.2 * R * math.sin(a + math.pi / 2)]
                           for a in ang]) + 0.35 * p[:, 2:4]
    else:  # start k at the outer apex on the side opposite goal k (hexagram for length 3)
        starts = -2 * np.array([[R * math.cos(a), R * math.sin(a)] for a in ang]) + 0.35 * p[:, 2:4]
    pts = np.vstack([starts, goals])
    d = np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))
    d[np.diag_indices(len(pts))] = np.inf
    scale = sep / d.min()
    return starts * scale, goals * scale


def _seg_dist(p, a, b):
    d = b - a
    L = float(d @ d)
    t = 0.0 if L == 0 else min(1.0, max(0.0, float((p - a) @ d) / L))
    return float(np.hypot(*(a + t * d - p)))


def free_slack(starts, goals, radius: float = 1.0) -> float:
    """Standalone slack of the (float) min-sum assignment with segment geodesics."""
    from scipy.optimize import linear_sum_assignment

    C = np.hypot(*(starts[:, None, :] - goals[None, :, :]).transpose(2, 0, 1))
    rows, cols = linear_sum_assignment(C)
    m = len(goals)
    best = -math.inf
    for g in range(m):
        owner = int(rows[list(cols).index(g)])
        near = min(_seg_dist(goals[g], starts[b], goals[cols[b]]) for b in range(m) if b != owner)
        best = max(best, near - 2 * radius)
    return best


def exact_instance(starts, goals, sep_text: str, digits: int = 12, obstacles=()):
    """Round to ``digits`` decimals, scaled up by 10⁻⁹ first so the least distance stays ≥ sep; None if the
    exact validation at ``sep_text`` (and clearance √5) still fails."""
    from fractions import Fraction

    from ..model import load_instance
    from ..model.validation import validate

    den = 10**digits
    k = 1 + 1e-9

    def q(v):
        return str(Fraction(round(v * k * den), den))

    data = {"radius": 1, "obstacles": [[[q(x / k), q(y / k)] for x, y in poly] for poly in obstacles],
            "starts": [[q(x), q(y)] for x, y in starts], "goals": [[q(x), q(y)] for x, y in goals]}
    inst = load_instance(data)
    if not validate(inst, separation=sep_text, clearance=CLEARANCE, kernel="exact").valid:
        return None
    return data


def optimise(length: int, sep: float, seed: int = 0, starts_n: int = 8, maxiter: int = 600):
    """Least free-space slack over l-cycle configurations at separation ``sep``: (slack, params)."""
    from scipy.optimize import minimize

    rnd = random.Random(seed)
    n = length * PARAMS_PER_AGENT
    best = (math.inf, None)
    for k in range(starts_n):
        x0 = np.zeros(n) if k == 0 else np.array([rnd.uniform(-1, 1) for _ in range(n)])

        def f(x):
            s, g = cycle_configuration(x, length, sep)
            return free_slack(s, g)

        r = minimize(f, x0, method="Nelder-Mead", options={"maxiter": maxiter, "xatol": 1e-10, "fatol": 1e-12})
        if r.fun < best[0]:
            best = (float(r.fun), r.x)
    return best


def slack_statistics(seps, lengths=(2, 3), seed: int = 0, starts_n: int = 6, check: bool = True) -> list:
    """Per separation (exact text) and cycle length: least slack found, and — when negative — whether the rounded
    instance was *exactly* verified as a counterexample (valid at the separation, no standalone goal)."""
    from ..certify.theorem5 import check_free_space
    from ..model import load_instance
    from ..model.validation import parse_bound

    rows = []
    for sep_text in seps:
        sep_f = _float_of(parse_bound(sep_text, "separation")[0])
        row = {"separation": sep_text, "separation_float": sep_f}
        for length in lengths:
            slack, x = optimise(length, sep_f, seed, starts_n)
            ent = {"least_slack": slack}
            if check and slack < 0:
                s, g = cycle_configuration(x, length, sep_f)
                data = exact_instance(s, g, sep_text)
                ent["exact_counterexample"] = bool(
                    data is not None and check_free_space(load_instance(data))["verdict"] == "no-standalone-goal")
                if ent["exact_counterexample"]:
                    ent["instance"] = data
            row[f"cycle{length}"] = ent
        rows.append(row)
    return rows


def _float_of(text: str) -> float:
    """The float value of an exact bound text (the symbolic kernel parses it)."""
    from ..numbers import get_kernel

    S = get_kernel("symbolic")
    return S.to_float(S.num(text))


# ----- hypothesis strategies --------------------------------------------------------------------------------------
def cycle_instances(separation_sq, length: int = 3, corner: bool = False):
    """Exact instances: a perturbed l-cycle valid at separation √separation_sq (validated exactly), with
    ``corner`` a small triangle whose corner sits next to one path near its goal (clearance √5, validated)."""
    from hypothesis import assume
    from hypothesis import strategies as st

    from ..model import load_instance

    sep_text = f"sqrt({separation_sq})"
    sep_f = math.sqrt(float(separation_sq))
    n = length * PARAMS_PER_AGENT
    unit = st.floats(-1, 1, allow_nan=False, allow_infinity=False)

    @st.composite
    def draw(draw_):
        params = draw_(st.lists(unit, min_size=n, max_size=n))
        s, g = cycle_configuration(params, length, sep_f)
        obstacles = []
        if corner:
            k = draw_(st.integers(0, length - 1))
            side = draw_(st.sampled_from((-1.0, 1.0)))
            along = draw_(st.floats(0.15, 0.85))
            off = draw_(st.floats(2.24, 3.2))  # distance of the corner from the segment, ≥ √5 from its ends
            a, b = s[k], g[(k + 1) % length]
            d = (b - a) / np.hypot(*(b - a))
            nrm = np.array([-d[1], d[0]]) * side
            c = a + along * (b - a) + off * nrm
            obstacles = [[tuple(c), tuple(c + 0.6 * nrm + 0.4 * d), tuple(c + 0.6 * nrm - 0.4 * d)]]
        data = exact_instance(s, g, sep_text, obstacles=obstacles)
        assume(data is not None)
        data["name"] = f"{length}-cycle" + (" with a corner" if corner else "")
        return load_instance(data)

    return draw()


def cycle_arms(separation_sq) -> list:
    """The theorem5 target's cycle arms: 3- and 2-cycles in free space, and 3-cycles bent by an obstacle corner."""
    return [cycle_instances(separation_sq, 3), cycle_instances(separation_sq, 2),
            cycle_instances(separation_sq, 3, corner=True)]


if __name__ == "__main__":  # python -m amapf_verify.search.cycles SEP ... : slack statistics as JSON
    import json
    import sys

    print(json.dumps(slack_statistics(sys.argv[1:] or ["2.2", "2.3", THEOREM5_FREE_SEPARATION, "2.4", LEMMA2_SHARP_SEPARATION,
                                                      RELAXED_SEPARATION]),
                     indent=1))
