"""Orientation, exact comparisons of squared distances, and the small vector helpers everything else is built on.

Every function takes the kernel ``K`` first; points are ``(x, y)`` tuples of kernel numbers (plain ints are fine
too).  Decisions go through ``K.sign`` / ``K.cmp`` only, so they are exact in the ``exact`` and ``symbolic``
kernels and plain IEEE comparisons in ``float``.  No function here takes a square root.
"""

from __future__ import annotations


def _as_number(K, x):
    """Accept exact text (``"12"``, ``"2*sqrt(3)"``) where a kernel number is expected."""
    return K.num(x) if isinstance(x, str) else x


# ----- vectors -------------------------------------------------------------------------------------------------
def vsub(p, q):
    """p − q."""
    return (p[0] - q[0], p[1] - q[1])


def vadd(p, q):
    return (p[0] + q[0], p[1] + q[1])


def vscale(s, v):
    return (s * v[0], s * v[1])


def dot(u, v):
    return u[0] * v[0] + u[1] * v[1]


def cross(u, v):
    """The z-component of u × v (twice the signed area of the triangle 0, u, v)."""
    return u[0] * v[1] - u[1] * v[0]


def perp(v):
    """v turned counter-clockwise by 90°."""
    return (-v[1], v[0])


def points_equal(K, p, q) -> bool:
    """Exact equality of two points."""
    return K.sign(p[0] - q[0]) == 0 and K.sign(p[1] - q[1]) == 0


def is_zero_vector(K, v) -> bool:
    return K.sign(v[0]) == 0 and K.sign(v[1]) == 0


# ----- orientation ---------------------------------------------------------------------------------------------
def orientation(K, p, q, r) -> int:
    """Sign of det[q − p, r − p]: +1 when p, q, r turn counter-clockwise, −1 clockwise, 0 collinear.

    Degenerate cases: any two points equal → 0 (collinear)."""
    return K.sign(cross(vsub(q, p), vsub(r, p)))


def squared_distance(K, p, q):
    """|p − q|², a kernel number (never a square root)."""
    dx, dy = p[0] - q[0], p[1] - q[1]
    return dx * dx + dy * dy


def compare_sq(K, sq, bound_sq) -> int:
    """sign(sq − bound_sq): compares a squared distance with an exactly given squared bound.

    Bounds are given squared and exactly, e.g. (2√3·r)² = 12r², (√5·r)² = 5r², (2r)² = 4r²; text is accepted
    (``"12"``).  0 means *touching at exactly the bound* — in the exact kernels only when it really is equal."""
    return K.cmp(_as_number(K, sq), _as_number(K, bound_sq))


def kmin(K, values):
    """The least of kernel numbers (exact comparisons); the first one on ties.  ValueError on no values."""
    it = iter(values)
    try:
        best = next(it)
    except StopIteration:
        raise ValueError("kmin() of no values") from None
    for v in it:
        if K.cmp(v, best) < 0:
            best = v
    return best


# ----- segments ------------------------------------------------------------------------------------------------
def on_segment_if_collinear(K, p, a, b) -> bool:
    """Given p collinear with a, b: does p lie on the closed segment [a, b]?  (dot(p − a, p − b) ≤ 0.)"""
    return K.sign(dot(vsub(p, a), vsub(p, b))) <= 0


def point_on_segment(K, p, a, b) -> bool:
    """p ∈ [a, b] (closed).  A zero-length segment [a, a] contains only a."""
    return orientation(K, a, b, p) == 0 and on_segment_if_collinear(K, p, a, b)


def segments_intersect(K, a, b, c, d) -> bool:
    """Do the closed segments [a, b] and [c, d] share a point?

    Four orientation tests (the classic rule); collinear and touching cases (an endpoint on the other segment,
    overlapping collinear segments, zero-length segments) are decided by the on-segment test."""
    o1 = orientation(K, a, b, c)
    o2 = orientation(K, a, b, d)
    o3 = orientation(K, c, d, a)
    o4 = orientation(K, c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    if o1 == 0 and on_segment_if_collinear(K, c, a, b):
        return True
    if o2 == 0 and on_segment_if_collinear(K, d, a, b):
        return True
    if o3 == 0 and on_segment_if_collinear(K, a, c, d):
        return True
    if o4 == 0 and on_segment_if_collinear(K, b, c, d):
        return True
    return False


# ----- angular sectors, decided without angles ---------------------------------------------------------------
def in_ccw_sweep(K, u, v, w, closed: bool = True) -> bool:
    """Is the direction w inside the counter-clockwise sweep from direction u to direction v?

    Decided by orientation signs only (no angles): with c = u × v,

    * c > 0 (sweep < π): w × … tests ``u × w ≥ 0 and w × v ≥ 0`` (strict when ``closed`` is False);
    * c < 0 (sweep > π): the complement of the convex ccw sweep from v to u;
    * c = 0, u·v > 0 (sweep of zero angle): only w in the direction of u (closed) / nothing (open);
    * c = 0, u·v < 0 (half turn): ``u × w ≥ 0`` (> 0 when open).

    A full turn is never meant (formats: an arc of a full turn is not representable).  u, v, w must be non-zero
    vectors; the caller handles the zero direction (a point at an arc's centre, say)."""
    c = K.sign(cross(u, v))
    if c > 0:
        s1, s2 = K.sign(cross(u, w)), K.sign(cross(w, v))
        return (s1 >= 0 and s2 >= 0) if closed else (s1 > 0 and s2 > 0)
    if c < 0:
        s1, s2 = K.sign(cross(v, w)), K.sign(cross(w, u))
        # w strictly inside (closed: ) / within (open: ) the convex ccw sweep from v to u → outside ours
        return not (s1 > 0 and s2 > 0) if closed else not (s1 >= 0 and s2 >= 0)
    if K.sign(dot(u, v)) > 0:  # zero sweep
        return closed and K.sign(cross(u, w)) == 0 and K.sign(dot(u, w)) > 0
    s = K.sign(cross(u, w))
    return s >= 0 if closed else s > 0
