"""The last-exit algorithm (planner ``--algorithm last-exit``) as a chain of certified lemmas, at separation σ.

The last-exit rule: in step 6 the blocker i **always** joins γ_j at the last exit point P = γ_j(t) (where γ_j
leaves the open 2r-disc of s_i for the last time, the latest such exit over all remaining starts including s_j),
also when |P − τ| < 2r — where the relaxed algorithm's step 6(b) joins at the point B of γ_j at distance 2r from
τ instead.  Radius 1; docs/proofs.md, "The last-exit algorithm", gives the argument.  Its lemmas:

* **step 5** (j moves along γ_j, s_j's disc is left last): the points of γ_j within 2 of s_j are its first straight
  piece (Lemma 1 with v = s_j), so a standing D near it is Lemma 2 again with B = s_j, A = s_j's exit point;
* **safety of the move** [s_i, P] + γ_j after P: every standing agent D has |DP| ≥ 2 (P is the last exit over
  all starts; filled goals: P ∈ F) and |D s_i| ≥ σ, |P s_i| = 2, so dist(D, [s_i, P]) ≥ 2 is **Lemma 2** with
  sep = σ (true iff σ ≥ 2√2); γ_j after P keeps ≥ 2 from every standing start by the choice of P and from every
  filled goal because it lies in F; obstacles and filled-goal discs: **Lemma 1** (√5, 2, 1) and (σ, 2, 2).
* **the cost detour** (Theorem 6′, cost ≤ OPT + 4m): when |Pτ| < 2, agent j's path to the blocker's old goal
  runs s_j → E (the entry point of γ_j into B(τ, 2), Lemma 3) → s_i → τ_i; [E, s_i] lies in the next F by
  **Lemma 5** (|E s_i| ≤ 2, true iff σ ≥ 2√2) and Lemma 1 (σ, 2, 2) / (√5, 2, 1).  When |Pτ| ≥ 2 the detour is
  s_j → P → s_i → τ_i, [P, s_i] by Lemma 1.
* **Theorem 5** (a standalone goal exists at every iteration) is the separate chain of proofs/theorem5.py,
  certified with obstacles for σ ≥ 2√2.
"""

from __future__ import annotations

import time

import sympy as sp

from .lemmas import LEMMA1, LEMMA2, LEMMA5, value_text

#: the separation the last-exit algorithm is certified at (units of r); every lemma of its chain is sharp there
SIGMA_LAST_EXIT = 2 * sp.sqrt(2)


def chain(sep) -> list:
    """(role, lemma, params) of every lemma the last-exit algorithm's step 6 and cost bound use at ``sep``."""
    two, one, five = sp.Integer(2), sp.Integer(1), sp.sqrt(5)
    return [
        ("move [s_i, P] clear of standing agents (|DP| >= 2r, |D s_i| >= sep)", LEMMA2,
         {"sep": sep, "ab": two, "ac": two, "dist": two}),
        ("move [s_i, P] and detour [E, s_i] clear of polygons", LEMMA1, {"clearance": five, "reach": two, "radius": one}),
        ("move [s_i, P] and detour [E, s_i] clear of filled goals (radius 2r)", LEMMA1,
         {"clearance": sep, "reach": two, "radius": two}),
        ("detour from the entry point E is at most 2r (junction inside B(tau, 2r))", LEMMA5, {"sep": sep, "dist": two}),
    ]


def prove_last_exit(sep, engines=("bnb", "z3", "cvc5"), timeout: float = 30.0, pool=None, search: bool = True,
                    known: "dict | None" = None, bnb_time: float = 5.0, theorem5: bool = True) -> dict:
    """The chain at ``sep`` (with Theorem 5's chain unless ``theorem5=False``): certified iff every lemma is, refuted iff one is (its exact counterexample is the
    configuration where the rule's argument — not necessarily a plan — fails), unknown otherwise.  ``known`` maps
    (lemma name, params text) to results already computed in this run."""
    from .engine import prove

    t0 = time.perf_counter()
    sep = sp.sympify(sep)
    parts, raw = [], []
    for role, lem, P in chain(sep):
        key = (lem.name, tuple(sorted((k, value_text(sp.sympify(v))) for k, v in P.items())))
        r = (known or {}).get(key) or prove(lem, P, engines=engines, timeout=timeout, pool=pool, search=search,
                                             bnb_time=bnb_time)
        raw.append((lem, P, r))
        parts.append({"role": role, "lemma": lem.name, "params": r["params"], "status": r["status"],
                      "method": r["method"], "seconds": r["seconds"], "counterexample": r["counterexample"],
                      "cases": [{"case": c["case"], "proved_by": c["proved_by"]} for c in r["cases"]]})
    if theorem5:  # a standalone goal at every iteration: Theorem 5's chain at the same separation
        from .theorem5 import prove_theorem5

        t5 = prove_theorem5(sep, engines=engines, timeout=timeout, pool=pool, search=search, known=known,
                            bnb_time=bnb_time)
        raw.extend(t5.pop("_raw"))
        parts.append({"role": "a standalone goal exists at every iteration (Theorem 5, with obstacles)",
                      "lemma": "theorem5", "params": t5["params"], "status": t5["status"], "method": t5["method"],
                      "seconds": t5["seconds"], "counterexample": None,
                      "cases": [{"case": c["case"], "proved_by": c["proved_by"]} for c in t5["cases"]]})
    sts = [p["status"] for p in parts]
    status = "certified" if all(s == "certified" for s in sts) else "refuted" if "refuted" in sts else "unknown"
    counterexample = next(({"lemma": p["lemma"], "params": p["params"], "points": p["counterexample"]}
                           for p in parts if p["status"] == "refuted"), None)
    method = {"certified": "lemma chain " + "+".join(sorted({p["lemma"] for p in parts})),
              "refuted": f"lemma {counterexample['lemma']} refuted (exact counterexample)" if counterexample else "",
              "unknown": "a lemma of the chain is unknown"}[status]
    return {"lemma": "last-exit", "status": status, "method": method, "params": {"sep": value_text(sep)},
            "seconds": round(time.perf_counter() - t0, 3), "counterexample": counterexample, "chain": parts,
            "_raw": raw,
            "cases": [{"case": f"{p['lemma']} ({', '.join(f'{k}={v}' for k, v in p['params'].items())})",
                       "proved_by": sorted({e for c in p["cases"] for e in c["proved_by"]})
                       if p["status"] == "certified" else []} for p in parts]}


__all__ = ["SIGMA_LAST_EXIT", "chain", "prove_last_exit"]


# ================================================================================================================
# the obstruction for the relaxed rule: step 6(b)'s meeting point B (|Bτ| = 2r) even with the last-exit knowledge
# ================================================================================================================
def relaxed_6b_counterexample(sep_sq, seed: int = 0):
    """An exact configuration where the relaxed step 6(b) move C → B → τ passes within 2r of a standing agent D
    although every hypothesis the last-exit rule may use holds: τ = A = (0,0), γ_j's last piece along the x-axis
    with B = (2,0), C's last exit P = (p,0), 0 < p < 2, |CP| = 2; |AC|², |CD|², |AD|² ≥ sep_sq and
    dist(D, [P, A]) ≥ 2 (D's disc is left before P).  Floats (scipy) only propose; the returned points are
    rationals (C on the circle around P by the rational parametrisation) and ``check`` is decided exactly with
    Fractions.  None if the proposal does not survive the exact check."""
    from fractions import Fraction as Q

    import numpy as np
    from scipy.optimize import differential_evolution

    s2 = Q(sep_sq)
    s = float(s2) ** 0.5 + 1e-4  # the float search keeps 10⁻⁴ inside every hypothesis, so rounding keeps them

    def segd(P, X, Y):
        d = Y - X
        t = np.clip((P - X) @ d / (d @ d), 0, 1)
        return float(np.linalg.norm(X + t * d - P))

    def viol(z):
        p, th, dx, dy = z
        A, B, P = np.zeros(2), np.array([2.0, 0]), np.array([p, 0.0])
        C, D = P + 2 * np.array([np.cos(th), np.sin(th)]), np.array([dx, dy])
        pen = (min(0, np.linalg.norm(C) - s) + min(0, np.linalg.norm(D - C) - s) + min(0, np.linalg.norm(D) - s)
               + min(0, segd(D, P, A) - 2 - 1e-4) + min(0, 2 - 1e-4 - p) + min(0, p - 1e-4))
        return 2 - min(segd(D, C, B), segd(D, B, A)) + 100 * pen

    r = differential_evolution(lambda z: -viol(z), [(0.01, 1.99), (-1.5, 1.5), (-5, 7), (-6, 6)], seed=seed,
                               tol=1e-12, maxiter=2000)
    p, th, dx, dy = r.x
    P = (Q(p).limit_denominator(10**6), Q(0))
    tq = Q(float(np.tan(th / 2))).limit_denominator(10**6)
    cs, sn = (1 - tq * tq) / (1 + tq * tq), 2 * tq / (1 + tq * tq)  # a rational point of the unit circle
    C = (P[0] + 2 * cs, P[1] + 2 * sn)
    D = (Q(dx).limit_denominator(10**6), Q(dy).limit_denominator(10**6))
    out = {"A": (Q(0), Q(0)), "B": (Q(2), Q(0)), "P": P, "C": C, "D": D}
    chk = _check_relaxed_6b(out, s2)
    if not chk["collides"]:
        return None
    return {"points": {k: (str(x), str(y)) for k, (x, y) in out.items()}, "check": chk, "sep_squared": str(s2)}


def _check_relaxed_6b(pts, s2) -> dict:
    """Exact (Fractions) check of a relaxed-6(b) obstruction configuration (see relaxed_6b_counterexample)."""
    def d2(p, q):
        return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2

    def seg2(P, X, Y):
        d = (Y[0] - X[0], Y[1] - X[1])
        L = d[0] ** 2 + d[1] ** 2
        t = ((P[0] - X[0]) * d[0] + (P[1] - X[1]) * d[1]) / L
        t = min(max(t, 0), 1)
        return d2(P, (X[0] + t * d[0], X[1] + t * d[1]))

    A, B, P, C, D = (pts[k] for k in "ABPCD")
    hyp = {"|CP| = 2": d2(C, P) == 4, "0 < p < 2": 0 < P[0] < 2 and P[1] == 0,
           "|AC|^2 >= sep^2": d2(A, C) >= s2, "|CD|^2 >= sep^2": d2(C, D) >= s2, "|AD|^2 >= sep^2": d2(A, D) >= s2,
           "dist(D, [P, A]) >= 2": seg2(D, P, A) >= 4,
           "P is C's last exit towards A": (C[0] - P[0]) * (A[0] - P[0]) + (C[1] - P[1]) * (A[1] - P[1]) <= 0}
    near = min(seg2(D, C, B), seg2(D, B, A))
    return {"hypotheses": hyp, "min_dist_squared_to_move": str(near),
            "collides": all(hyp.values()) and near < 4}
