"""Sharpness for every σ below a sharp constant c: a counterexample family parametrised by σ ∈ (lo, c), proven.

"Certified at c, refuted at one rational just below c" (``prove --sharp``, the report's two-sided check) only
*brackets* the sharp value.  Here each sharp constant gets an explicit family of configurations whose coordinates are
polynomials in σ (and √3), with explicit witnesses for the existential parts of the negated conclusion (the point of
the segment that is too close).  "Every member is a counterexample" is then a finite list of conditions p(σ) ≥ 0 or
p(σ) > 0, each to hold on the whole interval.  It is proved twice, independently:

* **sympy**: ``solve_univariate_inequality`` (exact real-root isolation) gives the set where a condition holds; the
  interval must be a subset of it;
* **SMT**: the negation ∃σ ∈ (lo, c): ¬(all conditions) as one QF_NRA formula (:func:`formula`), which z3 and cvc5
  must find unsat — exported as ``sharp-<name>.smt2`` and replayed like the lemmas' files.

Families (radius 1, the paper's other parameters):
* ``lemma1`` (c = √5; reach 2, radius 1): v = (2 − e/4, h), x = (−e/4, h), h = 1 − e²/64, e = 5 − c², the
  segment passing just under o; for every clearance in (0, √5).
* ``lemma2`` (c = 2√2; ab = ac = dist = 2): A = (0,0), B = (2,0), C = (x, 2 − x²/4) with x = (8 − σ²)/8 — C just
  above the end A, the foot of C inside [A,B] at height < 2; for every σ ∈ (0, 2√2).
* ``lemma4`` (c = 2√3; ab = bc = dist = 2): the cap corners pulled in: C = (3, y), D = (3, −y), y = (σ + 2√3)/4
  < √3, so |BD| < 2; for every σ ∈ (0, 2√3).
* ``t5_key`` (c = 4/√3; block = 2): s = (0,0), t = (σ,0), t′ = (σ/2, σ√3/2), an equilateral triangle of side σ
  whose height σ√3/2 < 2; for every σ ∈ (0, 4/√3).
* ``theorem5`` (c = 4/√3, free space): the hexagram of side σ (goals an equilateral triangle, each start the outer
  apex on one side): every start and goal ≥ σ apart, the two cyclic assignments are the optimal ones (cost 3σ,
  every other assignment strictly dearer) and in both every goal lies at height σ√3/2 < 2 over the side another
  agent walks; for every σ ∈ [2, 4/√3) (below 2 the discs of radius 1 would overlap: no instance).

To add a family: a builder returning a :class:`Family` and one :func:`register` call.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass

import sympy as sp

from .lemmas import value_text

SIGMA = sp.Symbol("sigma", real=True)
R3 = sp.sqrt(3)


@dataclass(frozen=True)
class Condition:
    expr: object  # sympy expression in SIGMA
    strict: bool  # expr > 0 (else >= 0)
    label: str

    @property
    def op(self):
        return sp.StrictGreaterThan if self.strict else sp.GreaterThan


@dataclass(frozen=True)
class Family:
    name: str  # the lemma (or "theorem5") whose sharp constant it settles
    param: str
    constant: object  # c, exact
    lo: object  # the family works for σ in (lo, c) (lo_closed: [lo, c))
    lo_closed: bool
    words: str
    points: dict  # name -> (x(σ), y(σ)) or a description of the instance
    conditions: tuple


FAMILIES: dict = {}


def register(builder):
    FAMILIES[builder.__name__.lstrip("_")] = builder
    return builder


def _d2(p, q):
    return sp.expand((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2)


def _on(X, Y, t):
    return (X[0] + t * (Y[0] - X[0]), X[1] + t * (Y[1] - X[1]))


def _ge(a, b, label):
    return Condition(sp.expand(a - b), False, label)


def _gt(a, b, label):
    return Condition(sp.expand(a - b), True, label)


@register
def lemma1():
    c = SIGMA
    e = 5 - c**2  # > 0 below √5
    b, h = e / 4, 1 - e**2 / 64
    a = 2 - b
    o, v, x = (0, 0), (a, h), (-b, h)
    t = a / 2  # v + t(x − v) = (0, h), the foot of o
    conds = (_ge(_d2(v, o), c**2, "|v - o| >= clearance"), _ge(_d2(x, o), 1, "|x - o| >= radius = 1"),
             _ge(4, _d2(v, x), "|v - x| <= reach = 2"), _ge(t, 0, "witness t >= 0"), _ge(1, t, "witness t <= 1"),
             _gt(1, _d2(o, _on(v, x, t)), "|o - (v + t(x-v))| < radius = 1"))
    return Family("lemma1", "clearance", sp.sqrt(5), sp.Integer(0), False,
                  "[v,x] passing just under o: v = (2 - e/4, h), x = (-e/4, h), h = 1 - e^2/64, e = 5 - clearance^2",
                  {"o": o, "v": v, "x": x}, conds)


@register
def lemma2():
    s = SIGMA
    x = (8 - s**2) / 8
    A, B, C = (0, 0), (2, 0), (x, 2 - x**2 / 4)
    t = x / 2  # the foot of C on [A, B]
    conds = (_ge(_d2(A, C), 4, "|AC| >= ac = 2"), _ge(_d2(B, C), s**2, "|BC| >= sep"),
             _ge(t, 0, "witness t >= 0"), _ge(1, t, "witness t <= 1"),
             _gt(4, _d2(C, _on(A, B, t)), "|C - (A + t(B-A))| < dist = 2"))
    return Family("lemma2", "sep", 2 * sp.sqrt(2), sp.Integer(0), False,
                  "C just above the end A: A = (0,0), B = (2,0), C = (x, 2 - x^2/4), x = (8 - sep^2)/8",
                  {"A": A, "B": B, "C": C}, conds)


@register
def lemma4():
    s = SIGMA
    y = (s + 2 * R3) / 4
    A, B, C, D = (0, 0), (2, 0), (3, y), (3, -y)
    conds = (_ge(4, _d2(B, C), "|BC| <= bc = 2"), _ge(_d2(A, C), s**2, "|AC| >= sep"),
             _ge(_d2(A, D), s**2, "|AD| >= sep"), _ge(_d2(C, D), s**2, "|CD| >= sep"),
             _gt(4, _d2(D, B), "|D - B| < dist = 2 (witness t = 1 on [A,B])"))
    return Family("lemma4", "sep", 2 * R3, sp.Integer(0), False,
                  "the cap corners pulled in: A = (0,0), B = (2,0), C = (3, y), D = (3, -y), y = (sep + 2*sqrt(3))/4",
                  {"A": A, "B": B, "C": C, "D": D}, conds)


@register
def t5_key():
    s = SIGMA
    S, T, TP = (0, 0), (s, 0), (s / 2, s * R3 / 2)
    u = sp.Rational(1, 2)
    conds = (_ge(_d2(S, T), s**2, "|st| >= sep"), _ge(_d2(T, TP), s**2, "|tt'| >= sep"),
             _gt(4, _d2(TP, _on(S, T, u)), "|t' - (s + u(t-s))| < block = 2 at u = 1/2"),
             _ge(_d2(S, TP), _d2(S, T), "|st'| >= |st| (the conclusion fails)"))
    return Family("t5_key", "sep", 4 * R3 / 3, sp.Integer(0), False,
                  "equilateral s, t, t': s = (0,0), t = (sep,0), t' = (sep/2, sep*sqrt(3)/2)",
                  {"s": S, "t": T, "tp": TP}, conds)


def hexagram_points(s):
    """Goals t_k and starts s_k of the hexagram of side s (exact, in Q(√3)·s)."""
    goals = [(0, s / R3), (-s / 2, -s / (2 * R3)), (s / 2, -s / (2 * R3))]
    starts = [(0, -2 * s / R3), (s, s / R3), (-s, s / R3)]
    return starts, goals


@register
def theorem5():
    s = SIGMA
    starts, goals = hexagram_points(s)
    pts = [("s0", starts[0]), ("s1", starts[1]), ("s2", starts[2]), ("t0", goals[0]), ("t1", goals[1]),
           ("t2", goals[2])]
    conds = [_ge(s, 2, "sep >= 2 = 2r (the discs of the starts and of the goals do not overlap)")]
    for (na, a), (nb, b) in itertools.combinations(pts, 2):
        conds.append(_ge(_d2(a, b), s**2, f"|{na}{nb}| >= sep"))
    length = {(i, j): sp.sqrt(_d2(starts[i], goals[j])) for i in range(3) for j in range(3)}  # σ or √3σ (σ > 0)
    perms = list(itertools.permutations(range(3)))
    cost = {p: sum(length[(i, p[i])] for i in range(3)) for p in perms}
    cyclic = [(1, 2, 0), (2, 0, 1)]
    for c in cyclic:
        for p in perms:
            if p in cyclic:
                conds.append(_ge(cost[p], cost[c], f"cost{p} >= cost{c} (both cyclic ones optimal)"))
            else:
                conds.append(_gt(cost[p], cost[c], f"cost{p} > cost{c}"))
        for k in range(3):  # goal k is blocked: the agent b != k whose path passes the side opposite ... at u = 1/2
            blockers = [b for b in range(3) if b != c.index(k) and
                        bool(sp.simplify(_d2(goals[k], _on(starts[b], goals[c[b]], sp.Rational(1, 2)))
                                         - 3 * s**2 / 4) == 0)]
            b = blockers[0]
            conds.append(_gt(4, _d2(goals[k], _on(starts[b], goals[c[b]], sp.Rational(1, 2))),
                             f"assignment {c}: goal t{k} within 2 of the path of agent {b} (its midpoint)"))
    return Family("theorem5", "sep", 4 * R3 / 3, sp.Integer(2), True,
                  "the hexagram of side sep: goals an equilateral triangle of side sep, start s_k the outer apex on "
                  "the side opposite t_k; both cyclic assignments optimal, no goal standalone in either",
                  dict(pts), tuple(conds))


def _interval(f: Family):
    return sp.Interval(f.lo, f.constant, left_open=not f.lo_closed, right_open=True)


def prove_sympy(f: Family) -> dict:
    """Each condition's solution set (exact) contains the interval."""
    t0 = time.perf_counter()
    iv = _interval(f)
    failed = []
    for c in f.conditions:
        expr = sp.simplify(c.expr.subs(SIGMA, sp.Symbol("sigma", positive=True))).subs(
            sp.Symbol("sigma", positive=True), SIGMA)
        if expr.is_number:
            ok = bool(expr > 0) if c.strict else bool(expr >= 0)
        else:
            sol = sp.solve_univariate_inequality(c.op(expr, 0), SIGMA, relational=False,
                                                 domain=sp.Interval(0, sp.oo, left_open=True))
            ok = iv.is_subset(sol)
        if not ok:
            failed.append(c.label)
    return {"engine": "sympy", "status": "proven" if not failed else "failed", "failed": failed,
            "seconds": round(time.perf_counter() - t0, 3)}


def formula(f: Family):
    """∃σ in the interval where some condition fails, with every square root σ√k of the costs a variable ℓ (ℓ ≥ 0,
    ℓ² = its radicand): unsat iff every member of the family is a counterexample."""
    lo_rel = (SIGMA >= f.lo) if f.lo_closed else (SIGMA > f.lo)
    rads, subs = [], {}
    for c in f.conditions:
        for r in sorted(c.expr.atoms(sp.Pow, sp.Abs), key=sp.default_sort_key):
            if isinstance(r, sp.Abs) and r not in subs:  # |σ| (sympy's √(σ²)): a variable a ≥ 0 with a² = σ²
                subs[r] = sp.Symbol(f"abs{len(subs)}", real=True)
                rads.append((subs[r], r.args[0] ** 2))
            elif isinstance(r, sp.Pow) and r.exp == sp.Rational(1, 2) and not r.base.is_number and r not in subs:
                subs[r] = sp.Symbol(f"len{len(subs)}", real=True)
                rads.append((subs[r], r.base))
    fails = [sp.Not(c.op(sp.expand(c.expr.xreplace(subs)), 0, evaluate=False)) for c in f.conditions]
    defs = [sp.And(v >= 0, sp.Eq(v**2, b)) for v, b in rads]
    return sp.And(lo_rel, SIGMA < f.constant, *defs, sp.Or(*fails)), ("sigma",) + tuple(v.name for v, _ in rads)


def smt2_text(f: Family) -> str:
    from . import smtlib

    body, variables = formula(f)
    body, pins = smtlib.pin_constants(body)
    iv = ("[" if f.lo_closed else "(") + f"{value_text(f.lo)}, {value_text(f.constant)})"
    head = [f"amapf-verify sharpness family {f.name}",
            f"claim: sharp-{f.name}: {f.param} = {value_text(f.constant)} is sharp: a counterexample for every "
            f"{f.param} in {iv}",
            "proof: symbolic family (proofs/families.py; the family and its witnesses are ours, the solver checks them)",
            f"family: {f.words}",
            "This file is the NEGATION: a model is a sep in the interval where the family member is no "
            "counterexample.",
            "conditions (each must hold on the whole interval):"]
    head += [f"  {c.label}" for c in f.conditions]
    head += ["replay-with: cvc5 z3", "", "expected: unsat", "solvers:",
             "  z3: z3 -smt2 FILE", "  cvc5: cvc5 --nl-cov FILE (or python3 cvc5_smtlib.py --nl-cov FILE)"]
    lines = [smtlib.comment("\n".join(head)), "(set-logic QF_NRA)"]
    lines += [f"(declare-const {v} Real)" for v in variables]
    for name, value, mp, lo, hi in pins:
        lines += [f"; {name} = {value}", f"(declare-const {name} Real)", f"(assert {mp})", f"(assert {lo})",
                  f"(assert {hi})"]
    lines += [f"(assert {smtlib.formula(body)})", "(check-sat)", "(exit)"]
    return "\n".join(lines) + "\n"


def prove_family(name: str, solvers=("z3", "cvc5"), timeout: float = 30.0) -> dict:
    """The family's two proofs: sympy, and the SMT negation through the solver executables."""
    import tempfile
    from pathlib import Path

    from .replay import SolverMissing, run_file, solver_command

    f = FAMILIES[name]()
    sym = prove_sympy(f)
    smt = {}
    with tempfile.TemporaryDirectory(prefix="amapf-family-") as tmp:
        path = Path(tmp) / f"sharp-{name}.smt2"
        path.write_text(smt2_text(f))
        for s in solvers:
            try:
                r = run_file(path, s, timeout, solver_command(s)[0])
            except SolverMissing as exc:
                r = {"answer": "unknown", "reason": str(exc)}
            smt[s] = {k: r[k] for k in ("answer", "seconds", "reason") if k in r}
    proven_by = (["sympy"] if sym["status"] == "proven" else []) + [s for s, a in smt.items() if a["answer"] == "unsat"]
    contradicted = sym["status"] == "failed" or any(a["answer"] == "sat" for a in smt.values())
    iv = ("[" if f.lo_closed else "(") + f"{value_text(f.lo)}, {value_text(f.constant)})"
    status = "proven" if proven_by and not contradicted else "failed" if contradicted else "unknown"
    return {"family": name, "param": f.param, "constant": value_text(f.constant), "interval": iv,
            "status": status, "words": f.words, "proven_by": proven_by, "sympy": sym, "smt": smt,
            "text": (f"sharp: proven for all {f.param} in {iv} (a counterexample family; "
                     f"{', '.join(proven_by)})" if status == "proven" else f"sharp family: {status}")}


def export(folder, names=None) -> list:
    """``sharp-<name>.smt2`` for every family (or those named) into ``folder``."""
    from amapf_verify.outputs import make_output_dir, write_atomic

    out = make_output_dir(folder)
    written = []
    for name in (FAMILIES if names is None else names):
        write_atomic(out / f"sharp-{name}.smt2", smt2_text(FAMILIES[name]()))
        written.append(f"sharp-{name}.smt2")
    return written
