"""The shadow profiles (planner.shadows) only drop candidate edges that are out of F: the tangent graph built with
them equals the one built without them (the unpruned accelerator decides every candidate), on random scenes and
sequences of filled goals; and every ray they call blocked comes, in exact arithmetic, closer than r to an obstacle
or than 2r to a filled goal.  Ground truth: the unpruned build, and the exact kernel's distances."""

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from amapf_verify import geometry as G
from amapf_verify.model import Instance
from amapf_verify.numbers import get_kernel
from planner.freespace import FreeSpace
from planner.geodesics import SegmentCandidates, TangentGraph
from planner.shadows import Shadows

EXACT = get_kernel("exact")




def edge_table(g):
    u, v, w, kind = g.edges
    return {(g.node_key(a), g.node_key(b), int(k)): float(x) for a, b, x, k in zip(u, v, w, kind)}


@settings(max_examples=5, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**31 - 1), st.sampled_from(["dense", "warehouse", "slanted"]))
def test_the_graph_with_shadows_equals_the_unpruned_one(bench_planner, seed, scene):
    inst = bench_planner.SCENES[scene](16, seed % 5 + 1)
    rng = np.random.default_rng(seed)
    fs = FreeSpace(get_kernel("exact"), inst)
    starts, goals = list(range(inst.m)), list(range(inst.m))
    pruned, plain = SegmentCandidates(fs, shadows=True), SegmentCandidates(fs, shadows=False)
    dropped = 0
    for step in range(3):
        a, b = TangentGraph(fs, starts, goals, candidates=pruned), TangentGraph(fs, starts, goals, candidates=plain)
        ta, tb = edge_table(a), edge_table(b)
        assert ta.keys() == tb.keys(), (sorted(set(ta) - set(tb))[:3], sorted(set(tb) - set(ta))[:3])
        assert all(ta[k] == tb[k] for k in ta)
        dropped = pruned.shadowed
        for _ in range(int(rng.integers(1, 4))):  # fills between two graphs, as in the planner
            starts.pop(int(rng.integers(len(starts))))
            fs.fill(goals.pop(int(rng.integers(len(goals)))))
    assert dropped > 0 and plain.shadowed == 0  # the shadows did prune (else this test proves nothing)


def _q(x):
    return EXACT.num(Fraction(float(x)))


def _exactly_blocked(fs, p0, p1):
    """The float segment [p0, p1], read exactly: closer than r to an obstacle (or inside one) or than 2r to a filled
    goal."""
    a, b = (_q(p0[0]), _q(p0[1])), (_q(p1[0]), _q(p1[1]))
    r2 = fs.r_sq
    for poly in fs.polygons:
        if G.point_in_polygon(EXACT, a, poly) <= 0:
            return True
        for k in range(len(poly)):
            if EXACT.cmp(G.sq_dist_segment_segment(EXACT, a, b, poly[k], poly[(k + 1) % len(poly)]), r2) < 0:
                return True
    for g in fs.filled:
        if EXACT.cmp(G.sq_dist_point_segment(EXACT, fs.goals[g], a, b), fs.four_r_sq) < 0:
            return True
    return False


def _random_instance(rng):
    """Random rectangles and triangles and an L (non-convex: triangulated), on a lattice of 1/4, and goals."""
    obstacles = []
    for _ in range(6):
        x, y = rng.integers(0, 60, size=2) / 2
        w, h = rng.integers(2, 12, size=2) / 4
        if rng.random() < 0.3:
            obstacles.append([(x, y), (x + w, y), (x, y + h)])
        else:
            obstacles.append([(x, y), (x + w, y), (x + w, y + h), (x, y + h)])
    x, y = rng.integers(0, 60, size=2) / 2
    obstacles.append([(x, y), (x + 4, y), (x + 4, y + 1), (x + 1, y + 1), (x + 1, y + 3), (x, y + 3)])
    goals = [tuple(rng.integers(0, 160, size=2) / 4) for _ in range(6)]
    def txt(points):
        return [[str(Fraction(c)) for c in v] for v in points]

    obj = {"name": "shadows", "radius": 1, "obstacles": [txt(p) for p in obstacles], "starts": txt(goals),
           "goals": txt(goals)}
    return Instance.from_json(obj)


@pytest.mark.parametrize("seed", range(4))
def test_every_ray_the_shadows_block_is_exactly_out_of_F(seed):
    rng = np.random.default_rng(seed)
    inst = _random_instance(rng)
    fs = FreeSpace(EXACT, inst)
    for g in range(3):
        fs.fill(g)
    C = np.concatenate([fs.wrap_vertices_f, fs.goals_f[:3]])
    R = np.concatenate([np.full(len(fs.wrap_vertices_f), 1.0), np.full(3, 2.0)])
    points = rng.uniform(-5, 45, size=(40, 2))
    sh = Shadows(fs, points)
    sh.sync(C, R)
    blocked = checked = 0
    # rays from the points: random directions and lengths
    ang = rng.uniform(-math.pi, math.pi, size=(40, 30))
    L = rng.uniform(0.5, 40, size=(40, 30))
    codes = np.repeat(np.arange(40), 30)
    D = np.stack([np.cos(ang.ravel()), np.sin(ang.ravel())], 1) * L.ravel()[:, None]
    hit = sh.from_points(codes, D, L.ravel())
    for k in np.nonzero(hit)[0][:60]:
        assert _exactly_blocked(fs, points[codes[k]], points[codes[k]] + D[k])
        blocked += 1
    # tangent rays from the circles, both senses
    nc = len(C)
    c = np.repeat(np.arange(nc), 40)
    phi = rng.uniform(-math.pi, math.pi, size=len(c))
    n = np.stack([np.cos(phi), np.sin(phi)], 1)
    sense = rng.integers(0, 2, size=len(c))
    u = np.where(sense[:, None] == 0, np.stack([-n[:, 1], n[:, 0]], 1), np.stack([n[:, 1], -n[:, 0]], 1))
    Lc = rng.uniform(0.5, 40, size=len(c))
    hit = sh.from_circles(c, n, u * Lc[:, None], Lc)
    t1 = C[c] + R[c][:, None] * n
    for k in np.nonzero(hit)[0][:120]:
        checked += 1
        assert _exactly_blocked(fs, t1[k], t1[k] + u[k] * Lc[k]), (k, c[k], phi[k], sense[k], Lc[k])
    assert blocked + checked > 20  # the shadows did block rays here
