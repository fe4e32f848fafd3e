"""Per-run lemma checks on hand-made traces (format amapf-verify-trace/1, docs/formats.md)."""

from proofs.per_run import check_trace, lemma3_check, as_result
from amapf_verify.numbers import get_kernel

K = get_kernel("exact")


def _instance(obstacles=()):
    return {"radius": 1, "obstacles": [list(map(list, o)) for o in obstacles],
            "starts": [[0, 0], [20, 0], [6.6, 0.8]], "goals": [[10, 0], [30, 30]]}


def _trace(standing_a, standing_b, path_b):
    return {"format": "amapf-verify-trace/1", "algorithm": "relaxed", "kernel": "exact", "radius": 1,
            "paths": [{"start": [0, 0], "pieces": [{"line": [2, 0]}]}, path_b],
            "iterations": [
                {"index": 0, "branch": "6a", "blocker": 0, "junction": [2, 0], "standalone_agent": 1,
                 "standalone_goal": 1, "assignment": [{"agent": 1, "goal": 1, "path": 0}],
                 "filled_goals": [], "move": {"agent": 0, "goal": 1, "path": 0},
                 "lemma2": {"A": [2, 0], "B": [0, 0]}, "lemma3": None, "lemma4": None, "standing": standing_a},
                {"index": 1, "branch": "6b", "blocker": 2, "junction": [8, 0], "standalone_agent": 1,
                 "standalone_goal": 0, "assignment": [{"agent": 1, "goal": 0, "path": 1}],
                 "filled_goals": [], "move": {"agent": 2, "goal": 0, "path": 1},
                 "lemma2": None, "lemma3": {"crossings": 1, "final_segment": [[8, 0], [10, 0]]},
                 "lemma4": {"A": [10, 0], "B": [8, 0], "C": ["33/5", "4/5"]}, "standing": standing_b}]}


GOOD_PATH = {"start": [4, 0], "pieces": [{"line": [10, 0]}]}


def test_clean_trace_passes():
    rep = check_trace(_trace([[-4, 0], [2, 5]], [[7, -4]], GOOD_PATH), _instance())
    assert rep["violations"] == [] and rep["lemma_failures"] == []
    assert rep["checked"] == {"lemma1": 2, "lemma2": 2, "lemma3": 1, "lemma4": 1, "lemma5": 0}
    assert as_result(rep)["status"] == "certified"


def test_violated_hypotheses_are_reported_with_move_and_points():
    rep = check_trace(_trace([[1, 2.5]], [[4, 0]], GOOD_PATH), _instance())
    text = "\n".join(rep["violations"])
    assert "iteration 0" in text and "lemma2 hypothesis |BC| >= 2sqrt(3)r" in text and "C=1,5/2" in text
    assert "iteration 1" in text and "lemma4 hypothesis |CD| >= 2sqrt(3)r" in text
    assert rep["lemma_failures"] == []  # the conclusions still hold on these points


def test_lemma3_two_crossings_detected():
    wiggle = {"start": [13, 0], "pieces": [{"line": [7, 0]}, {"line": [10, 0]}]}
    ok, n, detail = lemma3_check(wiggle, (K.num(10), K.num(0)), K.num(1))
    assert not ok and n == 2
    ok, n, _ = lemma3_check(GOOD_PATH, (K.num(10), K.num(0)), K.num(1))
    assert ok and n == 1


def test_lemma3_arc_then_segment():
    # quarter arc around (10, 0) of radius 3 (never at distance 2), then the straight segment to τ
    path = {"start": [13, 0], "pieces": [{"arc": {"center": [10, 0], "to": [10, 3], "ccw": True}},
                                         {"line": [10, 0]}]}
    ok, n, _ = lemma3_check(path, (K.num(10), K.num(0)), K.num(1))
    assert ok and n == 1
    # a half circle around (12, 0) of radius 2: ccw it stays on the far side of τ (no crossing on the arc);
    # clockwise it passes (11, ±√3), both at distance 2 from τ
    path2 = {"start": [12, -2], "pieces": [{"arc": {"center": [12, 0], "to": [12, 2], "ccw": True}},
                                           {"line": [10, 0]}]}
    ok, n, _ = lemma3_check(path2, (K.num(10), K.num(0)), K.num(1))
    assert ok and n == 1
    path2["pieces"][0]["arc"]["ccw"] = False
    ok, n, _ = lemma3_check(path2, (K.num(10), K.num(0)), K.num(1))
    assert not ok and n == 3


def test_lemma1_clearance_hypothesis():
    near = [[(-1, -3), (1, -3), (1, -2.1), (-1, -2.1)]]  # within sqrt(5) of s_0 = (0,0), clear of the segment
    rep = check_trace(_trace([[-4, 0]], [[7, -4]], GOOD_PATH), _instance(near))
    assert any("lemma1 hypothesis clearance" in v for v in rep["violations"])
    assert rep["lemma_failures"] == []
    hit = [[(0.5, -0.5), (1.5, -0.5), (1.5, 0.5), (0.5, 0.5)]]  # on the segment: conclusion fails too
    rep = check_trace(_trace([[-4, 0]], [[7, -4]], GOOD_PATH), _instance(hit))
    assert any("lemma1 conclusion fails" in v for v in rep["violations"])
