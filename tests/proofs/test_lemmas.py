"""The prover on statements whose truth is known by hand, on both sides of their thresholds.

By hand (see docs/proofs.md): Lemma 2 holds iff sep² ≥ ab² + dist² (= 8, sep ≥ 2√2) given ac ≥ dist; Lemma 1 holds
iff clearance² ≥ radius² + reach² (= 5); Lemma 4 holds iff sep ≥ 2√3 (three points pairwise ≥ sep in a radius-2
disc, one strictly inside, are impossible exactly when sep ≥ 2√3; the rest is Lemma 2 with slack).
"""

import pytest

from proofs.engine import prove
from proofs.lemmas import LEMMAS, resolve_params


def _prove(name, engines=("bnb",), **sets):
    lem = LEMMAS[name]
    return prove(lem, resolve_params(lem, {k: str(v) for k, v in sets.items()}), engines=engines, timeout=10)


@pytest.mark.parametrize("name,sets,expected", [
    ("lemma2", {}, "certified"),
    ("lemma2", {"sep": "3"}, "certified"),
    ("lemma2", {"sep": "2*sqrt(2)"}, "certified"),       # exactly sharp: needs the tight-point certificate
    ("lemma2", {"sep": "2.83"}, "certified"),
    ("lemma1", {}, "certified"),                          # tight at the segment's end
    ("lemma1", {"clearance": "2.3"}, "certified"),
    ("lemma1", {"radius": "0.9"}, "certified"),
    ("lemma4", {}, "certified"),                          # tight at the cap corners (3, ±√3)
    ("lemma4", {"sep": "3.5"}, "certified"),
    ("lemma5", {}, "certified"),                          # exactly sharp at 2√2 (tight at P = E, C = (2, ±2))
    ("lemma5", {"sep": "2.83"}, "certified"),
    ("lemma5", {"sep": "2*sqrt(3)"}, "certified"),
])
def test_certified_side(name, sets, expected):
    r = _prove(name, **sets)
    assert r["status"] == expected, r


@pytest.mark.parametrize("name,sets", [
    ("lemma2", {"sep": "2.8"}),
    ("lemma2", {"sep": "2"}),
    ("lemma2", {"ac": "3/2"}),          # |AC| may be below the conclusion's distance: end A fails
    ("lemma1", {"clearance": "2.2"}),
    ("lemma1", {"reach": "2.1"}),
    ("lemma4", {"sep": "3.4"}),
    ("lemma4", {"sep": "2.9"}),
    ("lemma5", {"sep": "2.82"}),
    ("lemma5", {"sep": "2"}),
])
def test_refuted_side_with_exact_counterexample(name, sets):
    r = _prove(name, engines=("bnb", "z3", "cvc5"), **sets)
    assert r["status"] == "refuted", r
    lem = LEMMAS[name]
    P = resolve_params(lem, sets)
    ok, why = lem.check_counterexample(P, r["counterexample"])
    assert ok, why
    for x, y in r["counterexample"].values():  # exact text, no floats
        assert "e" not in str(x).lower() and "e" not in str(y).lower()


def test_smt_cross_check_paper_constants():
    for name in ("lemma1", "lemma2", "lemma4"):
        r = _prove(name, engines=("bnb", "cvc5"))
        assert r["status"] == "certified"
        assert all(len(c["proved_by"]) == 2 for c in r["cases"]), r["cases"]


def test_counterexample_check_rejects_a_non_counterexample():
    lem = LEMMAS["lemma2"]
    P = lem.defaults()
    assert lem.check_counterexample(P, {"A": ("0", "0"), "B": ("2", "0"), "C": ("1", "2")})[0] is False
    P2 = resolve_params(lem, {"sep": "2"})
    assert lem.check_counterexample(P2, {"A": ("0", "0"), "B": ("2", "0"), "C": ("1", "7/4")})[0] is True
    # irrational coordinates are substituted exactly too
    lem4 = LEMMAS["lemma4"]
    corners = {"A": ("0", "0"), "B": ("2", "0"), "C": ("3", "sqrt(3)"), "D": ("3", "-sqrt(3)")}
    assert lem4.check_counterexample(lem4.defaults(), corners)[0] is False  # tight, not violated


def test_bad_parameters():
    from amapf_verify.errors import MalformedInput

    with pytest.raises(MalformedInput):
        resolve_params(LEMMAS["lemma2"], {"nope": "1"})
    with pytest.raises(MalformedInput):
        resolve_params(LEMMAS["lemma2"], {"sep": "-1"})
    with pytest.raises(MalformedInput):
        resolve_params(LEMMAS["lemma2"], {"sep": "two"})


@pytest.mark.slow
def test_sharpness_lemma2():
    from proofs.engine import sharpness

    lem = LEMMAS["lemma2"]
    s = sharpness(lem, lem.defaults(), "sep", steps=6, engines=("bnb", "z3"))
    assert s["closed_form"] == "2*sqrt(2)" and s["closed_form_status"] == "certified"
    assert s["just_below"]["status"] == "refuted"
    assert not s["paper_value_sharp"]


@pytest.mark.parametrize("name,sets,expected", [
    ("lemma2", {"sep": "1+sqrt(2)"}, "refuted"),        # 2.414 < 2√2
    ("lemma1", {"clearance": "1+sqrt(2)"}, "certified"),  # 2.414 > √5; irrational square in every engine
])
def test_irrational_parameters(name, sets, expected):
    r = _prove(name, engines=("bnb", "z3", "cvc5"), **sets)
    assert r["status"] == expected, r
    if expected == "certified":
        assert all(len(c["proved_by"]) == 3 for c in r["cases"]), r["cases"]
