"""The last-exit algorithm (planner ``--algorithm last-exit``) as a chain of certified lemmas, at separation σ.

The last-exit rule: in step 6 the blocker i **always** joins γ_j at the last exit point P = γ_j(t) (where γ_j
leaves the open 2r-disc of s_i for the last time, the latest such exit over all remaining starts including s_j),
also when |P − τ| < 2r — where the relaxed algorithm's step 6(b) joins at the point B of γ_j at distance 2r from
τ instead.  Radius 1; docs/proofs.md, "The last-exit algorithm", gives the argument.  Its lemmas:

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
                    known: "dict | None" = None, bnb_time: float = 5.0) -> dict:
    """The chain at ``sep``: certified iff every lemma is, refuted iff one is (its exact counterexample is the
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
