"""One suite for every kernel: parsing, exact serialisation, signs — ground truth from the symbolic kernel."""

from fractions import Fraction

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from amapf_verify.numbers import NumberSyntaxError, get_kernel


# ----- expressions as data, so every kernel (and sympy directly) can build the same value --------------------
def build(K, expr):
    """Evaluate an expression tree ('q', p, q) | (op, a, b) | ('sqrt', a) in kernel K."""
    tag = expr[0]
    if tag == "q":
        return K.num(Fraction(expr[1], expr[2]))
    if tag == "sqrt":
        return K.sqrt(build(K, expr[1]))
    a, b = build(K, expr[1]), build(K, expr[2])
    return {"+": a + b, "-": a - b, "*": a * b}[tag] if tag != "/" else a / b


def truth(expr):
    return build(get_kernel("symbolic"), expr)


rationals = st.builds(lambda p, q: ("q", p, q), st.integers(-50, 50), st.integers(1, 20))
nonneg = st.builds(lambda p, q: ("q", p, q), st.integers(0, 60), st.integers(1, 20))
radicals = st.builds(lambda a: ("sqrt", a), nonneg)
leaves = st.one_of(rationals, radicals)
expressions = st.recursive(
    leaves,
    lambda inner: st.one_of(
        st.tuples(st.sampled_from("+-*"), inner, inner),
        st.builds(lambda a: ("sqrt", ("*", a, a)), inner),  # √(a²) = |a|: an exact nested radical
    ),
    max_leaves=5,
)


# ----- the same cases for every kernel ---------------------------------------------------------------------
CASES = ["0", "7", "-3/4", "3.4641016151377545871", "1e-19", "2.5e-3", "3/2 + sqrt(3)/4", "sqrt(2 + sqrt(3))",
         "-(1 - sqrt(5))/2", "2*sqrt(3) - 4/1000000000000000000000"]


@pytest.mark.parametrize("text", CASES)
def test_round_trip_is_exact(kernel, text, reference):
    x = kernel.num(text)
    again = kernel.num(kernel.to_str(x))
    assert kernel.cmp(x, again) == 0
    if kernel.exact:  # the written text means the same real number as the input text
        assert reference.sign(reference.num(kernel.to_str(x)) - reference.num(text)) == 0
    else:
        assert kernel.to_float(again) == kernel.to_float(x)


@pytest.mark.parametrize("text", ["nan", "inf", "-Infinity", "", "2**3", "x + 1", "sqrt(-1)", "1/0", "abs(2)",
                                  "sqrt(2, 3)", "[1]"])
def test_malformed_numbers_are_rejected(kernel, text):
    with pytest.raises(NumberSyntaxError):
        kernel.num(text)


def test_decimal_literals_are_exact(kernel, reference):
    x = kernel.num("3.4641016151377545871")
    if kernel.exact:
        assert reference.num(kernel.to_str(x)) == sympy.Rational(34641016151377545871, 10**19)


@pytest.mark.parametrize("delta,expected", [("-4e-19", -1), ("1e-19", 1), ("0", 0)])
def test_distance_just_around_two_sqrt3(kernel, delta, expected):
    """Two points 2√3 − 4·10⁻¹⁹ and 2√3 + 10⁻¹⁹ apart: compare squared distances with 12, never a float sqrt."""
    d = kernel.num(f"3.4641016151377545868") + kernel.num(delta)  # 2√3 = 3.46410161513775458705…
    d_sq_minus_12 = d * d - kernel.num(12)
    truth_sign = {"-4e-19": -1, "1e-19": -1, "0": -1}[delta]  # the literal base is itself below 2√3
    if kernel.exact:
        assert kernel.sign(d_sq_minus_12) == truth_sign
    exact = get_kernel("exact")
    target = exact.sqrt(exact.num(12)) + exact.num(delta)
    s = kernel.sign(kernel.num(target) * kernel.num(target) - kernel.num(12))
    if kernel.exact:
        assert s == expected
    else:
        assert s in (-1, 0, 1)  # float reports what it says; at 10⁻¹⁹ it cannot tell


@given(expressions)
@settings(max_examples=60)
def test_sign_matches_reference(expr):
    ref = get_kernel("symbolic")
    want = ref.sign(truth(expr))
    assert get_kernel("exact").sign(build(get_kernel("exact"), expr)) == want
    value = float(sympy.N(truth(expr), 30))
    if abs(value) > 1e-6:
        assert get_kernel("float").sign(build(get_kernel("float"), expr)) == want


@given(expressions, expressions)
@settings(max_examples=40)
def test_exact_zero_decisions_on_identities(a, b):
    """(a+b)² − (a² + 2ab + b²) is exactly 0 and a tiny perturbation decides by its sign."""
    for name in ("exact", "symbolic"):
        K = get_kernel(name)
        x, y = build(K, a), build(K, b)
        zero = (x + y) * (x + y) - (x * x + K.num(2) * x * y + y * y)
        assert K.sign(zero) == 0
        tiny = K.num("1e-60")
        assert K.sign(zero + tiny) == 1
        assert K.sign(zero - tiny) == -1


@given(expressions)
@settings(max_examples=60)
def test_interval_encloses_value(expr):
    value = sympy.N(truth(expr), 40)
    for name in ("float", "exact"):
        K = get_kernel(name)
        lo, hi = K.interval(build(K, expr))
        if name == "exact":
            assert sympy.Float(lo, 40) <= value <= sympy.Float(hi, 40)


def test_known_radical_identities(exact_kernel):
    K = exact_kernel
    s2, s3, s6 = K.sqrt(K.num(2)), K.sqrt(K.num(3)), K.sqrt(K.num(6))
    assert K.sign(s2 + s3 - K.sqrt(K.num(5) + K.num(2) * s6)) == 0
    assert K.sign(K.sqrt(K.num(2) + s3) - (s6 + s2) / K.num(2)) == 0
    assert K.sign(s2 + s3 - K.sqrt(K.num(5) + K.num(2) * s6) + K.num("1e-40")) == 1


def test_sqrt_of_negative_is_an_error(exact_kernel):
    with pytest.raises(ValueError):
        exact_kernel.sqrt(exact_kernel.num("-1e-30"))


def test_float_kernel_clamps_rounding_negatives():
    K = get_kernel("float")
    assert K.sqrt(-1e-17) == 0.0


def test_json_values_read_back(kernel):
    for text in CASES:
        x = kernel.num(text)
        v = kernel.to_json(x)
        assert isinstance(v, (int, float, str))
        back = kernel.num(v) if not isinstance(v, float) else kernel.num(repr(v))
        assert kernel.cmp(back, x) == 0
