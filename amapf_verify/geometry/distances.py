"""Squared distances between points, segments and arcs — exact kernel numbers, compared with exact bounds.

Each distance is the minimum over a finite list of *candidates*, every candidate being the distance of an actual
pair of points of the two sets, and the list containing the true minimiser (the first-order conditions of a
minimum between two curves: an endpoint of one, or a common normal).  So the minimum of the candidates is the
distance, exactly, with no case guessed from floats.  Touching sets give exactly 0.
"""

from __future__ import annotations

from .arcs import ArcPiece, arc_contains_direction, arc_contains_point_direction, is_point_arc, point_on_arc
from .circles import circle_circle_points, segment_params_at_distance
from .predicates import (cross, dot, kmin, points_equal, segments_intersect, squared_distance, vadd, vscale,
                         vsub)


def sq_dist_point_segment(K, p, a, b):
    """|p − [a, b]|².

    With d = b − a and t = (p − a)·d: t ≤ 0 → |p − a|²; t ≥ |d|² → |p − b|²; otherwise the perpendicular
    distance ((p − a) × d)² / |d|² (a square over a positive number, so exactly ≥ 0).  Zero-length segment:
    |p − a|².  p on the segment (collinear inside): exactly 0."""
    d = vsub(b, a)
    e = vsub(p, a)
    t = dot(e, d)
    if K.sign(t) <= 0:
        return dot(e, e)
    L = dot(d, d)
    if K.cmp(t, L) >= 0:
        return squared_distance(K, p, b)
    c = cross(e, d)
    return c * c / L


def _sq_dist_point_circle(K, p, c, r_sq):
    """(|p − c| − ρ)² = |p − c|² + ρ² − 2√(|p − c|²ρ²): one root, of a product (no nested √ for rational data)."""
    d_sq = squared_distance(K, p, c)
    return d_sq + r_sq - 2 * K.sqrt(d_sq * r_sq)


def sq_dist_point_arc(K, p, arc: ArcPiece):
    """|p − arc|².

    If the ray from the centre through p lies in the arc's range, the nearest arc point is on that ray:
    (|p − c| − ρ)²; otherwise the nearer endpoint.  p at the centre: ρ² (every arc point is at distance ρ).
    Point arcs (zero length or radius): |p − start|²."""
    if is_point_arc(K, arc):
        return squared_distance(K, p, arc.start)
    r_sq = arc.radius_sq(K)
    w = vsub(p, arc.center)
    w_sq = dot(w, w)
    if K.sign(w_sq) == 0:
        return r_sq
    if arc_contains_direction(K, arc, w):
        return _sq_dist_point_circle(K, p, arc.center, r_sq)
    return kmin(K, [squared_distance(K, p, arc.start), squared_distance(K, p, arc.end)])


def sq_dist_segment_segment(K, a, b, c, d):
    """|[a, b] − [c, d]|²: 0 if the closed segments meet (exact orientation tests, collinear overlap and
    touching included), else the least of the four endpoint-to-segment distances (a minimum between two
    non-crossing segments is always attained at an endpoint of one of them)."""
    if segments_intersect(K, a, b, c, d):
        return K.zero
    return kmin(K, [sq_dist_point_segment(K, a, c, d), sq_dist_point_segment(K, b, c, d),
                    sq_dist_point_segment(K, c, a, b), sq_dist_point_segment(K, d, a, b)])


def segment_meets_arc(K, a, b, arc: ArcPiece) -> bool:
    """Do the closed segment and the closed arc share a point (tangency included)?"""
    if is_point_arc(K, arc):
        return K.sign(sq_dist_point_segment(K, arc.start, a, b)) == 0
    r_sq = arc.radius_sq(K)
    d = vsub(b, a)
    for t in segment_params_at_distance(K, a, b, arc.center, r_sq):
        if arc_contains_point_direction(K, arc, vadd(a, vscale(t, d))):
            return True
    return False


def sq_dist_segment_arc(K, a, b, arc: ArcPiece):
    """|[a, b] − arc|².

    Candidates: 0 if they meet (:func:`segment_meets_arc`); the four endpoint distances (a, b to the arc; the arc's
    ends to the segment); and the common normal through the centre: h, the foot of the centre on the segment's line,
    when h lies strictly inside the segment, h ≠ centre and the ray centre → h is in the arc's range, giving
    (dist(c, line) − ρ)² = (δ² + ρ² − 2√(δ²ρ²)) with δ² = ((c − a) × d)²/|d|².  That candidate is the interior
    minimum when the line misses the circle (δ > ρ); when δ ≤ ρ it is a local maximum along the segment, harmless
    to include (every candidate is the distance of an actual pair).  A foot at the centre is never a strict
    minimum unless an endpoint candidate ties it.  Zero-length segment: point–arc distance."""
    if points_equal(K, a, b):
        return sq_dist_point_arc(K, a, arc)
    if is_point_arc(K, arc):
        return sq_dist_point_segment(K, arc.start, a, b)
    if segment_meets_arc(K, a, b, arc):
        return K.zero
    cands = [sq_dist_point_arc(K, a, arc), sq_dist_point_arc(K, b, arc),
             sq_dist_point_segment(K, arc.start, a, b), sq_dist_point_segment(K, arc.end, a, b)]
    d = vsub(b, a)
    L = dot(d, d)
    e = vsub(arc.center, a)
    t_num = dot(e, d)  # foot at a + (t_num/L) d
    if K.sign(t_num) > 0 and K.cmp(t_num, L) < 0:
        foot = vadd(a, vscale(t_num / L, d))
        w = vsub(foot, arc.center)
        if K.sign(dot(w, w)) > 0 and arc_contains_direction(K, arc, w):
            c = cross(e, d)
            delta_sq = c * c / L
            r_sq = arc.radius_sq(K)
            cands.append(delta_sq + r_sq - 2 * K.sqrt(delta_sq * r_sq))
    return kmin(K, cands)


def _ranges_overlap(K, arc1: ArcPiece, arc2: ArcPiece) -> bool:
    """Concentric arcs: do their angular ranges share a direction?  (One contains the other's start.)"""
    return (arc_contains_direction(K, arc2, vsub(arc1.start, arc1.center))
            or arc_contains_direction(K, arc1, vsub(arc2.start, arc2.center)))


def arcs_meet(K, arc1: ArcPiece, arc2: ArcPiece) -> bool:
    """Do the closed arcs share a point (tangency included; arcs on a common circle when their ranges overlap)?"""
    if is_point_arc(K, arc1):
        return point_on_arc(K, arc1.start, arc2)
    if is_point_arc(K, arc2):
        return point_on_arc(K, arc2.start, arc1)
    r1, r2 = arc1.radius_sq(K), arc2.radius_sq(K)
    if points_equal(K, arc1.center, arc2.center):
        return K.cmp(r1, r2) == 0 and _ranges_overlap(K, arc1, arc2)
    for p in circle_circle_points(K, arc1.center, r1, arc2.center, r2):
        if arc_contains_point_direction(K, arc1, p) and arc_contains_point_direction(K, arc2, p):
            return True
    return False


def sq_dist_arc_arc(K, arc1: ArcPiece, arc2: ArcPiece):
    """|arc1 − arc2|².

    Candidates: 0 if they meet; the four endpoint-to-arc distances; and the common normals, which lie on the line
    of centres: y1 = c1 + σ1 ρ1 u, y2 = c2 + σ2 ρ2 u (u = (c2 − c1)/|c2 − c1|, σ = ±1) when y1, y2 are in the
    ranges (decided from the rational directions σ(c2 − c1)), at distance |D − σ1 ρ1 + σ2 ρ2|, D = |c2 − c1|.
    Concentric arcs: (ρ1 − ρ2)² when the ranges overlap, else the endpoint candidates.  Point arcs reduce to
    point–arc distances."""
    if is_point_arc(K, arc1):
        return sq_dist_point_arc(K, arc1.start, arc2)
    if is_point_arc(K, arc2):
        return sq_dist_point_arc(K, arc2.start, arc1)
    if arcs_meet(K, arc1, arc2):
        return K.zero
    cands = [sq_dist_point_arc(K, arc1.start, arc2), sq_dist_point_arc(K, arc1.end, arc2),
             sq_dist_point_arc(K, arc2.start, arc1), sq_dist_point_arc(K, arc2.end, arc1)]
    r1_sq, r2_sq = arc1.radius_sq(K), arc2.radius_sq(K)
    D = vsub(arc2.center, arc1.center)
    D_sq = dot(D, D)
    if K.sign(D_sq) == 0:
        if _ranges_overlap(K, arc1, arc2):
            cands.append(r1_sq + r2_sq - 2 * K.sqrt(r1_sq * r2_sq))
        return kmin(K, cands)
    neg_D = (-D[0], -D[1])
    rho1, rho2, dist = K.sqrt(r1_sq), K.sqrt(r2_sq), K.sqrt(D_sq)
    for s1, dir1 in ((1, D), (-1, neg_D)):
        if not arc_contains_direction(K, arc1, dir1):
            continue
        for s2, dir2 in ((1, D), (-1, neg_D)):
            if not arc_contains_direction(K, arc2, dir2):
                continue
            gap = dist - s1 * rho1 + s2 * rho2
            cands.append(gap * gap)
    return kmin(K, cands)
