"""The report's number records and timing stripping."""

from fractions import Fraction

import pytest
from gmpy2 import mpq

from amapf_verify.numbers import get_kernel
from amapf_verify.report.values import number, strip_seconds


def test_number_exact_rational_and_radical(reference):
    E = get_kernel("exact")
    x = E.sqrt(E.num(12)) - E.num(mpq(1, 3))
    rec = number(x)
    # the exact text reads back to the same number: checked in the symbolic kernel (ground truth)
    assert reference.sign(reference.num(rec["exact"]) - (reference.sqrt(reference.num(12)) - reference.num("1/3"))) == 0
    assert rec["float"] == pytest.approx(12 ** 0.5 - 1 / 3, rel=1e-15)
    assert number(mpq(7, 2)) == {"exact": "7/2", "float": 3.5}
    assert number(5) == {"exact": "5", "float": 5.0}


def test_number_float_and_text():
    assert number(0.1) == {"exact": "0.1", "float": 0.1}
    rec = number("2*sqrt(3)")
    assert rec["exact"] == "2*sqrt(3)" and rec["float"] == pytest.approx(3.4641016151377544)
    assert number(None) is None
    assert number({"exact": "1/4", "float": 0.25}) == {"exact": "1/4", "float": 0.25}
    with pytest.raises(TypeError):
        number(True)
    assert number(Fraction(1, 8))["float"] == 0.125


def test_strip_seconds_at_every_depth():
    obj = {"seconds": 1, "a": [{"seconds": 2, "b": 3}, {"c": {"seconds": 4, "d": 5}}]}
    assert strip_seconds(obj) == {"a": [{"b": 3}, {"c": {"d": 5}}]}


def test_an_exact_zero_shows_as_zero():
    """√(x²) − |x| with x irrational is exactly 0 but its double evaluation need not be: the report shows 0.0."""
    E = get_kernel("exact")
    x = E.sqrt(E.num(28)) / 29 * 2 - E.num("12") + E.num("343/29")
    zero = E.sqrt(x * x) - (x if E.sign(x) > 0 else -x)
    assert E.sign(zero) == 0
    assert number(zero)["float"] == 0.0
    assert number(E.to_str(zero))["float"] == 0.0
    assert number(E.sqrt(E.num(2)) - E.num(1))["float"] > 0


def test_comparable_strips_only_what_may_differ():
    from amapf_verify.report import comparable

    a = {"seconds": 1, "versions": {"x": "1"}, "lemmas": [{"lemma": "lemma2", "status": "certified", "method": "z3",
                                                          "sharp": {"below_status": "refuted",
                                                                    "counterexample_below": {"C": [0, 1]}}}],
         "claims": [{"claim": "Lemma 2", "how": "z3", "verdict": "certified"}]}
    b = {"seconds": 2, "versions": {"x": "2"}, "lemmas": [{"lemma": "lemma2", "status": "certified", "method": "bnb",
                                                          "sharp": {"below_status": "refuted",
                                                                    "counterexample_below": {"C": [0, 2]}}}],
         "claims": [{"claim": "Lemma 2", "how": "bnb", "verdict": "certified"}]}
    assert comparable(a) != comparable(b)
    assert comparable(a, budget_dependent=False) == comparable(b, budget_dependent=False)
    b["lemmas"][0]["sharp"]["below_status"] = "unknown"
    assert comparable(a, budget_dependent=False) != comparable(b, budget_dependent=False)
