"""True geodesics: segments, arcs of radius r round convex obstacle vertices, arcs of radius 2r round filled goals.
Ground truth: closed forms evaluated by sympy, exact tangency checked in the exact kernels."""

import math

import pytest
import sympy

from amapf_verify import geometry as G
from amapf_verify.model import Instance
from planner.freespace import FreeSpace
from planner.geodesics import TangentGraph
from amapf_verify.geometry import Arc, Segment


def geodesic(kernel, inst, start=0, goal=0, fill=()):
    fs = FreeSpace(kernel, inst)
    for g in fill:
        fs.fill(g)
    starts = [start]
    goals = [goal]
    g = TangentGraph(fs, starts, goals)
    length = g.lengths([0], [0])[0, 0]
    return g.exact_path(g.node_sequence(0, 0, length), start, goal), length


def test_obstacle_free_geodesic_is_the_segment(kernel):
    inst = Instance.from_json({"starts": [[0, 0]], "goals": [[3, 4]]})
    path, length = geodesic(kernel, inst)
    assert len(path.pieces) == 1 and isinstance(path.pieces[0], Segment)
    assert length == pytest.approx(5.0, abs=1e-12)


def test_square_obstacle_wraps_two_vertex_circles(kernel):
    """s = (−5, 0), g = (5, 0), obstacle [−1, 1]²: tangent (length 4) to the circle round (−1, ±1), an arc of
    acos(15/17), the offset edge (length 2), and the mirror image: 10 + 2·acos(15/17)."""
    inst = Instance.from_json({"starts": [[-5, 0]], "goals": [[5, 0]],
                               "obstacles": [[[-1, -1], [1, -1], [1, 1], [-1, 1]]]})
    path, length = geodesic(kernel, inst)
    truth = float(10 + 2 * sympy.acos(sympy.Rational(15, 17)))
    assert length == pytest.approx(truth, rel=1e-12)
    assert path.length == pytest.approx(truth, rel=1e-12)
    kinds = [type(p).__name__ for p in path.pieces]
    assert kinds == ["Segment", "Arc", "Segment", "Arc", "Segment"]
    first = path.pieces[0].end  # the tangent point (−25/17, ±32/17)
    K = kernel
    assert K.cmp(first[0], K.num("-25/17")) == 0
    assert K.cmp(first[1] * first[1], K.num("1024/289")) == 0


def test_joints_are_tangent_exactly(exact_kernel):
    """Geodesics are C¹: at every segment–arc joint the segment is perpendicular to the radius (exact zero)."""
    K = exact_kernel
    inst = Instance.from_json({"starts": [["-5", "1/3"]], "goals": [[5, "-2/7"]],
                               "obstacles": [[[-1, -1], [1, -1], [2, 1], [-1, 1]]]})
    path, _ = geodesic(K, inst)
    arcs = [p for p in path.pieces if isinstance(p, Arc)]
    assert arcs
    for a, b in zip(path.pieces, path.pieces[1:]):
        if isinstance(a, Segment) and isinstance(b, Arc):
            d = (a.end[0] - a.start[0], a.end[1] - a.start[1])
            assert K.sign(G.dot(d, (b.start[0] - b.center[0], b.start[1] - b.center[1]))) == 0
        if isinstance(a, Arc) and isinstance(b, Segment):
            d = (b.end[0] - b.start[0], b.end[1] - b.start[1])
            assert K.sign(G.dot(d, (a.end[0] - a.center[0], a.end[1] - a.center[1]))) == 0


def test_filled_goal_is_wrapped_at_radius_2r(kernel):
    """A filled goal at the origin between (−6, 0) and (6, 0): 2·√32 + 2·2·acos(√32/6)."""
    inst = Instance.from_json({"starts": [[-6, 0], [0, 20]], "goals": [[6, 0], [0, 0]]})
    path, length = geodesic(kernel, inst, start=0, goal=0, fill=[1])
    truth = float(2 * sympy.sqrt(32) + 4 * sympy.acos(sympy.sqrt(32) / 6))
    assert length == pytest.approx(truth, rel=1e-12)
    arcs = [p for p in path.pieces if isinstance(p, Arc)]
    assert len(arcs) == 1
    assert kernel.cmp(arcs[0].radius, kernel.num(2)) == 0
    assert arcs[0].shadow.length() == pytest.approx(4 * math.acos(math.sqrt(32) / 6), rel=1e-12)


def test_radius_scales_everything():
    from amapf_verify.numbers import get_kernel

    K = get_kernel("exact")
    inst = Instance.from_json({"radius": "1/2", "starts": [["-5/2", 0]], "goals": [["5/2", 0]],
                               "obstacles": [[["-1/2", "-1/2"], ["1/2", "-1/2"], ["1/2", "1/2"], ["-1/2", "1/2"]]]})
    _, length = geodesic(K, inst)
    assert length == pytest.approx(float(5 + sympy.acos(sympy.Rational(15, 17))), rel=1e-12)


def test_walls_are_respected(kernel):
    """A box wall 1.5 from the segment's line: the centre may not come closer than r to it (the straight
    segment stays, at distance 1.5 ≥ r); a wall at 0.9 makes the instance's straight line infeasible and no
    path exists."""
    ok = Instance.from_json({"starts": [[0, 0]], "goals": [[10, 0]], "bounds": [[-5, "-3/2"], [15, 5]]})
    path, length = geodesic(kernel, ok)
    assert length == pytest.approx(10.0)
    bad = Instance.from_json({"starts": [[0, 0]], "goals": [[10, 0]], "bounds": [[-5, "-9/10"], [15, 5]]})
    fs = FreeSpace(kernel, bad)
    g = TangentGraph(fs, [0], [0])
    assert math.isinf(g.lengths([0], [0])[0, 0])


def test_an_edge_the_accelerator_admits_but_the_exact_check_rejects_is_banned(exact_kernel):
    """A filled goal 10⁻¹² nearer than 2r to the straight segment: the float accelerator (slack 10⁻⁹ of the
    scale) admits the segment, the exact check rejects it, and the rebuilt graph without it wraps the disc."""
    from planner.geodesics import EdgeRejected

    K = exact_kernel
    inst = Instance.from_json({"starts": [[0, 0], [5, 40]], "goals": [[10, 0], [5, "1.999999999999"]]})
    fs = FreeSpace(K, inst)
    fs.fill(1)
    g = TangentGraph(fs, [0], [0])
    length = g.lengths([0], [0])[0, 0]
    assert length == pytest.approx(10.0)  # the accelerator let the segment through
    with pytest.raises(EdgeRejected) as exc:
        g.exact_path(g.node_sequence(0, 0, length), 0, 0)
    assert "filled goal 1" in exc.value.reason
    g2 = TangentGraph(fs, [0], [0], banned=frozenset([exc.value.key]))
    length2 = g2.lengths([0], [0])[0, 0]
    path = g2.exact_path(g2.node_sequence(0, 0, length2), 0, 0)
    assert length2 >= 10.0 and any(isinstance(p, Arc) for p in path.pieces)
    for pc in path.pieces:
        assert fs.piece_in_free_space(pc) is None


def test_every_tangent_node_is_one_a_geodesic_can_use():
    """Only nodes a geodesic can use: each tangent-point node is entered or left along a segment (a terminal's
    tangent or a bitangent) — a terminal's tangent point has the one sense of travel a path has there, so no node
    only passes along its circle — and the lengths do not depend on it: every start–goal length is at least the
    straight distance and the graph reaches every goal in this connected scene."""
    import numpy as np

    from amapf_verify.numbers import get_kernel

    inst = Instance.from_json({
        "starts": [[0, 0], [0, 12], [14, 1]], "goals": [[14, 12], [7, 6], [0, 6]], "radius": "1/2",
        "obstacles": [[[3, 2], [5, 2], [5, 9], [3, 9]], [[9, 3], [11, 3], [10, 10]],
                      [[6, 10], [8, 10], [8, 11], [7, 11], [7, 13], [6, 13]]],
        "bounds": [[-2, -2], [16, 15]]})
    fs = FreeSpace(get_kernel("float"), inst)
    g = TangentGraph(fs, [0, 1, 2], [0, 1, 2])
    u, v, _, kind = g.edges
    seg = kind == 0
    carried = np.zeros(g.N, dtype=bool)
    carried[u[seg]] = True
    carried[v[seg]] = True
    assert carried[g.nT:].all()
    assert g.N - g.nT < 2 * g.nP  # some senses were left out
    D = g.lengths([0, 1, 2], [0, 1, 2])
    T = np.array([[float(x), float(y)] for x, y in inst.starts]), np.array([[float(x), float(y)] for x, y in inst.goals])
    straight = np.hypot(*(T[0][:, None, :] - T[1][None, :, :]).transpose(2, 0, 1))
    assert np.isfinite(D).all() and (D >= straight - 1e-9).all()


def test_lengths_forwards_backwards_and_within_a_limit_agree():
    """Dijkstra from the goals (columns) and from the starts (rows) give the same matrix; a limit keeps exactly the
    lengths at most the limit."""
    import numpy as np

    from amapf_verify.numbers import get_kernel

    inst = Instance.from_json({"starts": [[0, 0], [0, 8], [9, 1]], "goals": [[9, 8], [4, 4], [0, 4]],
                               "obstacles": [[[2, 1], [3, 1], [3, 6], [2, 6]], [[5, 2], [7, 2], [6, 7]]]})
    g = TangentGraph(FreeSpace(get_kernel("float"), inst), [0, 1, 2], [0, 1, 2])
    D = g.lengths([0, 1, 2], [0, 1, 2])
    assert np.allclose(g.from_starts([0, 1, 2], [0, 1, 2]), D, rtol=0, atol=1e-9)
    limit = float(np.median(D))
    assert np.array_equal(np.isfinite(g.lengths([0, 1, 2], [0, 1, 2], limit=limit)), D <= limit)
    assert np.array_equal(np.isfinite(g.from_starts([0, 1, 2], [0, 1, 2], limit=limit)), D <= limit)


def test_admission_cut_into_chunks_gives_every_segment_its_own_verdict(monkeypatch):
    """``FreeSpace.admit_segments`` cuts a large request into calls of ``ADMIT_CHUNK`` segments (memory): the mask
    is the uncut one, with per-segment slacks and own goals carried into each chunk."""
    import numpy as np

    import planner.freespace as F
    from amapf_verify.numbers import get_kernel

    inst = Instance.from_json({"starts": [[-6, 0], [6, 6]], "goals": [[6, 0], [-6, 6]],
                               "obstacles": [[[-1, -1], [1, -1], [1, 1], [-1, 1]], [[3, 3], [4, 3], [3, 4]]]})
    fs = F.FreeSpace(get_kernel("exact"), inst)
    fs.fill(0)
    rng = np.random.default_rng(5)
    A, B = rng.uniform(-8, 8, (500, 2)), rng.uniform(-8, 8, (500, 2))
    slack, own = rng.uniform(0, 0.01, 500), rng.choice([-1, 0], 500)
    whole = [fs.admit_segments(A, B), fs.admit_segments(A, B, slack, own)]
    assert 0 < whole[0].sum() < len(A)  # both verdicts occur
    monkeypatch.setattr(F, "ADMIT_CHUNK", 7)
    assert np.array_equal(fs.admit_segments(A, B), whole[0])
    assert np.array_equal(fs.admit_segments(A, B, slack, own), whole[1])


def test_direct_pairs_in_row_blocks_are_the_whole_matrix_s(monkeypatch):
    """The m² start → goal candidates are admitted in blocks of rows (``geodesics.BATCH`` pairs, memory): the kept
    pairs, their order and their ids are those of one block."""
    import numpy as np

    import planner.geodesics as GD
    from amapf_verify.numbers import get_kernel

    rng = np.random.default_rng(3)
    pts = [[float(x), float(y)] for x, y in rng.uniform(-20, 20, (12, 2))]
    pts = [p for p in pts if max(abs(p[0]), abs(p[1])) > 4][:10]
    inst = Instance.from_json({"starts": pts[:5], "goals": pts[5:10],
                               "obstacles": [[[-3, -3], [3, -3], [3, 3], [-3, 3]]]})

    def direct():
        sc = GD.SegmentCandidates(FreeSpace(get_kernel("exact"), inst))
        sc.update(range(5), range(5))
        return {k: v.tolist() for k, v in sc.direct.items()}

    whole = direct()
    assert 0 < len(whole["s"]) < 25  # the square blocks some pairs, not all
    monkeypatch.setattr(GD, "BATCH", 7)  # one row of 5 goals per block
    assert direct() == whole
