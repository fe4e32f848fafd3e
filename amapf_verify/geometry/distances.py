"""Squared distances between points, segments and arcs — exact kernel numbers, compared with exact bounds.

The one exact distance module: the planner's free-space tests, the certifier's exact fallback (its interval filter
decides almost every case first), the validation of instances, the strategies and the proofs all call these.

Each distance is the minimum over a finite list of *candidates*, every candidate being the distance of an actual
pair of points of the two sets, and the list containing the true minimiser (the first-order conditions of a
minimum between two curves: an endpoint of one, or a common normal).  Every branch is decided with ``K.sign`` /
``K.cmp`` (exact in the exact and symbolic kernels), so the minimum of the candidates is the distance, exactly — an
algebraic number — with no case guessed from floats.  Touching sets give exactly 0.  The tests compare every
function with the symbolic kernel (tests/geometry/test_distances.py, tests/certify/test_distance.py).

The arithmetic of each candidate is written once and kept as it is: the certificate reports the exact text of the
minimum (``"-1 + sqrt(…)"``), so a rewritten formula — equal in value — would change the reference report.
"""

from __future__ import annotations

from .arcs import arc_contains_direction, arc_contains_point_direction, is_point_arc, point_on_arc
from .circles import circle_circle_points, segment_params_at_distance
from .pieces import Arc, Segment
from .predicates import (cross, dot, is_zero_vector, kmin, perp, points_equal, segments_intersect,
                         squared_distance, vadd, vscale, vsub)


def _in_range(K, arc: Arc, u) -> bool:
    """The direction u (from the centre) lies in the arc's closed angular range; u = 0 counts as inside (every
    arc point is then equally far)."""
    return is_zero_vector(K, u) or arc_contains_direction(K, arc, u)


def sq_dist_point_segment(K, p, a, b):
    """|p − [a, b]|².

    With d = b − a and t = (p − a)·d: t ≤ 0 → |p − a|²; t ≥ |d|² → |p − b|²; otherwise the perpendicular
    distance (d × (p − a))² / |d|² (a square over a positive number, so exactly ≥ 0).  Zero-length segment:
    |p − a|².  p on the segment (collinear inside): exactly 0."""
    d, w = vsub(b, a), vsub(p, a)
    t, length_sq = dot(w, d), dot(d, d)
    if K.sign(t) <= 0:
        return dot(w, w)
    if K.cmp(t, length_sq) >= 0:
        return squared_distance(K, p, b)
    c = cross(d, w)
    return c * c / length_sq


def sq_dist_point_arc(K, p, arc: Arc):
    """|p − arc|².

    If the ray from the centre through p lies in the arc's range, the nearest arc point is on that ray:
    (|p − c| − ρ)² = |p − c|² + ρ² − 2√(|p − c|²ρ²) (one root, of a product: no nested √ for rational data);
    otherwise the nearer endpoint.  p at the centre: ρ² (every arc point is at distance ρ).  Point arcs (zero
    length or radius) give |p − start|² by the same formulas."""
    u = vsub(p, arc.center)
    if _in_range(K, arc, u):
        D = dot(u, u)
        return D + arc.radius_sq - 2 * K.sqrt(D * arc.radius_sq)
    return kmin(K, [squared_distance(K, p, arc.start), squared_distance(K, p, arc.end)])


def sq_dist_point_piece(K, p, piece):
    """|p − piece|² for a :class:`~.pieces.Segment` or an :class:`~.pieces.Arc`."""
    if isinstance(piece, Segment):
        return sq_dist_point_segment(K, p, piece.start, piece.end)
    return sq_dist_point_arc(K, p, piece)


def sq_dist_segment_segment(K, a, b, c, d):
    """|[a, b] − [c, d]|²: 0 if the closed segments meet (exact orientation tests, collinear overlap and
    touching included), else the least of the four endpoint-to-segment distances (a minimum between two
    non-crossing segments is always attained at an endpoint of one of them)."""
    if segments_intersect(K, a, b, c, d):
        return K.zero
    return kmin(K, [sq_dist_point_segment(K, a, c, d), sq_dist_point_segment(K, b, c, d),
                    sq_dist_point_segment(K, c, a, b), sq_dist_point_segment(K, d, a, b)])


def segment_meets_arc(K, a, b, arc: Arc) -> bool:
    """Do the closed segment and the closed arc share a point (tangency included)?"""
    if is_point_arc(K, arc):
        return K.sign(sq_dist_point_segment(K, arc.start, a, b)) == 0
    d = vsub(b, a)
    for t in segment_params_at_distance(K, a, b, arc.center, arc.radius_sq):
        if arc_contains_point_direction(K, arc, vadd(a, vscale(t, d))):
            return True
    return False


def sq_dist_segment_arc(K, a, b, arc: Arc):
    """|[a, b] − arc|².

    Candidates: 0 if they meet (:func:`segment_meets_arc`); the four endpoint distances (a, b to the arc; the arc's
    ends to the segment); and the common normals: the arc points x = c ± ρn̂ (n̂ the segment's unit normal) in the
    arc's range whose foot on the segment's line lies on the segment, at distance |off ± ρ|, off the signed
    distance of c from the line along n̂.  A zero-length segment or a zero radius leaves only the endpoint
    candidates (they are then points)."""
    if segment_meets_arc(K, a, b, arc):
        return K.zero
    best = kmin(K, [sq_dist_point_arc(K, a, arc), sq_dist_point_arc(K, b, arc),
                    sq_dist_point_segment(K, arc.start, a, b), sq_dist_point_segment(K, arc.end, a, b)])
    d = vsub(b, a)
    length_sq = dot(d, d)
    if K.sign(length_sq) == 0 or K.sign(arc.radius_sq) == 0:
        return best
    n = perp(d)
    length, rho = K.sqrt(length_sq), K.sqrt(arc.radius_sq)
    c = arc.center
    off = cross(d, vsub(c, a)) / length  # signed distance of c from the line, along n̂
    for sgn in (1, -1):
        if not _in_range(K, arc, (sgn * n[0], sgn * n[1])):
            continue
        x = (c[0] + sgn * rho * n[0] / length, c[1] + sgn * rho * n[1] / length)
        t = dot(vsub(x, a), d)
        if K.sign(t) >= 0 and K.cmp(t, length_sq) <= 0:
            g = off + sgn * rho
            best = kmin(K, [best, g * g])
    return best


def sq_dist_piece_segment(K, piece, c, d):
    """|piece − [c, d]|² for a :class:`~.pieces.Segment` or an :class:`~.pieces.Arc`."""
    if isinstance(piece, Segment):
        return sq_dist_segment_segment(K, piece.start, piece.end, c, d)
    return sq_dist_segment_arc(K, c, d, piece)


def _ranges_overlap(K, arc1: Arc, arc2: Arc) -> bool:
    """Concentric arcs: do their angular ranges share a direction?  (One contains the other's start.)"""
    return (arc_contains_direction(K, arc2, vsub(arc1.start, arc1.center))
            or arc_contains_direction(K, arc1, vsub(arc2.start, arc2.center)))


def arcs_meet(K, arc1: Arc, arc2: Arc) -> bool:
    """Do the closed arcs share a point (tangency included; arcs on a common circle when their ranges overlap)?"""
    if is_point_arc(K, arc1):
        return point_on_arc(K, arc1.start, arc2)
    if is_point_arc(K, arc2):
        return point_on_arc(K, arc2.start, arc1)
    r1, r2 = arc1.radius_sq, arc2.radius_sq
    if points_equal(K, arc1.center, arc2.center):
        return K.cmp(r1, r2) == 0 and _ranges_overlap(K, arc1, arc2)
    for p in circle_circle_points(K, arc1.center, r1, arc2.center, r2):
        if arc_contains_point_direction(K, arc1, p) and arc_contains_point_direction(K, arc2, p):
            return True
    return False


def sq_dist_arc_arc(K, A: Arc, B: Arc):
    """|A − B|².

    A minimum is at an end of one arc (the point–arc distance), or has both points inside their arcs with x − y
    normal to both circles: a common point (0), or on the line through the centres, y − x = g·v/|v| with
    v = c_B − c_A and g = |v| ± ρ_B ∓ ρ_A when both points are in range (decided from the rational directions ±v),
    or — concentric circles — any common direction, (ρ_A − ρ_B)².  A zero radius leaves the end candidates."""
    best = kmin(K, [sq_dist_point_arc(K, A.start, B), sq_dist_point_arc(K, A.end, B),
                    sq_dist_point_arc(K, B.start, A), sq_dist_point_arc(K, B.end, A)])
    v = vsub(B.center, A.center)
    d_sq = dot(v, v)
    if K.sign(A.radius_sq) == 0 or K.sign(B.radius_sq) == 0:
        return best  # a zero-radius arc is a point: its ends said it all
    rho_a, rho_b = K.sqrt(A.radius_sq), K.sqrt(B.radius_sq)
    if K.sign(d_sq) == 0:  # concentric: radial pairs at a common direction, if the ranges share one
        if (_in_range(K, B, vsub(A.start, A.center)) or _in_range(K, B, vsub(A.end, A.center))
                or _in_range(K, A, vsub(B.start, B.center)) or _in_range(K, A, vsub(B.end, B.center))):
            diff = rho_a - rho_b
            best = kmin(K, [best, diff * diff])
        return best
    if arcs_meet(K, A, B):
        return K.zero
    d = K.sqrt(d_sq)
    for sa in (1, -1):
        if not _in_range(K, A, (sa * v[0], sa * v[1])):
            continue
        for sb in (1, -1):
            if _in_range(K, B, (sb * v[0], sb * v[1])):
                g = d + sb * rho_b - sa * rho_a  # y − x = g·v/|v|
                best = kmin(K, [best, g * g])
    return best
