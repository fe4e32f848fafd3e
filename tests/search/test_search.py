"""The search engine, its targets and the `amapf-verify search` command — on the real planner and certifier."""

import json
import math

import flint
import pytest
from gmpy2 import mpq

import planner
from amapf_verify.model import embedded
import planner.algorithm as planner_algorithm
from amapf_verify.certify import certify
from amapf_verify.cli import main
from amapf_verify.jsonio import load_exact
from amapf_verify.model import load_instance
from amapf_verify.numbers import exact as exact_numbers
from amapf_verify.search import TARGETS, examine
from amapf_verify.search.engine import result_json, run_search, search_shard
from amapf_verify.model.plan import path_length_ball


class OffByAHair:
    """The planner's geometry with one predicate planted wrong: ``compare_sq`` reads every squared distance
    10⁻¹⁵ larger than it is, so a goal at 2r − 10⁻¹⁶ from a path passes the standalone test (eq. 6)."""

    def __init__(self, real):
        self._real = real

    def __getattr__(self, name):
        return getattr(self._real, name)

    def compare_sq(self, K, sq, bound):
        if isinstance(sq, (exact_numbers.MPQ, exact_numbers.Real)):
            sq = sq + mpq(1, 10 ** 15)
        return self._real.compare_sq(K, sq, bound)


@pytest.fixture
def planted_bug(monkeypatch):
    monkeypatch.setattr(planner_algorithm, "G", OffByAHair(planner_algorithm.G))


@pytest.fixture(scope="module")
def planted_search(tmp_path_factory):
    """One search with the planted bug (shared by the tests below): 300 examples, seed 0, one process."""
    out = tmp_path_factory.mktemp("planted")
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(planner_algorithm, "G", OffByAHair(planner_algorithm.G))
        res = run_search("collision", max_examples=300, seed=0, out=out, workers=1)
    return out, res


def test_embedded_instances_give_no_collision():
    for name in embedded.names():
        inst = embedded.load(name)
        if inst.m > 12:
            continue
        v = examine("collision", inst.to_json(), {"algorithm": "relaxed", "kernel": "exact"})
        assert not v["found"], (name, v["summary"])
        assert v["margin"] >= 0


def test_planted_bug_is_found_and_stored(planted_search, planted_bug):
    out, res = planted_search
    found = [c for c in res["counterexamples"] if c["kind"] == "collision"]
    assert found, res["verdict"]
    c = found[0]
    files = c["files"]
    for name in ("instance", "plan", "trace", "certificate", "verdict", "picture"):
        assert files[name].startswith(str(out))
    assert open(files["picture"], "rb").read(8) == b"\x89PNG\r\n\x1a\n"
    # independent re-check of what was stored: the planted planner's plan really collides, exactly
    inst = load_instance(files["instance"])
    assert not certify(inst, planner.plan(inst, "relaxed", "exact", check=False).plan).certified
    assert c["m"] <= 4  # shrunk


def test_real_planner_is_fine_on_the_planted_counterexample(planted_search):
    out, res = planted_search
    for c in res["counterexamples"]:
        inst = load_instance(c["files"]["instance"])
        good = planner.plan(inst, "relaxed", "exact")
        assert good.solved and certify(inst, good.plan).certified


def test_next_run_replays_the_stored_counterexample_first(planted_search, planted_bug):
    out, res = planted_search
    again = run_search("collision", max_examples=8, seed=123, out=out, workers=1)
    assert {c["id"] for c in res["counterexamples"]} <= {c["id"] for c in again["counterexamples"]}


def test_cli_exit_1_when_found(planted_search, planted_bug, capsys):
    out, res = planted_search
    code = main(["search", "--target", "collision", "--max-examples", "8", "--seed", "9", "--out", str(out),
                 "--workers", "1"])
    text = capsys.readouterr().out
    assert code == 1 and "counterexample" in text and "stored:" in text


def test_no_collision_found_on_valid_instances(tmp_path):
    res = run_search("collision", max_examples=60, seed=11, out=tmp_path, workers=1)
    assert res["examined"] >= 60 and not res["counterexamples"], res["counterexamples"]


def test_same_seed_same_result(tmp_path):
    a = run_search("cost-bound", max_examples=24, seed=5, workers=1, out=None)
    b = run_search("cost-bound", max_examples=24, seed=5, workers=1, out=None)
    a.pop("seconds"), b.pop("seconds")
    assert json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)
    assert a["examined"] == 24


def test_theorem5_reports_its_verdict_with_what_it_examined(tmp_path):
    res = run_search("theorem5", max_examples=30, seed=2, out=tmp_path, workers=1)
    assert res["examined"] >= 30 or res["counterexamples"]
    assert str(res["examined"]) in res["verdict"]
    for c in res["counterexamples"]:  # a reported Theorem 5 failure must come with the planner's state
        assert c["kind"] in ("no-standalone-goal", "planner-crash")
        if c["kind"] == "no-standalone-goal":
            state = load_exact(c["files"]["state"])
            assert state["reason"].startswith("no standalone goal")


@pytest.mark.parametrize("target", [t for t in TARGETS if t != "lemma"])
def test_every_target_runs_a_shard(target):
    out = search_shard({"target": target, "options": {"algorithm": "relaxed", "kernel": "exact"},
                        "separation_sq": "12", "separation": "2*sqrt(3)", "arm": 1, "seed": 1,
                        "max_examples": 6, "database": None})
    assert out["examined"] >= 1
    assert out["closest"] is None or math.isfinite(out["closest"]["margin"])


def test_path_length_ball_encloses_the_true_length():
    # 3-4-5 segment then a counter-clockwise quarter turn of radius 1 round (3, 5): 5 + π/2
    path = {"start": [0, 0], "pieces": [{"line": [3, 4]}, {"arc": {"center": [3, 5], "to": [4, 5], "ccw": False}}]}
    ball = path_length_ball(path)
    # from (3,4) round (3,5) to (4,5): the radius vector turns from −y to +x, +90° counter-clockwise, so cw is 270°
    assert ball.contains(5 + 3 * flint.arb.pi() / 2)
    path["pieces"][1]["arc"]["ccw"] = True
    assert path_length_ball(path).contains(5 + flint.arb.pi() / 2)
    assert path_length_ball(path).rad() < 1e-12
    # irrational coordinates with a difference of exactly 0 (the ball of Δx holds 0): still finite and tight
    vertical = {"start": ["sqrt(2)", 0], "pieces": [{"line": ["sqrt(2)", 3]}]}
    assert path_length_ball(vertical).contains(3) and path_length_ball(vertical).rad() < 1e-12


def test_cli_exit_codes_and_json(tmp_path, capsys):
    code = main(["search", "--target", "collision", "--max-examples", "8", "--seed", "1", "--out", str(tmp_path),
                 "--workers", "1", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and list(out)[:4] == ["target", "examined", "seconds", "counterexamples"]
    assert out["target"] == "collision" and out["examined"] >= 8 and out["counterexamples"] == []
    for bad in (["--target", "nope"], ["--target", "collision", "--max-examples", "0"],
                ["--target", "collision", "--budget-seconds", "1", "--max-examples", "3"],
                ["--target", "collision", "--separation", "sqrt(sqrt(2))"],
                ["--target", "collision", "--separation", "x+"]):
        with pytest.raises(SystemExit) as exc:
            main(["search", *bad, "--out", str(tmp_path)])
            raise SystemExit(main(["search", *bad, "--out", str(tmp_path)]))
        assert exc.value.code == 2


def test_below_the_bound_is_searched(tmp_path):
    # 3.3 < 2√3: instances are generated at separation 3.3 and the planner runs outside its requirements
    res = run_search("collision", max_examples=12, seed=4, separation="3.3", out=tmp_path, workers=1)
    assert res["separation"] == "33/10" and res["examined"] >= 12
    text = result_json(res)
    assert json.loads(text)["separation"] == "33/10"


@pytest.mark.parametrize("branch", ["6a", "6b"])
def test_fig5_configurations_force_their_branch_in_the_planner(branch):
    """The planner takes the smallest-index standalone goal, so the Fig. 5 configurations (τ = goal 0, blocker
    = start 1) must make it take exactly the aimed step."""
    from hypothesis import HealthCheck, given, settings

    from amapf_verify import strategies as S

    @settings(max_examples=12, deadline=None, suppress_health_check=list(HealthCheck))
    @given(S.fig5_instances(branch))
    def inner(inst):
        res = planner.plan(inst, "relaxed", "exact")
        assert res.solved and res.steps[branch] == 1 and sum(res.steps.values()) == inst.m
        first = res.trace["iterations"][0]
        assert first["standalone_goal"] == 0 and first["blocker"] == 1 and first["branch"] == branch
        assert certify(inst, res.plan).certified
    inner()


def test_grazing_goal_decides_the_order():
    """h ≥ 2r: τ (goal 0) is standalone and filled first; h < 2r by 10⁻¹⁸: it is not, goal 1 goes first."""
    from hypothesis import HealthCheck, given, settings

    from amapf_verify import strategies as S

    @settings(max_examples=20, deadline=None, suppress_health_check=list(HealthCheck))
    @given(S.grazing_instances(max_digits=18, min_digits=18))
    def inner(inst):
        res = planner.plan(inst, "relaxed", "exact")
        first = res.trace["iterations"][0]["standalone_goal"]
        assert first == (1 if "below" in inst.name else 0)
        assert certify(inst, res.plan).certified
    inner()


def test_lemma_target_needs_its_checker():
    try:
        import proofs.per_run  # noqa: F401
    except ImportError:
        from amapf_verify.search import TargetUnavailable

        with pytest.raises(TargetUnavailable):
            run_search("lemma", max_examples=2, workers=1)
    else:
        res = run_search("lemma", max_examples=6, seed=1, workers=1)
        assert res["examined"] >= 6


@pytest.mark.parametrize("separation,algorithm", [("4", "original"), ("3.3", "relaxed")])
def test_every_arm_draws_at_other_separations(separation, algorithm):
    """No arm may be unsatisfiable or raise at the separations the command offers."""
    from hypothesis import HealthCheck, given, settings

    from amapf_verify.model.validation import parse_bound
    from amapf_verify.search.engine import target_arms

    text, sq = parse_bound(separation)
    for target in TARGETS:
        for arm in target_arms(target, mpq(sq), text):
            @settings(max_examples=8, database=None, deadline=None, suppress_health_check=list(HealthCheck))
            @given(arm)
            def inner(inst):
                assert inst.m >= 1
            inner()


def test_external_executor_seam():
    """run_search takes an engine from amapf_verify.engines (the seam a Dask cluster plugs into)."""
    from amapf_verify.engines import Engine

    with Engine("processes", workers=2) as pool:
        res = run_search("collision", max_examples=12, seed=3, workers=2, executor=pool, out=None, progress=False)
    local = run_search("collision", max_examples=12, seed=3, workers=1, out=None, progress=False)
    assert res["examined"] == local["examined"] == 12
    assert res["counterexamples"] == local["counterexamples"] == []


def test_float_plans_are_snapped_before_certifying():
    from amapf_verify import strategies as S

    inst = S.as_doubles(embedded.load(embedded.names()[0]))
    v = examine("collision", inst.to_json(), {"algorithm": "relaxed", "kernel": "float"})
    assert v["details"].get("snapped") is True or not v["details"].get("steps")
    # the verdict agrees with certifying the snapped plan directly
    from amapf_verify.model import snap_to_exact

    res = planner.plan(inst, "relaxed", "float", check=False)
    if res.solved:
        assert v["found"] == (not certify(inst, snap_to_exact(res.plan, inst)).certified)
