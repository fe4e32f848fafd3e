"""The last-exit algorithm's lemma chain (proofs/last_exit.py) and Lemma 5's per-run check (proofs/per_run.py).

By hand (docs/proofs.md, "The last-exit algorithm"): Lemma 5 holds iff sep ≥ √2·dist; Lemma 2 (ab = ac = dist = 2)
iff sep ≥ 2√2; Lemma 1 with radius 2, reach 2 iff clearance ≥ 2√2 — so the chain is certified at 2√2 and refuted
just below, each refutation an exact counterexample of the original statement.
"""

import sympy as sp

from proofs.last_exit import SIGMA_LAST_EXIT, prove_last_exit
from proofs.lemmas import LEMMAS
from proofs.per_run import check_trace


def test_the_chain_is_certified_at_2_sqrt_2():
    r = prove_last_exit(SIGMA_LAST_EXIT, engines=("bnb",), timeout=10)
    assert r["status"] == "certified", [(p["lemma"], p["status"]) for p in r["chain"]]
    assert {p["lemma"] for p in r["chain"]} == {"lemma1", "lemma2", "lemma5", "theorem5"}


def test_the_chain_is_refuted_just_below_with_exact_counterexamples():
    sep = sp.Rational(282, 100)
    r = prove_last_exit(sep, engines=("bnb", "z3"), timeout=10, theorem5=False)
    assert r["status"] == "refuted"
    failed = {p["lemma"] for p in r["chain"] if p["status"] == "refuted"}
    assert "lemma5" in failed and "lemma2" in failed
    for lem_name, P in ((p["lemma"], p) for p in r["chain"] if p["status"] == "refuted"):
        lem = LEMMAS[lem_name]
        params = {k: sp.sympify(v) for k, v in P["params"].items()}
        assert lem.check_counterexample(params, P["counterexample"])[0]


def test_lemma5_tight_point_is_not_a_counterexample_but_a_shifted_one_is():
    lem = LEMMAS["lemma5"]
    P = lem.defaults()
    tight = {"A": ("0", "0"), "E": ("2", "0"), "P": ("2", "0"), "C": ("2", "2")}
    assert lem.check_counterexample(P, tight)[0] is False  # |EC| = 2 exactly: the conclusion holds
    low = {"sep": sp.Rational(5, 2), "dist": sp.Integer(2)}
    assert lem.check_counterexample(low, {"A": ("0", "0"), "E": ("2", "0"), "P": ("3/2", "0"), "C": ("3/2", "2")})[0]


def _trace(C, standing=((8, 8),)):
    """One last-exit "6b" move: τ = (0,0), γ_j = [(5,0), τ], entry E = (2,0), the blocker at C exits at P."""
    return {"format": "amapf-verify-trace/1", "algorithm": "last-exit", "kernel": "exact", "radius": 1,
            "paths": [{"start": [5, 0], "pieces": [{"line": [0, 0]}]}],
            "iterations": [{"index": 0, "branch": "6b", "blocker": 1, "junction": ["3/2", 0], "standalone_agent": 0,
                            "standalone_goal": 0, "assignment": [{"agent": 0, "goal": 0, "path": 0}],
                            "filled_goals": [], "move": {"agent": 1, "goal": 0, "path": 0},
                            "lemma2": {"A": ["3/2", 0], "B": list(C)}, "lemma3": None, "lemma4": None,
                            "lemma5": {"A": [0, 0], "E": [2, 0], "P": ["3/2", 0], "C": list(C)},
                            "standing": [list(p) for p in standing]}]}


def _instance(C):
    return {"radius": 1, "obstacles": [], "starts": [[5, 0], list(C), [8, 8]], "goals": [[0, 0], [-9, 9]]}


def test_lemma5_is_checked_on_a_last_exit_trace():
    C = ("3/2", "-2")  # |CP| = 2, |AC|² = 25/4 < 8: the hypothesis |AC| ≥ 2√2 r fails (and |EC|² = 17/4 > 4)
    rep = check_trace(_trace(C), _instance(C))
    assert rep["checked"]["lemma5"] == 1
    assert any("lemma5 hypothesis |AC| >= 2sqrt(2)r fails" in v for v in rep["violations"])
    assert rep["lemma_failures"] == []  # a failed hypothesis is no refutation
    C2 = ("7/2", "0")  # |CP| = 2, |AC| = 7/2 ≥ 2√2, |EC| = 3/2 ≤ 2: holds
    rep2 = check_trace(_trace(C2), _instance(C2))
    assert rep2["checked"]["lemma5"] == 1 and not any("lemma5" in v for v in rep2["violations"])
    assert rep2["lemma_failures"] == []


def test_the_relaxed_6b_move_collides_at_2_sqrt_2_even_with_the_last_exit_knowledge():
    from fractions import Fraction

    from proofs.last_exit import _check_relaxed_6b, relaxed_6b_counterexample

    r = relaxed_6b_counterexample(8)
    assert r is not None and r["check"]["collides"]
    pts = {k: (Fraction(x), Fraction(y)) for k, (x, y) in r["points"].items()}
    chk = _check_relaxed_6b(pts, Fraction(8))  # re-decided exactly from the returned text
    assert all(chk["hypotheses"].values()) and Fraction(chk["min_dist_squared_to_move"]) < 4
    far = dict(pts, D=(Fraction(40), Fraction(40)))
    assert not _check_relaxed_6b(far, Fraction(8))["collides"]
