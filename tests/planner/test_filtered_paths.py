"""The assigned paths' F test through the interval filter (issue 22 item 2): every verdict equals the exact test's.

Ground truth: :meth:`FreeSpace.piece_in_free_space` without a filter piece in the exact kernel (every decision exact), and whole plans
with the filter switched off (``geodesics.FILTERED_F_TEST = False``)."""

import json
import random

import pytest

from amapf_verify import geometry as G
from amapf_verify.geometry.predicates import vadd, vscale, vsub
from amapf_verify.model import Instance, embedded
from amapf_verify.numbers import get_kernel
from amapf_verify.numbers.interval_filter import of_kernel_number
from planner import geodesics, plan
from planner.freespace import FreeSpace, PieceFacts
from planner.paths import arc, segment

E = get_kernel("exact")


# ----- single pieces against the exact test -----------------------------------------------------------------------
SQUARE = [[0, 0], [4, 0], [4, 3], [0, 3]]


def _fs(filled_goals=()):
    """A rectangle [0, 4] × [0, 3], walls at [−10, 14]², r = 1, goals to fill at the given points."""
    goals = [list(g) for g in filled_goals] or [[12, 12]]
    inst = Instance.from_json({"radius": 1, "obstacles": [SQUARE], "starts": [[-8, -8]] * len(goals),
                               "goals": goals, "bounds": [[-10, -10], [14, 14]]})
    fs = FreeSpace(E, inst)
    for g in range(len(filled_goals)):
        fs.fill(g)
    return fs


def _filter_pt(p):
    return (of_kernel_number(E, p[0]), of_kernel_number(E, p[1]))


def _both(fs, piece, facts):
    """(exact verdict, filtered verdict) of one piece, each on a fresh verdict cache."""
    fs._verdicts.clear()
    exact = fs.piece_in_free_space(piece)
    fs._verdicts.clear()
    if isinstance(piece, G.Arc):
        fpiece = G.Arc(piece.center, _filter_pt(piece.start), _filter_pt(piece.end), piece.ccw,
                       radius_sq=piece.radius * piece.radius, radius=piece.radius, shadow=piece.shadow)
    else:
        fpiece = G.Segment(_filter_pt(piece.start), _filter_pt(piece.end), piece.shadow)
    return exact, fs.piece_in_free_space(piece, filter_piece=fpiece, facts=facts)


def _tangent_segment(p, c, rho, which):
    """[p, T] with T the exact tangent point from p on the circle (c, rho)."""
    t = G.tangents_point_circle(E, p, c, rho)[which]
    return segment(E, p, t), t


def _q(x, y):
    return (E.num(x), E.num(y))


@pytest.mark.parametrize("seed", range(6))
def test_tangent_segments_at_the_wrapped_vertex_agree_with_the_exact_test(seed):
    """Segments from random points tangent to the corner circles (distance exactly r from the corner, which the
    exact test decides by a tie), with and without the construction facts."""
    fs = _fs()
    rng = random.Random(seed)
    one = E.num(1)
    seen = {None: 0, "bad": 0}
    for _ in range(12):
        p = _q(f"{rng.randint(-90, 130)}/10", f"{rng.randint(-90, 130)}/10")
        if G.point_in_polygon(E, p, [tuple(map(E.num, v)) for v in SQUARE]) <= 0:
            continue
        for v in SQUARE:
            c = (E.num(v[0]), E.num(v[1]))
            if E.cmp(G.squared_distance(E, p, c), 1) <= 0:
                continue
            for which in (0, 1):
                piece, t = _tangent_segment(p, c, one, which)
                for facts in (PieceFacts(tangent_centre=(None, c), tangent_radius_sq=(None, one)), PieceFacts()):
                    exact, filtered = _both(fs, piece, facts)
                    assert exact == filtered, (p, v, which)
                    seen[None if exact is None else "bad"] += 1
    assert seen[None] and seen["bad"]  # both verdicts occur


def test_the_path_along_an_edge_at_exactly_r_is_in_f():
    """The outer bitangent of the circles round (0, 3) and (4, 3): the offset edge y = 4, at exactly r from the
    edge; its ends are exactly at the corners' "behind" bounds ((X − v)·(w − v) = 0)."""
    fs = _fs()
    one = E.num(1)
    v, w = _q(0, 3), _q(4, 3)
    outer = [b for b in G.bitangents(E, v, one, w, one) if b[2] == "outer"]
    for t1, t2, _ in outer:
        piece = segment(E, t1, t2)
        for facts in (PieceFacts(tangent_centre=(v, w), tangent_radius_sq=(one, one), ortho=(w, v)), PieceFacts()):
            exact, filtered = _both(fs, piece, facts)
            assert exact == filtered
    assert _both(fs, segment(E, *outer[0][:2]), PieceFacts())[0] is None  # (the one above y = 3)
    # an arc round (4, 3) from the end of the top bitangent to the start of the right one: in F, both ends tie
    top = next(b for b in outer if E.sign(b[0][1] - 3) > 0)
    right = next(b for b in G.bitangents(E, w, one, _q(4, 0), one) if b[2] == "outer" and E.sign(b[0][0] - 4) > 0)
    a = arc(E, w, top[1], right[0], False, one)
    exact, filtered = _both(fs, a, PieceFacts(arc_centre=w, radius_sq=one, ortho=(v, _q(4, 0))))
    assert exact is None and filtered is None
    exact, filtered = _both(fs, a, PieceFacts(arc_centre=w, radius_sq=one))
    assert exact is None and filtered is None
    # the same arc taken the long way round (ccw) passes through the rectangle's corner region: rejected by both
    b = arc(E, w, top[1], right[0], True, one)
    exact, filtered = _both(fs, b, PieceFacts(arc_centre=w, radius_sq=one, ortho=(v, _q(4, 0))))
    assert exact is not None and exact == filtered


@pytest.mark.parametrize("offset", ["0", "1/1000000000000", "-1/1000000000000", "1/10", "-1/10"])
def test_contacts_at_exactly_2r_from_a_filled_goal_and_near_them(offset):
    """A segment passing a filled goal at 2r + offset (a contact at exactly 2r when offset = 0: a tie the filter
    cannot decide and leaves to the exact test), and segments tangent to the goal's 2r circle at an end (exactly 2r by
    construction)."""
    goal = _q(8, 8)
    fs = _fs([(8, 8)])
    # slanted, its foot (8 + h, 8 + h) at 2 + offset from the goal, h = (2 + offset)/√2 irrational
    h = (E.num(2) + E.num(offset)) / E.sqrt(E.num(2))
    three = E.num(3)
    seg = segment(E, (goal[0] + h - three, goal[1] + h + three), (goal[0] + h + three, goal[1] + h - three))
    before = dict(fs.decisions)
    exact, filtered = _both(fs, seg, PieceFacts())
    assert exact == filtered
    assert (exact is None) == (E.sign(E.num(offset)) >= 0)
    if offset == "0":
        assert fs.decisions["exact"] > before["exact"]  # the tie went exact
    # tangent from a point to the goal's 2r circle: the construction fact settles the goal, the verdicts agree
    two = E.num(2)
    piece, t = _tangent_segment(_q(13, 3), goal, two, 0)
    exact, filtered = _both(fs, piece, PieceFacts(tangent_centre=(None, goal), tangent_radius_sq=(None, two * two)))
    assert exact is None and filtered is None
    # the arc on the goal's circle: exactly 2r from it by construction
    t2 = G.tangents_point_circle(E, _q(13, 13), goal, two)[1]
    on = arc(E, goal, t, t2, True, two)
    exact, filtered = _both(fs, on, PieceFacts(arc_centre=goal, radius_sq=two * two))
    assert exact == filtered


def test_near_tangent_perturbations_agree_with_the_exact_test():
    """Segments 10⁻¹⁵ … 10⁻³ off the tangent to a corner circle, on both sides, and walls passed at r ± ε."""
    fs = _fs()
    rng = random.Random(3)
    for k in range(40):
        eps = E.num(f"{rng.choice([-1, 1])}/{10 ** rng.randint(3, 15)}")
        p = _q(f"{rng.randint(60, 120)}/10", f"{rng.randint(-80, 100)}/10")
        c = _q(4, 3)
        t = G.tangents_point_circle(E, p, c, E.num(1))[k % 2]
        # push the tangent point radially by eps: inside the circle (eps < 0) the segment comes nearer than r
        u = vsub(t, c)
        t_eps = vadd(t, vscale(eps, u))
        exact, filtered = _both(fs, segment(E, p, t_eps), PieceFacts())
        assert exact == filtered
    for eps in ("0", "1/10000000000000", "-1/10000000000000"):
        x = E.num(-9) + E.num(eps)  # the wall's offset line is x = −9
        exact, filtered = _both(fs, segment(E, (x, E.num(-5)), (x, E.num(5))), PieceFacts())
        assert exact == filtered and ((exact is None) == (E.sign(E.num(eps)) >= 0))


# ----- pieces of a real tangent graph -------------------------------------------------------------------------
def _graph_pieces(g, rng, n):
    """Up to n random edges of the graph as (exact piece, filter piece, construction facts), each arc also taken
    the other way round (through the obstacle it wraps, or round the goal): the pieces ``exact_path`` tests."""
    u, v = g.edges[0], g.edges[1]
    for j in rng.sample(range(len(u)), min(n, len(u))):
        a, b = int(u[j]), int(v[j])
        pa, pb = g.exact_point(a), g.exact_point(b)
        if G.points_equal(g.K, pa, pb):
            continue
        ca, cb = g.circle_of(a), g.circle_of(b)
        if ca >= 0 and ca == cb:
            c, rho = g.exact_circle(ca)
            pieces = [arc(g.K, c, pa, pb, ccw, rho) for ccw in (g.node_s[a] == 0, g.node_s[a] != 0)]
        else:
            pieces = [segment(g.K, pa, pb)]
        for piece in pieces:
            fpiece, facts = g._filter_piece(a, b, g.filter_point(a), g.filter_point(b), piece)
            yield piece, fpiece, facts


@pytest.mark.parametrize("name", ["warehouse", "corridor", "mixed_shapes", "movingai_rooms"])
def test_filtered_and_direct_verdicts_agree_on_a_real_graphs_pieces(exact_kernel, name):
    """The F test with the filter piece (facts, interval filter, exact fallback) and without it (every decision
    exact) give the same verdict, reason string included, on random pieces of the scene's tangent graph, with half
    the goals filled after the graph was built (so that filled goals reject some), and each arc also the long way."""
    from collections import Counter

    from planner.geodesics import TangentGraph

    inst = embedded.load(name)
    fs = FreeSpace(exact_kernel, inst)
    rng = random.Random(11)
    g = TangentGraph(fs, range(inst.m), range(inst.m))
    for goal in rng.sample(range(inst.m), inst.m // 2):
        fs.fill(goal)
    seen = Counter()
    for piece, fpiece, facts in _graph_pieces(g, rng, 150):
        fs._verdicts.clear()
        direct = fs.piece_in_free_space(piece)
        fs._verdicts.clear()
        assert fs.piece_in_free_space(piece, filter_piece=fpiece, facts=facts) == direct, (piece, direct)
        seen[None if direct is None else direct.split(" ")[2] if direct.startswith("closer") else direct] += 1
    assert seen[None] and seen["r"] and seen["2r"], seen  # in F, near an obstacle, near a filled goal
    assert fs.decisions["construction"] > 0  # the facts took part


# ----- whole plans, every kernel --------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["warehouse", "corridor", "filled_goal_wrap", "fig3_step6b"])
def test_plans_are_those_of_the_unfiltered_test(kernel, name, monkeypatch):
    """The filtered F test changes no decision: the same plan, trace and counters as with every decision exact;
    the float kernel is untouched (no filter, no decision counters)."""
    inst = embedded.load(name)
    on = plan(inst, "relaxed", kernel.name, progress=False)
    monkeypatch.setattr(geodesics, "FILTERED_F_TEST", False)
    off = plan(inst, "relaxed", kernel.name, progress=False)
    assert on.solved and off.solved
    assert json.dumps(on.plan.to_json(kernel.name)) == json.dumps(off.plan.to_json(kernel.name))
    assert json.dumps(on.trace, sort_keys=True) == json.dumps(off.trace, sort_keys=True)
    base = {k: v for k, v in on.counters.items() if not k.startswith("path_decisions")}
    assert base == off.counters
    if kernel.exact:
        total = on.counters["path_decisions"]
        assert total > 0 and 0 <= on.counters["path_decisions_exact"] <= total
        assert on.counters["path_decisions_construction"] + on.counters["path_decisions_exact"] <= total
    else:
        assert "path_decisions" not in on.counters


def test_one_bitangent_is_geometrys_bitangent_to_the_letter(exact_kernel):
    """The planner makes only the bitangent a path uses (geodesics._one_bitangent): the same numbers, written the
    same (the plan's text), as geometry.bitangents' entry."""
    K = exact_kernel
    rng = random.Random(5)
    for _ in range(6):
        c1 = (K.num(f"{rng.randint(-40, 40)}/10"), K.num(f"{rng.randint(-40, 40)}/10"))
        c2 = (c1[0] + K.num(rng.randint(5, 9)), c1[1] + K.num(f"{rng.randint(-30, 30)}/7"))
        for r1, r2 in ((K.num(1), K.num(1)), (K.num(1), K.num(2)), (K.num(2), K.num(1))):
            every = G.bitangents(K, c1, r1, c2, r2)
            for which in range(4):
                want = [b for b in every if b[2] == ("outer" if which < 2 else "inner")][which % 2][:2]
                got = geodesics._one_bitangent(K, c1, r1, c2, r2, which)
                assert [K.to_str(x) for p in got for x in p] == [K.to_str(x) for p in want for x in p]
