"""The per-run checks' fast paths (proofs/per_run.py) against the plain exact checks they replace.

* :func:`segment_polygon_at_least` (every candidate against the bound, no minimum) says what the minimum says, in
  every kernel, ties at the bound included (ground truth: the exact kernel's ``sq_dist_segment_polygon``);
* :func:`proofs.per_run.segment_clear_of_polygon` (interval filter, exact where Undecided) says what the exact
  minimum says, on seeded random segments with rational and irrational ends;
* :class:`proofs.per_run.PolygonBoxes` skips only polygons farther than the bound;
* ``check_trace`` with every filter gives the same JSON as with none, on planned runs of the polygon families;
* a detour [E, s_i] that comes within r of a polygon is still caught, one that touches at exactly r is not.
"""

import json
import random

import pytest
from gmpy2 import mpq

import hypothesis  # noqa: F401  (first: its entry point imports our strategies)

import planner
import proofs.per_run as per_run
from amapf_verify.geometry.distances import sq_dist_segment_segment
from amapf_verify.geometry.polygons import segment_edge_at_least, segment_polygon_at_least, sq_dist_segment_polygon
from amapf_verify.numbers import get_kernel
from amapf_verify.sweep.generate import family_instance, mixed_polygon

EXACT = get_kernel("exact")
SQUARE = [(0, 0), (2, 0), (2, 2), (0, 2)]

# (a, b, bound) as text; "s" = √2/2, so (2 + s, 2 + s) is at distance exactly 1 from the corner (2, 2)
CASES = [
    (("3", "0"), ("3", "2"), "1", True),  # parallel to an edge at exactly the bound (candidates tie)
    (("3", "-1"), ("3", "3"), "1", True),
    (("29/10", "0"), ("29/10", "2"), "1", False),
    (("1", "1"), ("5", "5"), "1", False),  # starts inside
    (("1/2", "1/2"), ("3/2", "1"), "1/100", False),  # wholly inside: meets no edge, 1/2 from every edge
    (("3", "1"), ("1", "3"), "1", False),  # crosses the boundary
    (("2", "2"), ("5", "5"), "1", False),  # starts on a vertex
    (("4", "4"), ("5", "5"), "1", True),
    (("-1", "3"), ("3", "3"), "1", True),  # above the top edge at exactly 1
    (("2", "3"), ("3", "2"), "1", False),  # √2/2 from the corner
    (("3", "2"), ("3", "5"), "1", True),  # exactly 1 from the corner (2, 2)
    (("2 + sqrt(2)/2", "2 + sqrt(2)/2"), ("5", "5"), "1", True),  # irrational end at exactly 1 from the corner
    (("2 + sqrt(2)/2 - 1/1000000000", "2 + sqrt(2)/2"), ("5", "5"), "1", False),
    (("2 + sqrt(2)/2", "2 + sqrt(2)/2"), ("5", "5"), "101/100", False),
]


def _point(K, p):
    return (K.num(p[0]), K.num(p[1]))


def _plain(a, b, poly, bound):
    """The check as it was: the exact minimum against the bound."""
    return EXACT.cmp(sq_dist_segment_polygon(EXACT, a, b, poly), bound) >= 0


@pytest.mark.parametrize("kernel", ["float", "exact", "symbolic"])
@pytest.mark.parametrize("case", range(len(CASES)))
def test_segment_polygon_at_least_is_the_minimum_against_the_bound(kernel, case):
    a, b, bound, expected = CASES[case]
    ea, eb, ebound = _point(EXACT, a), _point(EXACT, b), EXACT.num(bound)
    epoly = [_point(EXACT, (str(x), str(y))) for x, y in SQUARE]
    assert _plain(ea, eb, epoly, ebound) is expected  # the hand-derived verdict, from the exact minimum
    K = get_kernel(kernel)
    if kernel == "float" and "sqrt" in a[0] + a[1]:
        pytest.skip("ties at irrational points are below the float kernel's resolution")
    poly = [_point(K, (str(x), str(y))) for x, y in SQUARE]
    assert segment_polygon_at_least(K, _point(K, a), _point(K, b), poly, K.num(bound)) is expected


def _random_case(rng):
    kind = rng.choice(("triangle", "rotated", "L"))
    poly = mixed_polygon(kind, (mpq(rng.randint(-4, 4), 4), mpq(rng.randint(-4, 4), 4)), mpq(rng.randint(2, 8), 8))

    def coord():
        q = mpq(rng.randint(-40, 40), 10)
        if rng.random() < 0.4:  # an irrational coordinate (a junction or an entry point is one)
            return q + EXACT.sqrt(mpq(rng.choice((2, 3, 5, 7)))) * mpq(rng.randint(-5, 5), 7)
        return q

    a, b = (coord(), coord()), (coord(), coord())
    return a, b, poly, mpq(rng.choice((1, 4, 5)), rng.choice((1, 4)))


def test_the_filtered_polygon_test_agrees_with_the_exact_minimum():
    rng = random.Random("per-run segment_clear_of_polygon")
    before = dict(per_run.FILTER_STATS)
    cases = [_random_case(rng) for _ in range(300)]
    # ties at the bound, which the interval filter cannot decide: the exact fallback must answer
    sq = [_point(EXACT, (str(x), str(y))) for x, y in SQUARE]
    cases += [(_point(EXACT, a), _point(EXACT, b), sq, EXACT.num(bound)) for a, b, bound, _ in CASES]
    verdicts = [per_run.segment_clear_of_polygon(a, b, poly, bound) for a, b, poly, bound in cases]
    assert verdicts == [_plain(a, b, poly, bound) for a, b, poly, bound in cases]
    assert 30 < sum(verdicts) < len(verdicts) - 30  # both verdicts occur
    stats = {k: per_run.FILTER_STATS[k] - before[k] for k in before}
    assert stats["edges_filtered"] > 0 and stats["edges_exact"] > 0  # both paths taken


def test_segment_edge_at_least_is_the_edge_minimum_against_the_bound():
    rng = random.Random("per-run segment_edge_at_least")
    verdicts = []
    for _ in range(300):
        a, b, poly, bound = _random_case(rng)
        c, d = poly[0], poly[1]
        expected = EXACT.cmp(sq_dist_segment_segment(EXACT, a, b, c, d), bound) >= 0
        verdicts.append(expected)
        assert segment_edge_at_least(EXACT, a, b, c, d, bound) is expected
        assert segment_edge_at_least(EXACT, c, d, a, b, bound) is expected
    assert 30 < sum(verdicts) < len(verdicts) - 30
    # one candidate alone below the bound — a = (0, 0) a quarter above the long [c, d] — in each of the four places
    q = mpq
    a, b, c, d = (q(0), q(0)), (q(0), q(10)), (q(-10), q(-1, 2)), (q(10), q(-1, 2))
    for P, Q, R, S in ((a, b, c, d), (b, a, c, d), (c, d, a, b), (c, d, b, a)):
        assert EXACT.cmp(sq_dist_segment_segment(EXACT, P, Q, R, S), 1) < 0
        assert segment_edge_at_least(EXACT, P, Q, R, S, q(1)) is False
    assert segment_edge_at_least(EXACT, (q(0), q(1)), (q(3), q(1)), (q(1), q(0)), (q(2), q(0)), q(1)) is True
    assert segment_edge_at_least(EXACT, (q(0), q(0)), (q(3), q(3)), (q(0), q(3)), (q(3), q(0)), q(1)) is False


def test_the_boxes_skip_only_polygons_farther_than_the_bound():
    rng = random.Random("per-run PolygonBoxes")
    polys = [mixed_polygon(rng.choice(("triangle", "rotated", "L")),
                           (mpq(rng.randint(-80, 80), 4), mpq(rng.randint(-80, 80), 4)), mpq(rng.randint(2, 8), 8))
             for _ in range(40)]
    boxes = per_run.PolygonBoxes(polys)
    skipped = 0
    for _ in range(60):
        a, b, _, bound = _random_case(rng)
        a = (a[0] * 4, a[1] * 4)
        near = boxes.near(a, b, bound)
        assert near == sorted(near)
        for k in set(range(len(polys))) - set(near):
            assert EXACT.cmp(sq_dist_segment_polygon(EXACT, a, b, polys[k]), bound) > 0
            skipped += 1
    assert skipped > 100
    # a box exactly √bound away is kept (touching closed boxes), and a polygon at exactly the bound is not lost
    square = [(mpq(x), mpq(y)) for x, y in SQUARE]
    assert per_run.PolygonBoxes([square]).near((mpq(3), mpq(1)), (mpq(3), mpq(5)), mpq(1)) == [0]


def _plain_check_trace(monkeypatch, trace, instance):
    """check_trace with every filter off: each polygon, goal and standing agent decided exactly."""
    with monkeypatch.context() as mp:
        mp.setattr(per_run.PolygonBoxes, "near", lambda self, a, b, bound: list(range(self.n)))
        mp.setattr(per_run, "segment_clear_of_polygon", _plain)
        mp.setattr(per_run, "clearly_far", lambda *args: False)
        mp.setattr(per_run, "polygon_clearly_clear", lambda *args: False)
        return per_run.check_trace(trace, instance)


@pytest.mark.parametrize("family, m, obstacles, seed", [("wrap-tiles-corners", 4, 0, 1), ("wrap-tiles", 10, 2, 0),
                                                        ("wrap-tiles-corners", 8, 3, 2)])
def test_check_trace_with_filters_equals_the_plain_exact_check(monkeypatch, family, m, obstacles, seed):
    inst = family_instance(family, m, "2sqrt2", "sqrt5", obstacles, seed)
    assert inst.obstacles
    res = planner.plan(inst, "last-exit", "exact", trace=True, check=False, progress=False, raise_errors=True)
    fast = per_run.check_trace(res.trace, inst.to_json())
    assert fast["checked"]["lemma1"] > 0
    assert json.dumps(fast, sort_keys=True) == json.dumps(_plain_check_trace(monkeypatch, res.trace, inst.to_json()),
                                                          sort_keys=True)


def _lemma5_trace():
    """A last-exit "6b" move whose Lemma 5 hypotheses hold: τ = A = (0,0), E = (2,0), P = (3/2,0), C = (5/2,3/2)
    (|CP|² = 13/4, |AC|² = 17/2 ≥ 8, |EC|² = 5/2); the detour [E, C] passes exactly 1 from (2, −1)."""
    C = ["5/2", "3/2"]
    trace = {"format": "amapf-verify-trace/1", "algorithm": "last-exit", "kernel": "exact", "radius": 1,
             "paths": [{"start": [5, 0], "pieces": [{"line": [0, 0]}]}],
             "iterations": [{"index": 0, "branch": "6b", "blocker": 1, "junction": ["3/2", 0],
                             "standalone_agent": 0, "standalone_goal": 0,
                             "assignment": [{"agent": 0, "goal": 0, "path": 0}], "filled_goals": [],
                             "move": {"agent": 1, "goal": 0, "path": 0}, "lemma2": None, "lemma3": None,
                             "lemma4": None, "lemma5": {"A": [0, 0], "E": [2, 0], "P": ["3/2", 0], "C": C},
                             "standing": [[9, 9]]}]}
    return trace, {"radius": 1, "starts": [[5, 0], C, [9, 9]], "goals": [[0, 0], [-9, 9]]}


@pytest.mark.parametrize("tip_y, fails", [("-1", False), ("-999999999/1000000000", True)])
def test_a_detour_within_r_of_a_polygon_is_caught(monkeypatch, tip_y, fails):
    trace, instance = _lemma5_trace()
    far = [["-30", "-30"], ["-29", "-30"], ["-29", "-29"]]  # skipped by its box
    instance["obstacles"] = [far, [["3/2", "-2"], ["5/2", "-2"], ["2", tip_y]]]  # tip 1 (or just under) below E
    rep = per_run.check_trace(trace, instance)
    detour = [v for v in rep["lemma_failures"] if "lemma1 conclusion fails for the detour" in v]
    assert bool(detour) is fails
    assert rep == _plain_check_trace(monkeypatch, trace, instance)


@pytest.mark.parametrize("goal, fails", [(["9/2", "-1"], False), (["3", "1/2"], True)])
def test_a_filled_goal_within_2r_of_the_detour_is_caught(monkeypatch, goal, fails):
    trace, instance = _lemma5_trace()
    instance["goals"].append(goal)
    trace["iterations"][0]["filled_goals"] = [2]
    rep = per_run.check_trace(trace, instance)
    detour = [v for v in rep["violations"] if "lemma1 conclusion fails for the detour" in v]
    assert bool(detour) is fails  # the hypothesis |s_i − g| ≥ 2√2 r fails too: a violation, not a lemma failure
    assert rep == _plain_check_trace(monkeypatch, trace, instance)


# √(2 + √3)·√(2 + √3) − √3 = 2: a shared-radical parse folds the product (one √ node), a plain parse does not
E_TEXT = "sqrt(2 + sqrt(3))*sqrt(2 + sqrt(3)) - sqrt(3)"


def test_the_shared_radical_parse_is_the_same_number_with_fewer_radicals():
    plain, shared = EXACT.num(E_TEXT), per_run._num(E_TEXT)
    assert EXACT.sign(plain - shared) == 0 and EXACT.sign(shared - 2) == 0
    assert len(shared.radicals) < len(plain.radicals)
    assert EXACT.to_str(shared) != EXACT.to_str(plain)  # why messages print a plain parse (next test)


def test_messages_print_the_points_as_a_plain_parse_does():
    trace, instance = _lemma5_trace()
    trace["iterations"][0]["lemma5"]["E"] = [E_TEXT, "0"]  # (2, 0), as before
    trace["iterations"][0]["lemma5"]["C"] = ["3/2", "-2"]  # |AC|² = 25/4 < 8: a hypothesis fails
    rep = per_run.check_trace(trace, instance)
    text = "\n".join(rep["violations"])
    assert "lemma5 hypothesis |AC| >= 2sqrt(2)r fails" in text
    assert f"E={EXACT.to_str(EXACT.num(E_TEXT))},0 C=3/2,-2" in text
