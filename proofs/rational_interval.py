"""Exact interval arithmetic over rationals (gmpy2 ``mpq``), evaluated on sympy expression trees.

Hand-written (instead of arb balls) on purpose: box corners are exact rationals, every operation is exact, so an
interval bound is a *proof* with no rounding analysis at all, and the certificate checker (:mod:`proofs.certificate`)
reuses the same thirty lines.  Irrational constants (e.g. √2 when a parameter's square is irrational) are enclosed
rigorously with an arb ball (python-flint, :func:`amapf_verify.numbers.arb.to_arb`) and enter as a rational
interval.  (The float intervals of the filters are :mod:`amapf_verify.numbers.interval`; these are the rational
ones, named so.)

The evaluation follows the tree as written (no expansion), so ``(x - L)**2`` is bounded as the square of an interval
— the structure the lemma statements and their certificates are written in.
"""

from __future__ import annotations

import sympy as sp
from gmpy2 import mpq

RationalInterval = tuple  # (lo, hi) of mpq: exact rational bounds, no rounding


def _arf_to_mpq(a) -> mpq:
    m, ex = a.man_exp()
    m, ex = int(m), int(ex)
    return mpq(m * 2**ex) if ex >= 0 else mpq(m, 2 ** (-ex))


def enclose(e) -> RationalInterval:
    """Rational (lo, hi) with lo ≤ e ≤ hi, exact for rationals, an arb ball at 200 bits otherwise."""
    e = sp.sympify(e)
    if e.is_Rational:
        q = mpq(int(e.p), int(e.q))
        return (q, q)
    from flint import ctx

    from amapf_verify.numbers.arb import to_arb

    old = ctx.prec
    ctx.prec = 200  # the ends are read at the ball's precision too
    try:
        b = to_arb(e)
        lo, hi = b.lower(), b.upper()
        return (_arf_to_mpq(lo.mid()), _arf_to_mpq(hi.mid()))
    finally:
        ctx.prec = old


def i_add(a, b):
    return (a[0] + b[0], a[1] + b[1])


def i_mul(a, b):
    ps = (a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1])
    return (min(ps), max(ps))


def i_pow(a, n: int):
    lo, hi = a
    if n % 2 == 1:
        return (lo**n, hi**n)
    if lo >= 0:
        return (lo**n, hi**n)
    if hi <= 0:
        return (hi**n, lo**n)
    return (mpq(0), max(lo**n, hi**n))


def compile_expr(expr):
    """A function box -> interval for a polynomial sympy expression (closure tree, compiled once)."""
    expr = sp.sympify(expr)
    if expr.is_Symbol:
        name = expr.name
        return lambda box: box[name]
    if expr.is_number:
        iv = enclose(expr)
        return lambda box: iv
    if isinstance(expr, sp.Add):
        fs = [compile_expr(a) for a in expr.args]

        def f_add(box):
            lo, hi = mpq(0), mpq(0)
            for f in fs:
                a = f(box)
                lo += a[0]
                hi += a[1]
            return (lo, hi)

        return f_add
    if isinstance(expr, sp.Mul):
        fs = [compile_expr(a) for a in expr.args]

        def f_mul(box):
            acc = fs[0](box)
            for f in fs[1:]:
                acc = i_mul(acc, f(box))
            return acc

        return f_mul
    if isinstance(expr, sp.Pow) and expr.exp.is_Integer and int(expr.exp) > 0:
        fb, n = compile_expr(expr.base), int(expr.exp)
        return lambda box: i_pow(fb(box), n)
    raise ValueError(f"not a polynomial expression: {expr}")


def to_mpq(v) -> mpq:
    v = sp.Rational(v)
    return mpq(int(v.p), int(v.q))
