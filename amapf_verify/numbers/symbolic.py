"""The ``symbolic`` kernel: sympy expressions — the slow reference every other kernel is checked against.

Its sign decision is independent of the exact kernel's machinery: sympy's own assumptions (which evaluate with
tracked precision) decide non-zero values; when they cannot, a zero is certified by sympy's minimal polynomial
(``x`` exactly when the number is 0), and a non-zero value then has its sign fixed by high-precision evaluation.
"""

from __future__ import annotations

import sympy

from .kernel import Kernel

_X = sympy.Symbol("x")


def _sympy_text(e) -> tuple[str, int]:
    """Text of a radical expression in the number grammar, with its precedence (1 sum, 2 product, 3 unary, 4 atom)."""
    if e.is_Integer:
        v = int(e)
        return str(v), (4 if v >= 0 else 3)
    if e.is_Rational:
        p, q = int(e.p), int(e.q)
        return (f"{p}/{q}", 2) if p >= 0 else (f"-{-p}/{q}", 3)
    if e.is_Add:
        parts = [_sympy_text(t) for t in sympy.Add.make_args(e)]
        out = parts[0][0] if parts[0][1] >= 1 else f"({parts[0][0]})"
        for s, p in parts[1:]:
            out += f" - {s[1:]}" if s.startswith("-") and p == 3 and not s.startswith("-(") else f" + {s}"
        return out, 1
    if e.is_Mul:
        coeff, rest = e.as_coeff_Mul()
        if coeff == -1:
            s, p = _sympy_text(rest)
            return (f"-{s}" if p >= 3 else f"-({s})"), 3
        num, den = sympy.fraction(e)
        if den != 1:
            ns, np_ = _sympy_text(num)
            ds, dp = _sympy_text(den)
            if np_ < 2:
                ns = f"({ns})"
            if dp < 4:
                ds = f"({ds})"
            return f"{ns}/{ds}", 2
        factors = [_sympy_text(f) for f in sympy.Mul.make_args(e)]
        return "*".join(s if p >= 2 and not (i and p == 3) else f"({s})" for i, (s, p) in enumerate(factors)), 2
    if e.is_Pow:
        base, expo = e.as_base_exp()
        expo = sympy.Rational(expo)
        if expo < 0:
            s, p = _sympy_text(base ** (-expo))
            return f"1/{s if p == 4 else '(' + s + ')'}", 2
        if expo.q == 1:
            s, p = _sympy_text(base)
            s = s if p == 4 else f"({s})"
            return "*".join([s] * int(expo)), 2
        if expo.q == 2:
            inner = f"sqrt({_sympy_text(base)[0]})"
            if expo.p == 1:
                return inner, 4
            return _sympy_text(base ** ((expo.p - 1) // 2))[0] + "*" + inner, 2
        if expo.q % 2 == 0:
            return f"sqrt({_sympy_text(base ** sympy.Rational(expo.p, expo.q // 2))[0]})", 4
    raise ValueError(f"not a radical expression over the rationals: {e}")


class SymbolicKernel(Kernel):
    name = "symbolic"
    exact = True

    def from_rational(self, q):
        return sympy.Rational(int(q.numerator), int(q.denominator))

    def num(self, x):
        if isinstance(x, sympy.Basic):
            return x
        return super().num(x)

    def sqrt(self, x):
        x = sympy.sympify(x)
        if self.sign(x) < 0:
            raise ValueError(f"square root of a negative number {x}")
        return sympy.sqrt(x)

    def sign(self, x) -> int:
        x = sympy.sympify(x)
        if x.is_Rational:
            return int(sympy.sign(x))
        if x.is_zero:
            return 0
        if x.is_positive:
            return 1
        if x.is_negative:
            return -1
        if sympy.minimal_polynomial(x, _X) == _X:
            return 0
        digits = 50
        while True:  # non-zero: enough digits fix the sign
            v = x.evalf(digits, strict=False)
            if v != 0 and abs(v) > sympy.Float(10) ** (-digits + 5):
                return 1 if v > 0 else -1
            digits *= 2

    def to_float(self, x) -> float:
        return float(sympy.N(x, 30))

    def to_str(self, x) -> str:
        return _sympy_text(sympy.sympify(x))[0]

    def interval(self, x) -> tuple[float, float]:
        import math

        v = float(sympy.N(x, 40))
        return (math.nextafter(v, -math.inf), math.nextafter(v, math.inf))
