"""Whole-statement formulas, SMT-LIB2 export and replay, the sharpness families (proofs/whole.py, replay.py,
families.py).  Ground truth: the exact check of the original statement, and hand-known sharp constants."""

import json
import subprocess
import sys

import pytest
import sympy as sp

import proofs.theorem5  # noqa: F401  registers t5_*: under pytest, `proofs` is tests/proofs (its __init__ is not run)
from proofs import families, smtlib
from proofs.lemmas import LEMMAS, resolve_params
from proofs.replay import COMMITTED, header, replay
from proofs.whole import WHOLE, decide, parse_model, smt2_text


def _run(*args):
    p = subprocess.run([sys.executable, "-m", "amapf_verify.cli", "prove", *args], capture_output=True, text=True,
                       timeout=600)
    return p.returncode, p.stdout, p.stderr


def test_numerals_and_terms_are_smtlib():
    assert smtlib.numeral(sp.Rational(-1, 3)) == "(- (/ 1.0 3.0))"
    x = sp.Symbol("x", real=True)
    assert smtlib.term(sp.expand((x - 2) ** 2)) == "(+ 4.0 (* (- 4.0) x) (* x x))"
    body, pins = smtlib.pin_constants(x**2 >= sp.sqrt(3) * x)
    assert pins and "_k0" in smtlib.formula(body) and "(* _k0 _k0)" in pins[0][2]


@pytest.mark.parametrize("name,sets,expected", [("lemma2", {}, "unsat"), ("lemma2", {"sep": "2.8"}, "sat"),
                                                ("lemma1", {}, "unsat"), ("lemma1", {"clearance": "2.2"}, "sat")])
def test_whole_statement_answers(name, sets, expected):
    lemma = LEMMAS[name]
    params = resolve_params(lemma, sets)
    res = decide(WHOLE[name].build(params), lemma, params, solvers=("z3",), timeout=30)
    assert res["status"] == expected
    if expected == "sat":  # the model is a counterexample of the original statement, checked exactly
        ok, _ = lemma.check_counterexample(params, res["counterexample"])
        assert ok


def test_model_parser_reads_rationals_and_decimals():
    out = "sat\n(\n  (define-fun x () Real\n    (/ 1.0 2.0))\n  (define-fun y () Real (- 1.41421?))\n)"
    assert parse_model(out, ("x", "y")) == {"x": "1/2", "y": "-141421/100000"}


def test_every_registered_lemma_builds_formulas():
    for name, ws in WHOLE.items():
        lemma = LEMMAS[name]
        for f in ws.build(lemma.defaults()):
            text = smt2_text(f, lemma=lemma, params=lemma.defaults(), expected="unsat", claim=name, solvers={})
            assert "(check-sat)" in text and "; expected: unsat" in text
            assert "sqrt" not in text.split("(set-logic")[1]  # constants pinned by polynomials, not sqrt


def test_export_and_replay_reproduce_lemma2(tmp_path):
    rc, out, err = _run("lemma2", "--export-smt2", str(tmp_path / "d"))
    assert rc == 0, err
    names = sorted(p.name for p in (tmp_path / "d").glob("*.smt2"))
    assert "00-lemma2.smt2" in names and "sharp-lemma2.smt2" in names and len(names) == 5
    h = header(tmp_path / "d" / "00-lemma2.smt2")
    assert h["expected"] == "unsat" and h["proof"] == "whole statement" and "z3" in h["replay-with"]
    rc, out, err = _run("--replay", str(tmp_path / "d"), "--engines", "z3", "--json")
    assert rc == 0, out + err
    rep = json.loads(out)
    assert rep["status"] == "reproduced"
    assert rep["claims"]["lemma2(ab=2, ac=2, dist=2, sep=2*sqrt(3))"]["status"] == "reproduced"


def test_replay_detects_a_tampered_answer(tmp_path):
    lemma = LEMMAS["lemma2"]
    params = resolve_params(lemma, {"sep": "2.8"})  # false: the formula is sat
    f = WHOLE["lemma2"].build(params)[0]
    (tmp_path / "x.smt2").write_text(smt2_text(f, lemma=lemma, params=params, expected="unsat", claim="c",
                                               solvers={}, extra="proof: whole statement\nreplay-with: z3"))
    rep = replay(tmp_path, solvers=("z3",), timeout=30)
    assert rep["status"] == "contradicted" and rep["claims"]["c"]["status"] == "contradicted"


def test_replay_bad_folder_exits_2(tmp_path):
    rc, _, err = _run("--replay", str(tmp_path))
    assert rc == 2 and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_replay_without_a_solver_exits_2(tmp_path, monkeypatch):
    rc, _, _ = _run("lemma2", "--engines", "z3", "--export-smt2", str(tmp_path / "d"))
    assert rc == 0
    env = {"PATH": "/nonexistent", "HOME": str(tmp_path)}
    # an interpreter outside the venv has neither the z3 executable beside it nor one on PATH
    p = subprocess.run([sys.executable, "-c", "import sys; sys.executable = '/nonexistent/python'; "
                        "from amapf_verify.cli import main; sys.exit(main(['prove', '--replay', sys.argv[1], "
                        "'--engines', 'z3']))", str(tmp_path / "d")], capture_output=True, text=True, env=env)
    assert p.returncode == 2 and "z3: no executable found" in p.stderr and "Traceback" not in p.stderr


@pytest.mark.parametrize("name", sorted(families.FAMILIES))
def test_sharp_family_is_proven_and_the_proof_can_fail(name):
    fam = families.FAMILIES[name]()
    assert families.prove_sympy(fam)["status"] == "proven"
    beyond = families.Family(fam.name, fam.param, fam.constant + sp.Rational(1, 10), fam.lo, fam.lo_closed,
                             fam.words, fam.points, fam.conditions)
    assert families.prove_sympy(beyond)["status"] == "failed"  # past the sharp constant the family breaks


@pytest.mark.parametrize("name", ["lemma1", "lemma2", "lemma4", "t5_key"])
@pytest.mark.parametrize("frac", [sp.Rational(1, 2), sp.Rational(99, 100)])
def test_sharp_family_members_are_exact_counterexamples(name, frac):
    """Ground truth independent of the families' own conditions: the lemma's exact check of its original statement
    (exact kernel, √3 exact) at members of the family."""
    fam = families.FAMILIES[name]()
    lemma = LEMMAS[name]
    sigma = sp.Rational(sp.floor(fam.constant * frac * 10**6), 10**6)
    params = dict(lemma.defaults())
    params[fam.param] = sigma
    pts = {k: tuple(str(sp.nsimplify(sp.expand(sp.sympify(c).subs(families.SIGMA, sigma)))) for c in p)
           for k, p in fam.points.items()}
    ok, why = lemma.check_counterexample(params, pts)
    assert ok, why


def test_sharp_status_separates_proven_below_from_bracketed():
    from amapf_verify.commands.prove import _below_all
    from amapf_verify.report.claims import sharp_text

    s = {"param": "sep", "closed_form": "2*sqrt(2)", "closed_form_status": "certified", "status": "bracketed"}
    _below_all(s, "lemma2")
    assert s["sharp_status"] == "proven for all below" and s["below_all"]["interval"] == "(0, 2*sqrt(2))"
    s = {"param": "sep", "closed_form": "2*sqrt(3)", "closed_form_status": "certified", "status": "bracketed"}
    _below_all(s, "lemma2")  # the family is below 2√2, not below 2√3: only a bracket
    assert s["sharp_status"] == "bracketed"
    report_sharp = {"param": "sep", "paper_value": "2*sqrt(3)", "closed_form": "2*sqrt(3)", "below": "x",
                    "bracketed": True, "sharp_status": "proven for all below",
                    "below_all": {"interval": "(0, 2*sqrt(3))", "proven_by": ["sympy"]}}
    assert "refuted for every sep in (0, 2*sqrt(3))" in sharp_text(report_sharp)
    report_sharp["sharp_status"] = "bracketed"
    assert "(bracketed)" in sharp_text(report_sharp)


def test_trusted_base_names_each_proof():
    from proofs.engine import trusted_base

    whole = {"status": "unsat", "formulas": [{"formula": "f", "answers": {"z3": {"answer": "unsat"},
                                                                            "cvc5": {"answer": "unknown"}}}]}
    res = {"status": "certified", "whole": whole, "cases": [{"proved_by": ["bnb", "z3"]}]}
    engines = [b["engine"] for b in trusted_base(res)]
    assert engines == ["whole-statement SMT (z3)", "case split, SMT (z3)",
                       "case split, B&B with a replayable certificate"]
    assert trusted_base({"status": "unknown"}) == []


def test_sharp_family_smt_negation_is_unsat():
    res = families.prove_family("lemma4", solvers=("z3",))
    assert res["status"] == "proven" and res["proven_by"] == ["sympy", "z3"]


def test_committed_files_match_a_fresh_export(tmp_path):
    """proofs/smt2 (replayed by certify) is what `prove lemma2 --export-smt2` writes today, formula for formula."""
    rc, _, err = _run("lemma2", "--export-smt2", str(tmp_path / "d"))
    assert rc == 0, err
    for name in ("sharp-lemma2.smt2", "sharp-lemma4.smt2", "sharp-theorem5.smt2", "cvc5_smtlib.py"):
        assert (COMMITTED / name).is_file()
    fresh = (tmp_path / "d" / "00-lemma2.smt2").read_text()
    committed = (COMMITTED / "01-lemma2.smt2").read_text()
    assert fresh.split("(set-logic")[1] == committed.split("(set-logic")[1]
    assert (tmp_path / "d" / "sharp-lemma2.smt2").read_text() == (COMMITTED / "sharp-lemma2.smt2").read_text()


def test_the_report_reads_the_families():
    from amapf_verify.pipeline import _family

    fam = _family("lemma4")
    assert fam["status"] == "proven" and fam["interval"] == "(0, 2*sqrt(3))" and "sympy" in fam["proven_by"]
    assert _family("lemma3") is None
