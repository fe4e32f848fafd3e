"""The one kernel-number → arb adaptor (numbers/arb.py): every kind of kernel number enters as a ball containing its
value (ground truth: sympy at 60 digits, via mpmath), at the precision asked for."""

from fractions import Fraction

import flint
import pytest
import sympy

from amapf_verify.numbers import get_kernel
from amapf_verify.numbers.arb import interval_to_arb, to_arb


@pytest.fixture(autouse=True)
def _wide_context():
    """Compare balls at 256 bits (the converted numbers are made at the precision each test asks for)."""
    old = flint.ctx.prec
    flint.ctx.prec = 256
    yield
    flint.ctx.prec = old


def _contains(ball, value) -> bool:
    """ball ∋ value, value a sympy number, decided with a 60-digit rational enclosure of value."""
    lo = sympy.Rational(str(sympy.N(value, 60))) - sympy.Rational(1, 10 ** 55)
    hi = lo + sympy.Rational(2, 10 ** 55)
    return bool(ball.lower() <= flint.arb(flint.fmpq(int(hi.p), int(hi.q)))) and \
        bool(flint.arb(flint.fmpq(int(lo.p), int(lo.q))) <= ball.upper())


@pytest.mark.parametrize("name", ["exact", "symbolic", "float"])
def test_kernel_numbers_are_contained(name):
    K = get_kernel(name)
    x = (K.num("0.1") + K.sqrt(K.num(2))) / 3 - K.sqrt(K.num(7)) * K.num("1.25")
    truth = (sympy.Rational(1, 10) + sympy.sqrt(2)) / 3 - sympy.sqrt(7) * sympy.Rational(5, 4)
    ball = to_arb(x, 128)
    if name == "float":  # the double itself, exactly
        assert ball.rad() == 0 and float(ball.mid()) == x
        return
    assert _contains(ball, truth)
    assert ball.rad() < 2.0 ** -100  # evaluated at 128 bits, not from a double enclosure


def test_rationals_are_exact_at_the_working_precision():
    for q in (Fraction(1, 3), 7, get_kernel("exact").num("2.5")):
        ball = to_arb(q, 200)
        assert ball.contains(flint.fmpq(int(Fraction(q).numerator), int(Fraction(q).denominator)))
        assert ball.rad() < 2.0 ** -190
    assert to_arb(Fraction(1, 2), 53).rad() == 0


def test_interval_to_arb_contains_the_interval():
    lo, hi = 0.1, 0.30000000000000004
    for rounded in (False, True):
        b = interval_to_arb(lo, hi, rounded_midpoint=rounded)
        assert b.contains(flint.arb(lo)) and b.contains(flint.arb(hi))


def test_not_a_kernel_number():
    with pytest.raises(TypeError):
        to_arb("1/2")
    assert flint.ctx.prec == 256  # the working precision is restored
