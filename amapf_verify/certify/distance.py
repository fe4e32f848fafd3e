"""Exact squared distances between the certifier's pieces and points / polygon edges, in any kernel.

Every branch is decided with ``K.sign`` (exact in the exact and symbolic kernels), so a distance returned by the
exact kernel is the true distance, an algebraic number.  These functions are the certifier's exact fallback: the
interval filter (:mod:`.filter`) decides almost every case first and sends only the undecided ones here.

Written for the certifier rather than imported from :mod:`amapf_verify.geometry` so that the checker users trust
stays small, independent of the code the planner's geometry runs on, and readable in one sitting (the de Bruijn
criterion); ``tests/certify`` compares every function with the symbolic kernel.
"""

from __future__ import annotations

from .motion import ArcP, Seg, sq


def cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def dot(u, v):
    return u[0] * v[0] + u[1] * v[1]


def vec(p, q):
    """q − p."""
    return (q[0] - p[0], q[1] - p[1])


def in_span(K, arc: ArcP, u) -> bool:
    """True when the direction u (from the centre) lies in the closed angular range swept by the arc; u = 0 counts
    as inside (every arc point is then equally far)."""
    if K.sign(u[0]) == 0 and K.sign(u[1]) == 0:
        return True
    a, b = vec(arc.c, arc.a), vec(arc.c, arc.b)
    s, e = (a, b) if arc.ccw else (b, a)  # the arc runs counter-clockwise from s to e
    turn = K.sign(cross(s, e))
    if turn > 0:  # less than a half turn
        return K.sign(cross(s, u)) >= 0 and K.sign(cross(u, e)) >= 0
    if turn < 0:  # more than a half turn: outside iff strictly inside the complementary (< π) range
        return not (K.sign(cross(e, u)) > 0 and K.sign(cross(u, s)) > 0)
    if K.sign(dot(s, e)) > 0:  # zero turn: the arc is one point
        return K.sign(cross(s, u)) == 0 and K.sign(dot(s, u)) > 0
    return K.sign(cross(s, u)) >= 0  # half turn counter-clockwise from s


def sq_dist_point_segment(K, p, a, b):
    """min over x ∈ [a, b] of |p − x|² (the foot of the perpendicular clamped to the segment)."""
    d, w = vec(a, b), vec(a, p)
    t, length_sq = dot(w, d), dot(d, d)
    if K.sign(t) <= 0:
        return dot(w, w)
    if K.cmp(t, length_sq) >= 0:
        return sq(K, p, b)
    c = cross(d, w)
    return c * c / length_sq


def sq_dist_point_arc(K, p, arc: ArcP):
    """min over x on the arc of |p − x|²: the radial point (|√D − ρ|)² when p's direction is in the arc's range,
    else the nearer end."""
    u = vec(arc.c, p)
    if in_span(K, arc, u):
        D = dot(u, u)
        return D + arc.rho_sq - 2 * K.sqrt(D * arc.rho_sq)  # (√D − ρ)² with one square root
    return _min(K, sq(K, p, arc.a), sq(K, p, arc.b))


def sq_dist_point_piece(K, p, piece):
    if isinstance(piece, Seg):
        return sq_dist_point_segment(K, p, piece.a, piece.b)
    return sq_dist_point_arc(K, p, piece)


def segments_meet(K, a, b, c, d) -> bool:
    """Closed segments [a, b] and [c, d] share a point (orientation tests, collinear overlap included)."""
    o1, o2 = K.sign(cross(vec(a, b), vec(a, c))), K.sign(cross(vec(a, b), vec(a, d)))
    o3, o4 = K.sign(cross(vec(c, d), vec(c, a))), K.sign(cross(vec(c, d), vec(c, b)))
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return ((o1 == 0 and K.sign(sq_dist_point_segment(K, c, a, b)) == 0)
            or (o2 == 0 and K.sign(sq_dist_point_segment(K, d, a, b)) == 0)
            or (o3 == 0 and K.sign(sq_dist_point_segment(K, a, c, d)) == 0)
            or (o4 == 0 and K.sign(sq_dist_point_segment(K, b, c, d)) == 0))


def sq_dist_segment_segment(K, a, b, c, d):
    if segments_meet(K, a, b, c, d):
        return K.zero
    return _min(K, sq_dist_point_segment(K, a, c, d), sq_dist_point_segment(K, b, c, d),
                sq_dist_point_segment(K, c, a, b), sq_dist_point_segment(K, d, a, b))


def segment_meets_arc(K, a, b, arc: ArcP) -> bool:
    """[a, b] has a point on the arc: a root t ∈ [0, 1] of |a + t(b − a) − c|² = ρ² whose point is in range."""
    d, f = vec(a, b), vec(arc.c, a)
    A, B, C = dot(d, d), 2 * dot(d, f), dot(f, f) - arc.rho_sq
    if K.sign(A) == 0:
        return K.sign(C) == 0 and in_span(K, arc, f)
    disc = B * B - 4 * A * C
    if K.sign(disc) < 0:
        return False
    root = K.sqrt(disc)
    for t in ((-B - root) / (2 * A), (-B + root) / (2 * A)):
        if K.sign(t) >= 0 and K.cmp(t, K.one) <= 0:
            x = (a[0] + t * d[0], a[1] + t * d[1])
            if in_span(K, arc, vec(arc.c, x)):
                return True
    return False


def sq_dist_segment_arc(K, a, b, arc: ArcP):
    """0 when they meet; otherwise the minimum over the critical pairs: an end of one against the other, and the
    two arc points c ± ρn̂ (n̂ the segment's unit normal) whose perpendicular foot lies on the segment."""
    if segment_meets_arc(K, a, b, arc):
        return K.zero
    best = _min(K, sq_dist_point_arc(K, a, arc), sq_dist_point_arc(K, b, arc),
                sq_dist_point_segment(K, arc.a, a, b), sq_dist_point_segment(K, arc.b, a, b))
    d = vec(a, b)
    length_sq = dot(d, d)
    if K.sign(length_sq) == 0 or K.sign(arc.rho_sq) == 0:
        return best
    n = (-d[1], d[0])
    length, rho = K.sqrt(length_sq), K.sqrt(arc.rho_sq)
    off = cross(d, vec(a, arc.c)) / length  # signed distance of c from the line, along n̂
    for sgn in (1, -1):
        if not in_span(K, arc, (sgn * n[0], sgn * n[1])):
            continue
        x = (arc.c[0] + sgn * rho * n[0] / length, arc.c[1] + sgn * rho * n[1] / length)
        t = dot(vec(a, x), d)
        if K.sign(t) >= 0 and K.cmp(t, length_sq) <= 0:
            g = off + sgn * rho
            best = _min(K, best, g * g)
    return best


def sq_dist_piece_segment(K, piece, c, d):
    if isinstance(piece, Seg):
        return sq_dist_segment_segment(K, piece.a, piece.b, c, d)
    return sq_dist_segment_arc(K, c, d, piece)


def point_in_polygon(K, p, poly) -> int:
    """−1 strictly inside, 0 on the boundary, 1 outside (crossing number with exact orientation signs)."""
    inside = False
    n = len(poly)
    for k in range(n):
        a, b = poly[k], poly[(k + 1) % n]
        if K.sign(sq_dist_point_segment(K, p, a, b)) == 0:
            return 0
        ya, yb = K.sign(a[1] - p[1]) > 0, K.sign(b[1] - p[1]) > 0
        if ya != yb:
            o = K.sign(cross(vec(a, b), vec(a, p)))
            if (o > 0) == (K.sign(b[1] - a[1]) > 0):
                inside = not inside
    return -1 if inside else 1


def _min(K, *xs):
    best = xs[0]
    for x in xs[1:]:
        if K.cmp(x, best) < 0:
            best = x
    return best


def sq_dist_arc_arc(K, A: ArcP, B: ArcP):
    """min over x on A, y on B of |x − y|².  A minimum is at an end of one arc (the point–arc distance), or has
    both points inside their arcs with x − y normal to both circles: on the line through the centres, or a
    common point (0), or — concentric circles — any common direction (|ρ_A − ρ_B|)."""
    best = _min(K, sq_dist_point_arc(K, A.a, B), sq_dist_point_arc(K, A.b, B),
                sq_dist_point_arc(K, B.a, A), sq_dist_point_arc(K, B.b, A))
    v = vec(A.c, B.c)
    d_sq = dot(v, v)
    if K.sign(A.rho_sq) == 0 or K.sign(B.rho_sq) == 0:
        return best  # a zero-radius arc is a point: its ends said it all
    rho_a, rho_b = K.sqrt(A.rho_sq), K.sqrt(B.rho_sq)
    if K.sign(d_sq) == 0:  # concentric: radial pairs at a common direction, if the ranges share one
        if (in_span(K, B, vec(A.c, A.a)) or in_span(K, B, vec(A.c, A.b)) or in_span(K, A, vec(B.c, B.a))
                or in_span(K, A, vec(B.c, B.b))):
            diff = rho_a - rho_b
            best = _min(K, best, diff * diff)
        return best
    if arcs_meet(K, A, B, v, d_sq):
        return K.zero
    d = K.sqrt(d_sq)
    for sa in (1, -1):
        if not in_span(K, A, (sa * v[0], sa * v[1])):
            continue
        for sb in (1, -1):
            if in_span(K, B, (sb * v[0], sb * v[1])):
                g = d + sb * rho_b - sa * rho_a  # y − x = g·v/|v|
                best = _min(K, best, g * g)
    return best


def arcs_meet(K, A: ArcP, B: ArcP, v, d_sq) -> bool:
    """The arcs of two non-concentric circles share a point (v = c_B − c_A, d_sq = |v|² > 0)."""
    s = d_sq + A.rho_sq - B.rho_sq  # 2·d·a, a the signed distance from c_A to the chord's foot along v
    h_num = 4 * d_sq * A.rho_sq - s * s  # (2·d·h)², h the half chord
    if K.sign(h_num) < 0:
        return False
    root = K.sqrt(h_num)
    for sg in (1, -1):
        # 2·d²·(x − c_A) = s·v + sg·root·J(v)
        u = (s * v[0] - sg * root * v[1], s * v[1] + sg * root * v[0])
        x_minus_cb = (u[0] - 2 * d_sq * v[0], u[1] - 2 * d_sq * v[1])  # 2·d²·(x − c_B)
        if in_span(K, A, u) and in_span(K, B, x_minus_cb):
            return True
    return False
