"""Containment: where a point lies with respect to a closed polygon — inside, on the boundary, outside — exactly.

The one point-in-polygon test of the project (the planner's free space, the certifier's clearance, validation,
the holes of a shape and the strategies all call it).  The location in the obstacle region (a union of polygons
that may touch) is :meth:`amapf_verify.geometry.polygons.ObstacleRegion.locate`, built on this test.
"""

from __future__ import annotations

from .predicates import on_segment_if_collinear, orientation


def point_in_polygon(K, p, poly) -> int:
    """−1 inside, 0 on the boundary, 1 outside (closed polygon; simple, either orientation).

    Crossing number of the ray from p towards +x, with the half-open rule on vertices (an edge counts when exactly
    one endpoint is strictly above p) and the side decided by an orientation sign — exact, no intersection point is
    constructed.  The boundary is tested first (exactly), so points on edges or vertices give 0."""
    inside = False
    py = p[1]
    n = len(poly)
    side = [K.cmp(v[1], py) for v in poly]  # each vertex above (+1), level with (0) or below (−1) p
    for i in range(n):
        sa, sb = side[i], side[(i + 1) % n]
        if sa == sb != 0:
            continue  # wholly above or below: p is not on it and the ray does not cross it
        a, b = poly[i], poly[(i + 1) % n]
        o = orientation(K, a, b, p)
        if o == 0 and on_segment_if_collinear(K, p, a, b):
            return 0
        if (sa > 0) != (sb > 0):
            # upward edge (b above): crossing right of p iff p is left of a→b; downward: iff p is right
            if (o > 0) == (sb > 0):
                inside = not inside
    return -1 if inside else 1
