"""Constructions with circles: where segments and arcs meet circles, tangent points, bitangents.

Every square root goes through ``K.sqrt`` (the exact kernel keeps nested radicals exactly), and every decision
(inside [0, 1], inside an arc's range, tangent or crossing) is an exact sign in the exact kernels.

Conventions used throughout (paper notation: a start s *blocks* x when |x − s| < 2r, an open disc):

* a *crossing* is a transversal intersection with the circle, labelled ``"enter"`` when the path goes from
  outside (|x − c|² > ρ²) to inside, ``"leave"`` for the reverse.  A tangency (touching without entering the open
  disc) is **not** a crossing; crossings at the ends of a piece (t = 0 or t = 1) **are** reported;
* the ``*_at_distance`` functions return every point at the given distance, tangent points included (once).
"""

from __future__ import annotations

from .arcs import arc_contains_point_direction, arc_parameter, is_point_arc
from .pieces import Arc, Segment
from .predicates import dot, perp, points_equal, squared_distance, vadd, vscale, vsub


# ----- segments against circles ------------------------------------------------------------------------------
def _segment_quadratic(K, a, b, c, rho_sq):
    """f(t) = |a + t(b − a) − c|² − ρ² = L t² + 2 B t + C; returns (d, L, B, C, Δ = B² − L C)."""
    d = vsub(b, a)
    e = vsub(a, c)
    L = dot(d, d)
    B = dot(d, e)
    C = dot(e, e) - rho_sq
    return d, L, B, C, B * B - L * C


def _in_unit_interval(K, t) -> bool:
    return K.sign(t) >= 0 and K.cmp(t, 1) <= 0


def segment_params_at_distance(K, a, b, c, d_sq):
    """Sorted parameters t ∈ [0, 1] with |a + t(b − a) − c|² = d_sq.

    Roots of L t² + 2 B t + C = 0: t = (−B ∓ √Δ)/L with Δ = B² − L C.  Δ < 0: none; Δ = 0 (the line is tangent):
    one root, reported once; zero-length segment (L = 0): ``[0]`` if |a − c|² = d_sq else ``[]``."""
    d, L, B, C, disc = _segment_quadratic(K, a, b, c, d_sq)
    if K.sign(L) == 0:
        return [K.zero] if K.sign(C) == 0 else []
    s = K.sign(disc)
    if s < 0:
        return []
    if s == 0:
        roots = [-B / L]
    else:
        root = K.sqrt(disc)
        roots = [(-B - root) / L, (-B + root) / L]
    return [t for t in roots if _in_unit_interval(K, t)]


def point_on_segment_at_distance(K, a, b, c, d_sq):
    """The points of [a, b] at distance √d_sq from c, ordered from a (eq. 9's γ_j(t') with |γ_j(t') − τ| = 2r is
    ``point_on_segment_at_distance(K, a, b, tau, 4 r²)``).  Tangent point once; see
    :func:`segment_params_at_distance` for the degenerate cases."""
    d = vsub(b, a)
    return [vadd(a, vscale(t, d)) for t in segment_params_at_distance(K, a, b, c, d_sq)]


def segment_circle_crossings(K, a, b, c, rho_sq):
    """Where [a, b] crosses the circle |x − c|² = rho_sq: a list of ``(t, point, "enter" | "leave")`` sorted by t.

    With f(t) = L t² + 2 B t + C (see :func:`segment_params_at_distance`) and Δ > 0 the segment's line crosses at
    t₁ = (−B − √Δ)/L (f turns negative: ``enter``) and t₂ = (−B + √Δ)/L (``leave``); those in [0, 1] are reported,
    including t = 0 and t = 1 (a segment starting on the circle and going in *enters* at t = 0).  Tangency (Δ = 0)
    and zero-length segments give no crossing."""
    d, L, B, C, disc = _segment_quadratic(K, a, b, c, rho_sq)
    if K.sign(L) == 0 or K.sign(disc) <= 0:
        return []
    root = K.sqrt(disc)
    out = []
    for t, kind in (((-B - root) / L, "enter"), ((-B + root) / L, "leave")):
        if _in_unit_interval(K, t):
            out.append((t, vadd(a, vscale(t, d)), kind))
    return out


# ----- circles against circles -------------------------------------------------------------------------------
def circle_circle_points(K, c1, r1_sq, c2, r2_sq):
    """The common points of the circles |x − c1|² = r1_sq and |x − c2|² = r2_sq.

    With D = c2 − c1, k = (|D|² + r1² − r2²) / (2|D|²) and h² = r1²/|D|² − k², the points are
    c1 + k D ± √h² · D⊥ (D⊥ = D turned ccw): two when h² > 0 (first the one left of c1 → c2), one when h² = 0
    (tangent circles), none when h² < 0 or the circles are concentric (identical concentric circles included —
    callers handle a shared circle themselves)."""
    D = vsub(c2, c1)
    d_sq = dot(D, D)
    if K.sign(d_sq) == 0:
        return []
    k = (d_sq + r1_sq - r2_sq) / (2 * d_sq)
    h_sq = r1_sq / d_sq - k * k
    s = K.sign(h_sq)
    if s < 0:
        return []
    foot = vadd(c1, vscale(k, D))
    if s == 0:
        return [foot]
    h = K.sqrt(h_sq)
    n = perp(D)
    return [vadd(foot, vscale(h, n)), vsub(foot, vscale(h, n))]


def _order_along_arc(K, arc, items, key_point):
    """Sort items by their point's :func:`~amapf_verify.geometry.arcs.arc_parameter` (exact comparisons)."""
    from functools import cmp_to_key

    keyed = [(arc_parameter(K, arc, key_point(it)), it) for it in items]
    keyed.sort(key=cmp_to_key(lambda x, y: K.cmp(x[0], y[0])))
    return keyed


def arc_points_at_distance(K, arc: Arc, c, d_sq):
    """The points of the arc at distance √d_sq from c, ordered from the arc's start (tangent points once).

    Circle–circle intersection (:func:`circle_circle_points`) filtered by the arc's closed angular range.  An arc
    lying on the circle itself (same centre and radius) has infinitely many such points: ValueError.  A point arc
    gives its point when it is at that distance."""
    if is_point_arc(K, arc):
        return [arc.start] if K.cmp(squared_distance(K, arc.start, c), d_sq) == 0 else []
    r_sq = arc.radius_sq
    if points_equal(K, arc.center, c):
        if K.cmp(r_sq, d_sq) == 0:
            raise ValueError("the arc lies on the circle: every point is at that distance")
        return []
    pts = [p for p in circle_circle_points(K, arc.center, r_sq, c, d_sq) if arc_contains_point_direction(K, arc, p)]
    return [p for _, p in _order_along_arc(K, arc, pts, lambda p: p)]


def arc_circle_crossings(K, arc: Arc, c, rho_sq):
    """Where the arc crosses the circle |x − c|² = rho_sq: ``(t, point, "enter" | "leave")`` ordered from the
    arc's start; t is :func:`~amapf_verify.geometry.arcs.arc_parameter` (0 at start, 1 at end, monotone, not
    proportional to length).

    Points from :func:`circle_circle_points` within the closed range; transversal crossings only (tangent circles
    and concentric circles give none).  The label comes from the sign of d/ds |x(s) − c|² = 2 (c_arc − c)·T at
    the point, T the arc's direction of travel (y − c_arc turned ccw for ccw arcs, cw for cw arcs): negative is
    ``enter``."""
    if is_point_arc(K, arc):
        return []
    r_sq = arc.radius_sq
    pts = circle_circle_points(K, arc.center, r_sq, c, rho_sq)
    if len(pts) < 2:
        return []
    out = []
    for p in pts:
        if not arc_contains_point_direction(K, arc, p):
            continue
        tangent = perp(vsub(p, arc.center))
        if not arc.ccw:
            tangent = (-tangent[0], -tangent[1])
        s = K.sign(dot(vsub(arc.center, c), tangent))
        out.append((p, "enter" if s < 0 else "leave"))
    return [(t, p, kind) for t, (p, kind) in _order_along_arc(K, arc, out, lambda it: it[0])]


def piece_circle_crossings(K, piece, c, rho_sq):
    """:func:`segment_circle_crossings` or :func:`arc_circle_crossings`, by the piece's type."""
    if isinstance(piece, Segment):
        return segment_circle_crossings(K, piece.start, piece.end, c, rho_sq)
    return arc_circle_crossings(K, piece, c, rho_sq)


def piece_points_at_distance(K, piece, c, d_sq):
    """:func:`point_on_segment_at_distance` or :func:`arc_points_at_distance`, by the piece's type."""
    if isinstance(piece, Segment):
        return point_on_segment_at_distance(K, piece.start, piece.end, c, d_sq)
    return arc_points_at_distance(K, piece, c, d_sq)


# ----- tangents ----------------------------------------------------------------------------------------------
def tangents_point_circle(K, p, c, rho):
    """The two points where the tangents from p touch the circle of radius ``rho`` (not squared) round c.

    With D = p − c, d² = |D|²: T± = c + (ρ²/d²) D ± (ρ √(d² − ρ²) / d²) D⊥.  First T₊, the one left of the ray
    from c towards p (orientation(c, p, T₊) = +1), then T₋.  p on the circle: ``[p, p]``; p inside: ``[]``."""
    D = vsub(p, c)
    d_sq = dot(D, D)
    rho_sq = rho * rho
    s = K.cmp(d_sq, rho_sq)
    if s < 0:
        return []
    if s == 0:
        return [p, p]
    base = vadd(c, vscale(rho_sq / d_sq, D))
    off = vscale(rho * K.sqrt(d_sq - rho_sq) / d_sq, perp(D))
    return [vadd(base, off), vsub(base, off)]


def bitangents(K, c1, rho1, c2, rho2):
    """The segments tangent to both circles (c1, ρ1) and (c2, ρ2) (radii not squared), as
    ``(point_on_1, point_on_2, kind)``, kind ``"outer"`` (both circles on the same side) or ``"inner"`` (crossing
    between them).

    A unit normal n with n·D = ρ1 − ρ2 (outer) or ρ1 + ρ2 (inner), D = c2 − c1, touches at c1 + ρ1 n and
    c2 + ρ2 n (outer) or c2 − ρ2 n (inner): n = (k/d²) D ± (√(d² − k²)/d²) D⊥.  For each kind the + solution
    comes first.  Degenerate cases: d² < k² → none of that kind (nested circles have no outer, overlapping ones
    no inner); d² = k² → one (internally tangent circles: one outer of zero length; externally tangent: one inner
    of zero length, the touching point); concentric circles → ``[]``."""
    D = vsub(c2, c1)
    d_sq = dot(D, D)
    if K.sign(d_sq) == 0:
        return []
    out = []
    for kind, k, sign2 in (("outer", rho1 - rho2, 1), ("inner", rho1 + rho2, -1)):
        rest = d_sq - k * k
        s = K.sign(rest)
        if s < 0:
            continue
        along = vscale(k / d_sq, D)
        normals = [along]
        if s > 0:
            off = vscale(K.sqrt(rest) / d_sq, perp(D))
            normals = [vadd(along, off), vsub(along, off)]
        for n in normals:
            out.append((vadd(c1, vscale(rho1, n)), vadd(c2, vscale(sign2 * rho2, n)), kind))
    return out
