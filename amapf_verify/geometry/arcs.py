"""Exact angular-range membership of :class:`~amapf_verify.geometry.pieces.Arc` pieces, without angles, and the
monotone parameter of a point along a piece.

Membership in the angular range is decided by orientation tests against the arc's end directions
(:func:`~amapf_verify.geometry.predicates.in_ccw_sweep`), never with angles.
"""

from __future__ import annotations

from .pieces import Arc, Segment
from .predicates import cross, dot, in_ccw_sweep, is_zero_vector, point_on_segment, points_equal, squared_distance, vsub


def is_point_arc(K, arc: Arc) -> bool:
    """True when the arc is a single point: zero length (start = end) or zero radius (start = center)."""
    return points_equal(K, arc.start, arc.end) or points_equal(K, arc.start, arc.center)


def arc_is_consistent(K, arc: Arc) -> bool:
    """|end − center|² = |start − center|² exactly."""
    return K.cmp(squared_distance(K, arc.end, arc.center), arc.radius_sq) == 0


def arc_contains_direction(K, arc: Arc, w, closed: bool = True) -> bool:
    """Is the direction w (a vector from the centre) within the arc's angular range?

    ccw arcs sweep counter-clockwise from start to end, cw arcs clockwise (= the ccw sweep from end to start).
    Zero-length arcs contain only the start direction.  ``w`` must be non-zero."""
    u, v = vsub(arc.start, arc.center), vsub(arc.end, arc.center)
    if arc.ccw:
        return in_ccw_sweep(K, u, v, w, closed)
    return in_ccw_sweep(K, v, u, w, closed)


def arc_contains_point_direction(K, arc: Arc, p, closed: bool = True) -> bool:
    """Is the ray from the centre through p within the arc's angular range?  False for p at the centre."""
    w = vsub(p, arc.center)
    if is_zero_vector(K, w):
        return False
    return arc_contains_direction(K, arc, w, closed)


def point_on_arc(K, p, arc: Arc) -> bool:
    """p lies on the arc: on its circle (exactly) and within its angular range."""
    if is_point_arc(K, arc):
        return points_equal(K, p, arc.start)
    if K.cmp(squared_distance(K, p, arc.center), arc.radius_sq) != 0:
        return False
    return arc_contains_point_direction(K, arc, p)


def _pseudo_angle(K, arc: Arc, w, w_norm_sq):
    """A strictly increasing function of the swept angle φ ∈ [0, 2π) from the start direction to w, turning the
    arc's way: 1 − cos φ on [0, π], 3 + cos φ on (π, 2π) (values in [0, 4)).  cos φ = u·w / (|u||w|); the root
    is skipped when |w| = |u| (points on the arc's circle), so the value is rational for rational input."""
    u = vsub(arc.start, arc.center)
    u_sq = dot(u, u)
    uw = dot(u, w)
    if K.cmp(w_norm_sq, u_sq) == 0:
        cos = uw / u_sq
    else:
        cos = uw / K.sqrt(u_sq * w_norm_sq)
    s = K.sign(cross(u, w))
    if not arc.ccw:
        s = -s
    # s = 0 is φ = 0 or φ = π, where both formulas agree (1 − cos π = 3 + cos π = 2)
    return 1 - cos if s >= 0 else 3 + cos


def arc_parameter(K, arc: Arc, p):
    """A monotone parameter of the point p along the arc: 0 at ``start``, 1 at ``end``, increasing the way the
    arc turns.  It is the pseudo-angle of :func:`_pseudo_angle` divided by that of ``end`` — monotone in the swept
    angle but **not** proportional to arc length (arc length is transcendental; ordering is what callers need).
    For a zero-length arc every point gets 0.  p must not be the centre."""
    if is_point_arc(K, arc):
        return K.zero
    r_sq = arc.radius_sq
    end_value = _pseudo_angle(K, arc, vsub(arc.end, arc.center), r_sq)
    w = vsub(p, arc.center)
    return _pseudo_angle(K, arc, w, dot(w, w)) / end_value


def piece_parameter(K, piece, p):
    """A kernel number increasing along the piece, for ordering its points exactly: (p − start)·(end − start) on a
    segment (not normalised), :func:`arc_parameter` on an arc."""
    if isinstance(piece, Segment):
        a, b = piece.start, piece.end
        return (p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])
    return arc_parameter(K, piece, p)


def point_on_piece(K, p, piece) -> bool:
    """p lies on the closed piece (exactly)."""
    if isinstance(piece, Segment):
        return point_on_segment(K, p, piece.start, piece.end)
    return point_on_arc(K, p, piece)
