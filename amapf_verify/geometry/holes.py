"""Polygons with holes: the validity of their rings, and an exact decomposition into simple polygons.

Every consumer of an instance (validation, the certifier's clearance, the planner's free space, the figures) works
with simple polygons whose *union* is the obstacle region; touching pieces are fine there (a shared edge is interior
to the union, see :mod:`.polygons`).  So a polygon with holes is handed to them as the union of a few simple
polygons whose closures cover exactly the closed polygon-with-holes:

* from the top vertex of every hole a vertical cut goes up, and from its bottom vertex one goes down, each to the
  first point of any ring it meets (a rational point: a vertex, or an edge met at the rational x of the cut);
* the rings and the cuts form a plane graph; its faces inside the polygon are the pieces.

Why the faces are simple polygons: following the downward cuts from any hole reaches holes of strictly smaller
lowest y and finally the shell (and upward cuts, holes of larger highest y), so the graph is connected and every
face is a disc; each hole hangs on two cuts leaving from two different vertices, so no cut is a bridge and no face
boundary passes a point twice.  ``k`` holes give ``k + 1`` pieces (fewer when two cuts coincide).  The result is
checked exactly before it is returned: every piece simple and counter-clockwise, and the pieces' areas summing to
the shell's area minus the holes'.  No library does this exactly on rationals (shapely's triangulation and
polygon operations work in doubles), hence hand-written.
"""

from __future__ import annotations

from functools import cmp_to_key

import numpy as np

from .polygons import (_direction_cmp, overlapping_box_pairs, point_in_polygon, polygon_defect, polygon_orientation,
                       signed_area2)
from .predicates import segments_intersect


def _ccw(K, ring, ccw=True):
    ring = list(ring)
    return ring if (polygon_orientation(K, ring) > 0) == ccw else ring[::-1]


def _edge_boxes(K, rings):
    """(edges, boxes): every ring edge as ``(ring, index, a, b)`` and its outward-rounded float box
    ``[xmin, ymin, xmax, ymax]`` (from the kernel's enclosures, so box tests never miss a contact)."""
    edges, boxes = [], []
    for k, ring in enumerate(rings):
        n = len(ring)
        for i in range(n):
            a, b = ring[i], ring[(i + 1) % n]
            xa, xb, ya, yb = K.interval(a[0]), K.interval(b[0]), K.interval(a[1]), K.interval(b[1])
            edges.append((k, i, a, b))
            boxes.append((min(xa[0], xb[0]), min(ya[0], yb[0]), max(xa[1], xb[1]), max(ya[1], yb[1])))
    return edges, np.array(boxes, dtype=float).reshape(-1, 4)


def rings_defect(K, shell, holes) -> "tuple[str, str] | None":
    """``(where, why)`` when shell and holes do not form a polygon with holes this toolkit accepts, else None.

    Each ring must be a simple non-degenerate polygon (:func:`~.polygons.polygon_defect`); rings must not meet
    (not even at a point — split such a shape into several obstacles); every hole must lie inside the shell and
    outside every other hole.  Exact; ring pairs are found through outward-rounded edge boxes."""
    rings = [list(shell)] + [list(h) for h in holes]
    names = ["shell"] + [f"holes[{i}]" for i in range(len(holes))]
    for name, ring in zip(names, rings):
        why = polygon_defect(K, ring)
        if why is not None:
            return name, f"not a simple non-degenerate polygon: {why}"
    edges, boxes = _edge_boxes(K, rings)
    for i, j in overlapping_box_pairs(boxes).tolist():
        (ka, ia, a, b), (kb, ib, c, d) = edges[i], edges[j]
        if ka != kb and segments_intersect(K, a, b, c, d):
            return names[kb], f"edge {ib} meets edge {ia} of the {names[ka]} (rings must not touch)"
    # rings do not meet, so one vertex tells whether a hole lies inside another ring; only rings whose box holds
    # (an enclosure of) that vertex are asked
    ring_boxes = _ring_boxes(edges, boxes, len(rings))
    for h, hole in enumerate(holes):
        if point_in_polygon(K, hole[0], shell) >= 0:
            return f"holes[{h}]", "the hole is not inside the shell"
        (xlo, xhi), (ylo, yhi) = K.interval(hole[0][0]), K.interval(hole[0][1])
        b = ring_boxes[1:]
        near = np.nonzero((b[:, 0] <= xhi) & (b[:, 2] >= xlo) & (b[:, 1] <= yhi) & (b[:, 3] >= ylo))[0].tolist()
        for g in near:
            if g != h and point_in_polygon(K, hole[0], holes[g]) < 0:
                return f"holes[{h}]", f"the hole lies inside holes[{g}]"
    return None


def _ring_boxes(edges, boxes, n_rings):
    """Per ring, the union of its edges' boxes ``[xmin, ymin, xmax, ymax]``."""
    ring_of = np.array([e[0] for e in edges])
    out = np.empty((n_rings, 4))
    for k in range(n_rings):
        bk = boxes[ring_of == k]
        out[k] = (bk[:, 0].min(), bk[:, 1].min(), bk[:, 2].max(), bk[:, 3].max())
    return out


def _cut_end(K, v, up, edges, boxes):
    """The first ring point met by the vertical ray from v, a hole's top vertex (``up``) or bottom vertex:
    ``(point, indices of the edges it lies on)``.  Only points strictly beyond v count — nothing of v's own ring
    is beyond its top or bottom vertex, so the ray leaves v into the polygon's interior."""
    c = v[0]
    lo, hi = K.interval(c)
    ylo, yhi = K.interval(v[1])
    # edges the line x = c may meet beyond v (boxes are outward-rounded), nearest box first: once the best exact
    # hit is nearer than the next box, no later edge can be nearer
    if up:
        mask = (boxes[:, 0] <= hi) & (boxes[:, 2] >= lo) & (boxes[:, 3] >= ylo)
        near_end = boxes[:, 1]
    else:
        mask = (boxes[:, 0] <= hi) & (boxes[:, 2] >= lo) & (boxes[:, 1] <= yhi)
        near_end = -boxes[:, 3]
    cand = np.nonzero(mask)[0]
    cand = cand[np.argsort(near_end[cand], kind="stable")].tolist()
    best, best_edges, best_far = None, [], np.inf
    sgn = 1 if up else -1
    for e in cand:
        if near_end[e] > best_far:
            break
        _, _, a, b = edges[e]
        dx_a, dx_b = K.sign(a[0] - c), K.sign(b[0] - c)
        if dx_a * dx_b > 0:
            continue  # both ends strictly on one side of the line
        if dx_a == 0 and dx_b == 0:
            # on the line: its end nearest to v beyond v
            ys = [p[1] for p in (a, b) if sgn * K.sign(p[1] - v[1]) > 0]
            if not ys:
                continue
            y = ys[0] if len(ys) == 1 else (ys[0] if sgn * K.sign(ys[1] - ys[0]) > 0 else ys[1])
        elif dx_a == 0:
            y = a[1]
        elif dx_b == 0:
            y = b[1]
        else:
            y = a[1] + (c - a[0]) * (b[1] - a[1]) / (b[0] - a[0])
        if sgn * K.sign(y - v[1]) <= 0:
            continue
        if best is None or sgn * K.sign(best - y) > 0:
            best, best_edges = y, [e]
            best_far = K.interval(y)[1] if up else -K.interval(y)[0]
        elif K.sign(best - y) == 0:
            best_edges.append(e)
    if best is None:
        raise AssertionError("a vertical ray from a hole left the shell")  # the hole is inside the shell
    return (c, best), best_edges


def decompose_polygon_with_holes(K, shell, holes) -> list:
    """Simple polygons (counter-clockwise vertex lists) whose closed union is the closed polygon with holes.

    The rings must satisfy :func:`rings_defect` (None).  Without holes the shell itself is returned.  Exact in
    the exact and symbolic kernels (cut points are rational functions of the input)."""
    shell = _ccw(K, shell, True)
    if not holes:
        return [shell]
    holes = [_ccw(K, h, False) for h in holes]  # interior of the polygon on the left of every ring edge
    rings = [shell] + holes
    edges, boxes = _edge_boxes(K, rings)

    def key(p):
        return (p[0], p[1])

    # ----- the cuts ---------------------------------------------------------------------------------------------
    splits = {e: [] for e in range(len(edges))}  # edge → points strictly inside it where a cut ends
    cuts = set()
    for k in range(1, len(rings)):
        ring = rings[k]
        ymax = max(range(len(ring)), key=cmp_to_key(lambda i, j: K.cmp(ring[i][1], ring[j][1])
                                                      or K.cmp(ring[j][0], ring[i][0])))
        ymin = min(range(len(ring)), key=cmp_to_key(lambda i, j: K.cmp(ring[i][1], ring[j][1])
                                                      or K.cmp(ring[j][0], ring[i][0])))
        for v, up in ((ring[ymax], True), (ring[ymin], False)):
            p, on = _cut_end(K, v, up, edges, boxes)
            for e in on:
                _, _, a, b = edges[e]
                if key(p) != key(a) and key(p) != key(b):
                    splits[e].append(p)
            cuts.add(frozenset((key(v), key(p))))

    # ----- the plane graph: subdivided ring edges (one direction: the polygon's interior on the left) and cuts
    # (both directions) -------------------------------------------------------------------------------------------
    neighbours: dict = {}
    interior_half_edges = []

    def link(u, w):
        neighbours.setdefault(u, set()).add(w)
        neighbours.setdefault(w, set()).add(u)

    for e, (_, _, a, b) in enumerate(edges):
        pts = sorted(set(map(key, splits[e])), key=cmp_to_key(
            lambda p, q: K.sign((p[0] - q[0]) * (b[0] - a[0]) + (p[1] - q[1]) * (b[1] - a[1]))))
        chain = [key(a)] + pts + [key(b)]
        for u, w in zip(chain, chain[1:]):
            link(u, w)
            interior_half_edges.append((u, w))
    for cut in cuts:
        u, w = tuple(cut)
        link(u, w)
        interior_half_edges += [(u, w), (w, u)]

    cmp = _direction_cmp(K)
    order = {}
    for w, nb in neighbours.items():
        ring_order = sorted(nb, key=cmp_to_key(lambda p, q: cmp((p[0] - w[0], p[1] - w[1]),
                                                                (q[0] - w[0], q[1] - w[1]))))
        order[w] = {u: ring_order[i - 1] for i, u in enumerate(ring_order)}  # u → next neighbour clockwise

    # ----- faces: walking with the face on the left, at w coming from u turn to the next neighbour clockwise ----
    pieces, used = [], set()
    for h in interior_half_edges:
        if h in used:
            continue
        face = []
        u, w = h
        while (u, w) not in used:
            used.add((u, w))
            face.append(u)
            u, w = w, order[w][u]
        pieces.append(face)

    # ----- exact checks of the result ----------------------------------------------------------------------------
    total = signed_area2(K, shell) + sum((signed_area2(K, h) for h in holes), K.zero)  # holes are clockwise
    got = sum((signed_area2(K, p) for p in pieces), K.zero)
    if K.sign(got - total) != 0:
        raise AssertionError("hole decomposition: the pieces' areas do not add up")
    for p in pieces:
        if polygon_defect(K, p) is not None or polygon_orientation(K, p) <= 0:
            raise AssertionError(f"hole decomposition produced a non-simple piece: {polygon_defect(K, p)}")
    return pieces
