"""Certificates re-check without search; tampering is rejected."""

import copy

from proofs.certificate import check_certificate, make_certificate
from proofs.engine import prove
from proofs.lemmas import LEMMAS, resolve_params


def _cert(name, **sets):
    lem = LEMMAS[name]
    P = resolve_params(lem, sets)
    return make_certificate(lem, P, prove(lem, P, engines=("bnb",), timeout=10))


def test_certificates_check():
    for name in ("lemma1", "lemma2", "lemma4"):
        ok, msgs = check_certificate(_cert(name))
        assert ok, msgs


def test_tampered_tree_rejected():
    c = _cert("lemma1")
    case = c["cases"][0]
    assert case["proof"]["kind"] == "bnb" and case["proof"]["tree"] == "k0"
    good = copy.deepcopy(c)
    good["cases"][0]["proof"]["tree"] = "s0 k0 s1 k0 k0"  # a finer (still valid) subdivision is accepted
    assert check_certificate(good)[0]
    for tree in ("s0 k0", "c1", "k0 k0", "s9 k0 k0", "x0"):
        bad = copy.deepcopy(c)
        bad["cases"][0]["proof"]["tree"] = tree
        ok, msgs = check_certificate(bad)
        assert not ok, (tree, msgs)


def test_tampered_statement_rejected():
    c = _cert("lemma2")
    bad = copy.deepcopy(c)
    bad["cases"][1]["constraints"][1] = "x >= 0"
    assert not check_certificate(bad)[0]
    bad = copy.deepcopy(c)
    bad["params"]["sep"] = "2.8"  # same proof, false statement
    assert not check_certificate(bad)[0]
    c4 = _cert("lemma4")
    bad = copy.deepcopy(c4)
    bad["params"]["sep"] = "3.4"
    assert not check_certificate(bad)[0]


def test_refutation_certificate():
    lem = LEMMAS["lemma2"]
    P = resolve_params(lem, {"sep": "2"})
    r = prove(lem, P, engines=("bnb", "z3"), timeout=10)
    c = make_certificate(lem, P, r)
    assert check_certificate(c)[0]
    c["counterexample"]["C"] = ["1", "2"]
    assert not check_certificate(c)[0]
