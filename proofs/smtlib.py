"""SMT-LIB2 text of a sympy formula over the reals: declarations, assertions, exact numerals.

Hand-written (about forty lines) because sympy 1.14's ``smtlib_code`` prints powers as ``pow``, which is not in
SMT-LIB's theory of Reals (z3 and cvc5 reject or misread it), and prints no rationals as ``(/ p q)`` for cvc5's
strict parser.  Here ``x**k`` becomes a product, a rational p/q becomes ``(/ p.0 q.0)``, and an irrational
algebraic constant (a parameter such as 2√3 whose square is not rational) becomes a fresh constant pinned by its
minimal polynomial and a rational isolating interval, so the file stays exact and needs no ``sqrt``.
"""

from __future__ import annotations

import sympy as sp


def numeral(q) -> str:
    """An exact rational as an SMT-LIB Real term: ``3.0``, ``(- 3.0)``, ``(/ 1.0 3.0)``."""
    q = sp.Rational(q)
    sign = q < 0
    q = abs(q)
    body = f"{q.p}.0" if q.q == 1 else f"(/ {q.p}.0 {q.q}.0)"
    return f"(- {body})" if sign else body


def term(e) -> str:
    """A polynomial sympy expression (symbols, rationals, +, ·, integer powers) as an SMT-LIB Real term."""
    if e.is_Symbol:
        return e.name
    if e.is_Rational:
        return numeral(e)
    if isinstance(e, sp.Add):
        return "(+ " + " ".join(term(a) for a in sorted(e.args, key=sp.default_sort_key)) + ")"
    if isinstance(e, sp.Mul):
        return "(* " + " ".join(term(a) for a in sorted(e.args, key=sp.default_sort_key)) + ")"
    if isinstance(e, sp.Pow) and e.exp.is_Integer and e.exp > 0:
        b = term(e.base)
        return b if e.exp == 1 else "(* " + " ".join([b] * int(e.exp)) + ")"
    raise ValueError(f"not a polynomial term: {e}")


_REL = {sp.StrictGreaterThan: ">", sp.GreaterThan: ">=", sp.StrictLessThan: "<", sp.LessThan: "<=",
        sp.Equality: "="}


def formula(f) -> str:
    """A sympy Boolean (And, Or, Not, relations of polynomials) as an SMT-LIB formula."""
    if f is sp.true:
        return "true"
    if f is sp.false:
        return "false"
    if isinstance(f, sp.And):
        return "(and " + " ".join(formula(a) for a in f.args) + ")"
    if isinstance(f, sp.Or):
        return "(or " + " ".join(formula(a) for a in f.args) + ")"
    if isinstance(f, sp.Not):
        return "(not " + formula(f.args[0]) + ")"
    for cls, op in _REL.items():
        if isinstance(f, cls):
            return f"({op} {term(sp.expand(f.lhs))} {term(sp.expand(f.rhs))})"
    raise ValueError(f"not a formula: {f}")


def irrational_constants(f) -> list:
    """The irrational algebraic numbers (sqrt(3), ...) occurring in a formula, in a fixed order."""
    out = set()
    for rel in f.atoms(sp.Rel):
        for side in (rel.lhs, rel.rhs):
            for c in sp.expand(side).atoms(sp.Pow):
                if c.is_number and not c.is_Rational:
                    out.add(c)
    return sorted(out, key=sp.default_sort_key)


def pin_constants(f):
    """``(f', pins)``: f with every irrational constant replaced by a fresh symbol ``_k<i>``, and the pins — for each
    symbol its minimal polynomial (= 0) and a rational isolating interval — as SMT-LIB assertions."""
    from .rational_interval import enclose

    pins, subs = [], {}
    for i, c in enumerate(irrational_constants(f)):
        k = sp.Symbol(f"_k{i}", real=True)
        mp = sp.minimal_polynomial(c, k)
        lo, hi = enclose(c)
        lo, hi = sp.Rational(int(lo.numerator), int(lo.denominator)), sp.Rational(int(hi.numerator), int(hi.denominator))
        # the interval must isolate c among the real roots of its minimal polynomial
        roots = [r for r in sp.Poly(mp, k).intervals() if not (r[0][1] < lo or r[0][0] > hi)]
        if len(roots) != 1:
            raise ValueError(f"interval [{lo}, {hi}] does not isolate {c}")
        subs[c] = k
        pins.append((k.name, str(c), f"(= {term(sp.expand(mp))} 0.0)", f"(<= {numeral(lo)} {k.name})",
                     f"(<= {k.name} {numeral(hi)})"))
    return (_subs(f, subs) if subs else f), pins


def _subs(f, subs):
    def rel(r):
        return r.func(sp.expand(sp.expand(r.lhs).subs(subs)), sp.expand(sp.expand(r.rhs).subs(subs)))

    return f.replace(lambda a: isinstance(a, sp.Rel), rel)


def comment(text: str) -> str:
    """Text as SMT-LIB comment lines."""
    return "\n".join(("; " + line).rstrip() for line in text.splitlines())
