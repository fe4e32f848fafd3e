"""Where a violation happens: the closest approach on the offending piece, exactly.

After the certifier found a contact that is too close (agent to standing agent, agent to obstacle or bounds), this
locates it for a human: the point of the moving disc's centre on the piece (exact text and float) and the
parameter along the piece (t ∈ [0, 1] for a segment, the fraction of the arc's turn for an arc).  The closest
pair between a piece and a point, a segment or the box sides is one of a few exactly constructible candidates
(projections, endpoints, the circle point along a normal), so the minimum over them is decided exactly.  The
verdict never depends on this: it only says where to look.
"""

from __future__ import annotations

from ..geometry.pieces import Arc, Segment
from ..geometry.predicates import squared_distance
from .motion import kpoint, move_pieces


def _proj_segment(K, a, b, p):
    """(point on [a, b] closest to p, t)."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    L = dx * dx + dy * dy
    if K.sign(L) == 0:
        return a, K.zero
    t = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / L
    if K.sign(t) <= 0:
        return a, K.zero
    if K.cmp(t, K.one) >= 0:
        return b, K.one
    return (a[0] + t * dx, a[1] + t * dy), t


def _in_arc(K, arc: Arc, q) -> bool:
    """q (on the circle) lies on the arc from a to b in its direction."""
    def cross(u, v):
        return u[0] * v[1] - u[1] * v[0]

    c = arc.center
    ua, ub, uq = ((arc.start[0] - c[0], arc.start[1] - c[1]), (arc.end[0] - c[0], arc.end[1] - c[1]), (q[0] - c[0], q[1] - c[1]))
    s = 1 if arc.ccw else -1
    ab, aq, qb = s * K.sign(cross(ua, ub)), s * K.sign(cross(ua, uq)), s * K.sign(cross(uq, ub))
    if ab >= 0:  # the arc turns at most half a circle
        return aq >= 0 and qb >= 0
    return aq >= 0 or qb >= 0


def _arc_toward(K, arc: Arc, p):
    """The circle point of ``arc`` in the direction of p from the centre, if it lies on the arc."""
    vx, vy = p[0] - arc.center[0], p[1] - arc.center[1]
    d2 = vx * vx + vy * vy
    if K.sign(d2) == 0:
        return None
    f = K.sqrt(arc.radius_sq / d2)
    q = (arc.center[0] + vx * f, arc.center[1] + vy * f)
    return q if _in_arc(K, arc, q) else None


def _candidates_to_point(K, piece, p):
    if isinstance(piece, Segment):
        return [_proj_segment(K, piece.start, piece.end, p)[0]]
    out = [piece.start, piece.end]
    q = _arc_toward(K, piece, p)
    if q is not None:
        out.append(q)
    return out


def _candidates_to_segment(K, piece, u, v):
    """Points of the piece among which its closest approach to [u, v] lies."""
    out = [piece.start, piece.end]
    out += _candidates_to_point(K, piece, u) + _candidates_to_point(K, piece, v)
    if isinstance(piece, Arc):  # interior–interior: the circle point along the edge's normal toward it
        foot, t = _proj_segment(K, u, v, piece.center)
        if K.sign(t) > 0 and K.cmp(t, K.one) < 0:
            q = _arc_toward(K, piece, foot)
            if q is not None:
                out.append(q)
    return out


def _dist_sq_to_segment(K, q, u, v):
    return squared_distance(K, q, _proj_segment(K, u, v, q)[0])


def _parameter(K, piece, q) -> float:
    if isinstance(piece, Segment):
        return K.to_float(_proj_segment(K, piece.start, piece.end, q)[1])
    import math

    c = piece.center
    ang = [math.atan2(K.to_float(p[1] - c[1]), K.to_float(p[0] - c[0])) for p in (piece.start, q, piece.end)]
    s = 1 if piece.ccw else -1
    total = (s * (ang[2] - ang[0])) % (2 * math.pi) or 2 * math.pi
    return ((s * (ang[1] - ang[0])) % (2 * math.pi)) / total


def locate(K, instance, plan, v, obstacles=None) -> "dict | None":
    """``{"point": {"exact": [x, y], "float": [x, y]}, "parameter": t}`` for a violation with a move and a piece
    (agent_gap against a standing agent, clearance, bounds); None when it cannot be placed."""
    if v.move is None or v.piece is None or v.move >= len(plan.moves):
        return None
    pieces = move_pieces(K, plan.moves[v.move])
    if v.piece >= len(pieces):
        return None
    piece = pieces[v.piece]
    cands = []
    if v.check == "agent_gap" and v.other_agent is not None:
        other = _standing_position(K, instance, plan, v.move, v.other_agent)
        cands = [(q, squared_distance(K, q, other)) for q in _candidates_to_point(K, piece, other)]
    elif v.check == "clearance" and isinstance(v.obstacle, int) and v.obstacle < len(instance.obstacles):
        poly = [kpoint(K, p) for p in instance.obstacles[v.obstacle]]
        for k in range(len(poly)):
            u, w = poly[k], poly[(k + 1) % len(poly)]
            cands += [(q, _dist_sq_to_segment(K, q, u, w)) for q in _candidates_to_segment(K, piece, u, w)]
    elif v.check == "bounds" and instance.bounds is not None:
        (x0, y0), (x1, y1) = [kpoint(K, p) for p in instance.bounds]
        box = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        for k in range(4):
            u, w = box[k], box[(k + 1) % 4]
            cands += [(q, _dist_sq_to_segment(K, q, u, w)) for q in _candidates_to_segment(K, piece, u, w)]
    if not cands:
        return None
    best, best_sq = cands[0]
    for q, d in cands[1:]:
        if K.cmp(d, best_sq) < 0:
            best, best_sq = q, d
    return {"point": {"exact": [K.to_str(best[0]), K.to_str(best[1])],
                      "float": [K.to_float(best[0]), K.to_float(best[1])]},
            "parameter": _parameter(K, piece, best)}


def _standing_position(K, instance, plan, move: int, agent: int):
    """Where ``agent`` stands while move ``move`` runs (its start, or the end of its own earlier move)."""
    pos = kpoint(K, instance.starts[agent])
    for mv in plan.moves[:move]:
        if mv.agent == agent and mv.path.pieces:
            pos = kpoint(K, mv.path.pieces[-1].to)
    return pos
