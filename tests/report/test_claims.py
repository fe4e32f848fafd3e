"""Verdicts of the claims table follow from the report model (hand-built models whose verdicts are known)."""

from amapf_verify.report.claims import ORDER, claims
from amapf_verify.report import report_certified

from report_helpers import report_model


def verdicts(report):
    return {c["claim"]: c["verdict"] for c in claims(report)}


def test_every_claim_of_the_paper_once_in_order():
    rows = claims(report_model())
    assert [r["claim"] for r in rows] == list(ORDER)
    assert ({f"Lemma {i}" for i in range(1, 5)} | {f"Theorem {i}" for i in range(1, 7)}
            | {"Lemma 5", "Theorem 6′"}) == set(ORDER)  # the paper's claims, then the last-exit algorithm's


def test_certified_model():
    v = verdicts(report_model())
    assert v["Lemma 1"] == v["Lemma 2"] == v["Lemma 4"] == "certified"
    assert v["Theorem 3"] == "holds on every run"  # one 6(a) move, certified
    assert v["Theorem 4"] == "not exercised" and v["Lemma 3"] == "not exercised"  # no 6(b) move
    assert v["Theorem 6"] == "holds on every run"
    assert v["Lemma 5"] == v["Theorem 6′"] == "certified"
    assert report_certified(report_model())
    no5 = report_model(lemmas=[{"lemma": lm, "status": "certified"} for lm in ("lemma1", "lemma2", "lemma4")])
    assert not report_certified(no5) and verdicts(no5)["Theorem 6′"] == "not available"


def test_refuted_lemma_and_failed_certificate():
    r = report_model(lemmas=[{"lemma": "lemma1", "status": "certified"}, {"lemma": "lemma2", "status": "refuted",
                                                                          "counterexample": {"C": [0, 1]}},
                             {"lemma": "lemma4", "status": "unknown"}])
    v = verdicts(r)
    assert v["Lemma 2"] == "refuted" and v["Lemma 4"] == "undecided"
    assert not report_certified(r)
    bad = report_model(instance={"certificate": {"status": "failed", "certified": False, "violations": 1},
                                 "certified": False})
    v = verdicts(bad)
    assert v["Theorem 3"] == "fails on a run" and v["Theorem 6"] == "fails on a run"
    assert not report_certified(bad)


def test_cost_bound_exceeded_fails_theorem6():
    r = report_model()
    r["instances"][0]["plans"]["exact"]["within_bound"] = False
    assert verdicts(r)["Theorem 6"] == "fails on a run"


def test_missing_part_is_not_available_and_not_certified():
    r = report_model(instance={"certificate": {"status": "not available", "message": "x"}, "certified": False})
    assert verdicts(r)["Theorem 3"] == "not available"
    assert not report_certified(r)
    r = report_model(search={"status": "not available"})
    assert not report_certified(r)
    assert report_certified(r, require_search=False)
    assert not report_certified(report_model(instances=[]))
