"""`amapf-verify prove` exit codes and JSON."""

import json
import subprocess
import sys

import pytest


def _run(*args):
    p = subprocess.run([sys.executable, "-m", "amapf_verify.cli", "prove", *args], capture_output=True, text=True,
                       timeout=300)
    return p.returncode, p.stdout, p.stderr


def test_certified_exit_0_json():
    rc, out, _ = _run("lemma2", "--engines", "bnb,z3", "--json")
    assert rc == 0
    res = json.loads(out)["results"]
    assert res[0]["lemma"] == "lemma2" and res[0]["status"] == "certified"
    assert set(res[0]) >= {"lemma", "status", "method", "seconds", "counterexample"}


def test_refuted_exit_1():
    rc, out, _ = _run("lemma2", "--set", "sep=2.8", "--engines", "bnb,z3", "--json")
    assert rc == 1
    r = json.loads(out)["results"][0]
    assert r["status"] == "refuted" and r["counterexample"]["C"]


def test_unknown_exit_3():
    rc, out, _ = _run("lemma4", "--set", "sep=2.9", "--engines", "bnb", "--no-search", "--timeout", "1")
    assert rc == 3, out


@pytest.mark.parametrize("args", [["lemma9"], ["lemma2", "--set", "nope=1"], ["lemma2", "--set", "sep=abc"],
                                  ["lemma2", "--set", "sep"], ["lemma2", "--engines", "magic"],
                                  ["lemma2", "--sharp", "nope"]])
def test_bad_arguments_exit_2(args):
    rc, out, err = _run(*args)
    assert rc == 2
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_lemma3_skipped_without_traces():
    rc, out, _ = _run("lemma3", "--json")
    assert rc == 0
    assert json.loads(out)["results"][0]["status"] in ("skipped", "certified")


def test_check_certificate(tmp_path):
    rc, _, _ = _run("lemma1", "--engines", "bnb", "--certificate", str(tmp_path))
    assert rc == 0
    rc, out, _ = _run("--check-certificate", str(tmp_path / "lemma1.json"))
    assert rc == 0 and "certificate OK" in out
    data = json.loads((tmp_path / "lemma1.json").read_text())
    data["params"]["clearance"] = "2.2"
    (tmp_path / "bad.json").write_text(json.dumps(data))
    rc, out, _ = _run("--check-certificate", str(tmp_path / "bad.json"))
    assert rc == 1 and "REJECTED" in out


@pytest.mark.slow
def test_prove_all_within_budget():
    import time

    t = time.perf_counter()
    rc, out, _ = _run("all")
    assert rc == 0, out
    # a guard against a pathological slowdown, not a benchmark: `prove all` now also decides the whole-statement
    # formulas, the last-exit chain and the sharpness families (68 s measured beside another slow test at load 3)
    assert time.perf_counter() - t < 180


def test_lemma3_on_a_trace_file(tmp_path):
    from tests.proofs.test_per_run import GOOD_PATH, _instance, _trace

    (tmp_path / "t.json").write_text(json.dumps(_trace([[-4, 0]], [[7, -4]], GOOD_PATH)))
    instance = _instance()
    instance["goals"].append([40, 40])  # a well-formed instance: as many goals as starts (every command checks)
    (tmp_path / "i.json").write_text(json.dumps(instance))
    rc, out, _ = _run("lemma3", "--trace", str(tmp_path / "t.json"), "--instance", str(tmp_path / "i.json"), "--json")
    assert rc == 0
    r = json.loads(out)["results"][0]
    assert r["lemma"] == "lemma3" and r["status"] == "certified"
    rc, _, err = _run("lemma3", "--trace", str(tmp_path / "t.json"))
    assert rc == 2 and "--instance" in err
