"""Engine (a): exact branch-and-bound over boxes, with exact rational interval arithmetic.

Hand-written because no maintained Python library does *exact* (rational) interval branch-and-bound that also
emits a re-checkable proof tree; the search is ~60 lines and every step it takes is re-verified by the small
checker in :mod:`proofs.certificate`.

A box closes when
  * one constraint is certainly violated on it (``hi < 0`` for ``g ≥ 0``, ``hi ≤ 0`` for ``h > 0``), or
  * a certificate Φ = Σ λᵢ gᵢ (λ ≥ 0, λ > 0 on a strict constraint; so Φ > 0 at every point of the case) has
    ``hi ≤ 0`` on it — the exact local argument at tight points, where single constraints only touch.
Before bisecting, a certificate that is a concave quadratic with maximum ≤ 0 (computed exactly by sympy) closes
the whole case at once (engine (c), symbolic).
The proof tree is recorded in DFS order: ``"s<k>"`` split variable k at the box midpoint, ``"c<i>"`` closed by
constraint i, ``"k<j>"`` closed by certificate j.
"""

from __future__ import annotations

import time

import sympy as sp
from gmpy2 import mpq

from .rational_interval import compile_expr, to_mpq


def certificate_expr(case, cert: dict) -> sp.Expr:
    """Φ = Σ λᵢ gᵢ, after checking λ ≥ 0 and λ > 0 on some strict constraint (else ValueError)."""
    pos_strict = False
    total = sp.Integer(0)
    for i, lam in sorted(cert.items()):
        lam = sp.sympify(lam)
        if not (lam.is_Rational and lam >= 0):
            raise ValueError(f"multiplier {lam} must be a nonnegative rational")
        if lam > 0 and case.constraints[i].strict:
            pos_strict = True
        total = total + lam * case.constraints[i].expr
    if not pos_strict:
        raise ValueError("certificate has no positive multiplier on a strict constraint")
    return total


def concave_max(phi: sp.Expr, symbols) -> sp.Expr | None:
    """The exact maximum of Φ over ℝⁿ when Φ is a concave quadratic attaining it; None otherwise."""
    poly = sp.Poly(sp.expand(phi), *symbols)
    if poly.total_degree() > 2:
        return None
    H = sp.hessian(poly.as_expr(), symbols)
    if not (-H).is_positive_semidefinite:
        return None
    grad = [sp.diff(poly.as_expr(), s) for s in symbols]
    sol = sp.solve(grad, symbols, dict=True)
    if not sol:
        return None
    z = {s: sol[0].get(s, sp.Integer(0)) for s in symbols}
    return sp.simplify(poly.as_expr().subs(z))


def _is_nonpositive(v: sp.Expr) -> bool:
    """Sound test v ≤ 0 for a constant: exact for rationals, else a rigorous arb enclosure (False if undecided)."""
    from .rational_interval import enclose

    v = sp.simplify(sp.sympify(v))
    if v.is_Rational:
        return bool(v <= 0)
    return bool(enclose(v)[1] < 0)


def run_bnb(case, max_boxes: int = 200_000, time_limit: float = 30.0) -> dict:
    """Prove the case empty.  Returns {"status": "certified"|"unknown", "tree": [...], "boxes": n, ...}."""
    t0 = time.perf_counter()
    symbols = case.symbols
    certs = []
    for j, c in enumerate(case.certificates):
        try:
            certs.append((j, certificate_expr(case, c)))
        except ValueError:
            continue
    # engine (c): a global concave certificate closes the case without bisection
    for j, phi in certs:
        m = concave_max(phi, symbols)
        if m is not None and _is_nonpositive(m):
            return {"status": "certified", "method": "symbolic concave certificate", "certificate": j,
                    "phi": sp.sstr(sp.expand(phi)), "max": sp.sstr(m), "tree": [], "boxes": 0,
                    "seconds": time.perf_counter() - t0}
    fs = [compile_expr(c.expr) for c in case.constraints]
    strict = [c.strict for c in case.constraints]
    ks = [(j, compile_expr(phi)) for j, phi in certs]
    names = case.variables
    root = {v: (to_mpq(case.box[v][0]), to_mpq(case.box[v][1])) for v in names}
    width0 = [root[v][1] - root[v][0] for v in names]
    tree: list[str] = []
    stack = [root]
    n = 0
    while stack:
        box = stack.pop()
        n += 1
        if n > max_boxes or (n % 512 == 0 and time.perf_counter() - t0 > time_limit):
            return {"status": "unknown", "method": "branch-and-bound", "boxes": n, "tree": None,
                    "reason": "box budget exhausted", "seconds": time.perf_counter() - t0}
        tok = close_box(box, fs, strict, ks)
        if tok is not None:
            tree.append(tok)
            continue
        k = split_index(box, names, width0)
        tree.append(f"s{k}")
        lo, hi = split(box, names[k])
        stack.append(hi)
        stack.append(lo)  # lo is explored first (DFS order matches the checker)
    from .smt import box_justified

    ok, why = box_justified(case)  # the tree covers the box only: the box must contain the whole case
    if not ok:
        return {"status": "unknown", "method": "branch-and-bound", "boxes": n, "tree": None, "reason": why,
                "seconds": time.perf_counter() - t0}
    return {"status": "certified", "method": "branch-and-bound", "tree": tree, "boxes": n, "box_check": why,
            "seconds": time.perf_counter() - t0}


def close_box(box, fs, strict, ks):
    for i, f in enumerate(fs):
        hi = f(box)[1]
        if hi < 0 or (strict[i] and hi <= 0):
            return f"c{i}"
    for j, f in ks:
        if f(box)[1] <= 0:
            return f"k{j}"
    return None


def split_index(box, names, width0) -> int:
    best, bk = None, 0
    for k, v in enumerate(names):
        w = (box[v][1] - box[v][0]) / width0[k] if width0[k] > 0 else mpq(0)
        if best is None or w > best:
            best, bk = w, k
    return bk


def split(box, v):
    lo, hi = box[v]
    mid = (lo + hi) / 2
    a, b = dict(box), dict(box)
    a[v] = (lo, mid)
    b[v] = (mid, hi)
    return a, b
