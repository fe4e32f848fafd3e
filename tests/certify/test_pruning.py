"""The certifier measures only what is near (clearance: piece–edge pairs a spatial index keeps; agent gaps: the
standing agents near a move's box) — the certificate must be the one measuring everything would give: the same
violations and the same minima, at the same place, also when nothing is near (then it measures everything)."""

import pytest

from amapf_verify import geometry as G
from amapf_verify.certify import certify, clearance, sequential
from amapf_verify.numbers import get_kernel

from .helpers import arc, instance, line, move, plan


def square(x, y, side=1):
    return [(x, y), (x + side, y), (x + side, y + side), (x, y + side)]


def ladder(n=6, far_obstacle=True, squeeze=0):
    """n agents at (4i, 0) going up to (4i, 6) — half straight, half by an arc — past squares between their lanes
    (ties everywhere: every lane 1.5 from two squares, every neighbour 4 apart); ``squeeze`` moves the squares that
    much towards the lanes on their left (a violation beyond 0.5)."""
    sq = [square(4 * i + 1.5 - squeeze, 1) for i in range(n - 1)]
    obstacles = sq + ([square(200, 200)] if far_obstacle else [])
    starts = [(4 * i, 0) for i in range(n)]
    goals = [(4 * i, 6) for i in range(n)]
    moves = []
    for i in range(n):
        pieces = [line(4 * i, 6)] if i % 2 else [line(4 * i, 3), arc(4 * i, 4.5, 4 * i, 6, ccw=True)]
        moves.append(move(i, i, (4 * i, 0), pieces))
    return instance(starts, goals, obstacles), plan(moves)


def without_counts(cert):
    out = cert.to_json()
    out.pop("counts")
    return out


@pytest.mark.parametrize("squeeze", [0, 0.75])
def test_pruned_certificate_is_the_full_one(kernel, squeeze, monkeypatch):
    inst, p = ladder(squeeze=squeeze)
    pruned = without_counts(certify(inst, p, kernel=kernel))
    monkeypatch.setattr(clearance, "PRUNE_FACTOR", 1e300)  # every pair within reach: everything measured
    monkeypatch.setattr(sequential, "PRUNE_FACTOR", 1e300)
    full = without_counts(certify(inst, p, kernel=kernel))
    assert pruned == full
    assert pruned["certified"] is (squeeze == 0)


def test_far_from_every_obstacle_the_minimum_is_still_exact(kernel):
    """Every piece 100 from the only obstacle (beyond any reach): the minimum clearance is still found, exactly."""
    inst = instance([(0, 0), (3, 0)], [(0, 6), (3, 6)], [square(103, 0)])
    p = plan([move(0, 0, (0, 0), [line(0, 6)]), move(1, 1, (3, 0), [line(3, 6)])])
    cert = certify(inst, p, kernel=kernel)
    assert cert.certified
    K = get_kernel(kernel)
    truth = min(G.sq_dist_segment_polygon(K, (K.num(x), K.num(0)), (K.num(x), K.num(6)),
                                          [(K.num(a), K.num(b)) for a, b in square(103, 0)]) for x in (0, 3))
    assert cert.min_clearance["distance_float"] == K.to_float(K.sqrt(truth)) == 100.0
    assert (cert.min_clearance["agent"], cert.min_clearance["obstacle"]) == (1, 0)


def test_far_from_every_standing_agent_the_minimum_is_still_exact(kernel):
    """Two agents 50 apart, each moving away from the other: the least gap (50, at move 0) is still found."""
    inst = instance([(0, 0), (50, 0)], [(0, -6), (56, 0)])
    p = plan([move(0, 0, (0, 0), [line(0, -6)]), move(1, 1, (50, 0), [line(56, 0)])])
    cert = certify(inst, p, kernel=kernel)
    assert cert.certified
    assert cert.min_agent_gap["distance_float"] == 50.0
    assert (cert.min_agent_gap["move"], cert.min_agent_gap["other_agent"]) == (0, 1)


def test_an_idle_agent_inside_a_far_obstacle_is_found(kernel):
    """An agent that never moves, deep inside a big obstacle far from every piece: a clearance violation."""
    inst = instance([(0, 0), (150, 150)], [(0, 6), (150, 150)], [square(100, 100, side=100)])
    p = plan([move(0, 0, (0, 0), [line(0, 6)])])
    cert = certify(inst, p, kernel=kernel)
    assert [(v.check, v.agent, v.obstacle) for v in cert.violations] == [("clearance", 1, 0)]


def test_segment_shortcut_is_the_geometry_minimum():
    """Segments the filter proves apart from an edge skip the intersection test and the candidates proved larger:
    the exact value — and its text, which certificates print — is still geometry's sq_dist_segment_segment."""
    import numpy as np

    from amapf_verify.geometry.pieces import Segment
    from amapf_verify.model import load_instance

    K = get_kernel("exact")
    s2, s3 = K.sqrt(K.num(2)), K.sqrt(K.num(3))
    rng = np.random.default_rng(5)
    pieces = []
    for x0, y0, x1, y1 in rng.integers(-6, 7, size=(40, 4)).tolist():
        a, b = (K.num(x0) + s2 / 3, K.num(y0) - s3 / 5), (K.num(x1) - s3 / 7, K.num(y1) + s2)
        pieces.append(Segment(a, b))
    pieces.append(Segment((s2, s3), (s2, s3)))  # a point piece
    inst = load_instance({"radius": 1, "starts": [[50, 50]], "goals": [[50, 50]],
                          "obstacles": [[[0, 0], [3, 1], [1, 4]], [[-5, -5], [-2, -5], [-2, -1], [-5, "-1.5"]]]})
    obs = clearance.Obstacles(K, inst)
    P = clearance.PieceArrays(K, pieces)
    rows, cols = np.divmod(np.arange(len(pieces) * len(obs.edges)), len(obs.edges))
    _, apart, candidates = clearance.enclose_pairs(K, obs, P, rows, cols)
    assert apart.sum() > len(rows) // 2 and (~candidates[apart]).any()  # the shortcut and the skips are used
    for t in np.nonzero(apart)[0].tolist():
        _, c, d = obs.edges[cols[t]]
        p = pieces[rows[t]]
        got = clearance.exact_sq_segment_edge(K, p, c, d, candidates[t])
        assert K.to_str(got) == K.to_str(G.sq_dist_segment_segment(K, p.start, p.end, c, d))
