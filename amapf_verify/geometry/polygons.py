"""Polygons and the obstacle region (their union): point location, distances, simplicity, wrap vertices.

A polygon is a list of vertices (either orientation, no closing repeat).  The obstacle region O is the union of
the instance's polygons, which may touch or overlap (grid maps are unions of many touching squares):

* distances to O are minima over the polygons (each polygon closed: boundary and interior, so 0 inside);
* a point is inside O when it is inside some polygon — or on boundaries only, but with the polygons' angular
  sectors at the point covering every direction (the shared edge of two touching squares is interior to O);
* :func:`wrap_vertices` gives the vertices of O's boundary where O is locally convex — the only points a shortest
  path (geodesic) can bend round — decided exactly from the sectors the polygons cover at each vertex, so that the
  inner corners and shared edges of touching squares never count.
"""

from __future__ import annotations

from functools import cmp_to_key

import numpy as np

from .arcs import is_point_arc
from .containment import point_in_polygon
from .distances import sq_dist_point_segment, sq_dist_segment_arc, sq_dist_segment_segment
from .pieces import Arc
from .predicates import (cross, dot, in_ccw_sweep, kmin, on_segment_if_collinear, orientation, point_on_segment,
                         points_equal, segments_intersect, vsub)


# ----- one polygon ------------------------------------------------------------------------------------------
def signed_area2(K, poly):
    """Twice the signed area (shoelace): > 0 counter-clockwise, < 0 clockwise, 0 degenerate."""
    n = len(poly)
    total = K.zero
    for i in range(n):
        p, q = poly[i], poly[(i + 1) % n]
        total = total + (p[0] * q[1] - p[1] * q[0])
    return total


def polygon_orientation(K, poly) -> int:
    """+1 counter-clockwise, −1 clockwise, 0 zero area."""
    return K.sign(signed_area2(K, poly))


def edges(poly):
    n = len(poly)
    return [(poly[i], poly[(i + 1) % n]) for i in range(n)]


def sq_dist_point_polygon(K, p, poly):
    """|p − P|² for the closed polygon P: 0 inside or on the boundary, else the least edge distance."""
    if point_in_polygon(K, p, poly) <= 0:
        return K.zero
    return kmin(K, [sq_dist_point_segment(K, p, a, b) for a, b in edges(poly)])


def sq_dist_segment_polygon(K, a, b, poly):
    """|[a, b] − P|²: 0 when the segment meets the boundary or lies inside, else the least edge distance."""
    if point_in_polygon(K, a, poly) <= 0:
        return K.zero
    best = None
    for c, d in edges(poly):
        v = sq_dist_segment_segment(K, a, b, c, d)
        if K.sign(v) == 0:
            return v
        if best is None or K.cmp(v, best) < 0:
            best = v
    return best


def segment_polygon_at_least(K, a, b, poly, bound_sq) -> bool:
    """|[a, b] − P|² ≥ bound_sq (> 0) for the closed polygon P, decided without forming the minimum.

    The same answer as ``K.cmp(sq_dist_segment_polygon(K, a, b, poly), bound_sq) >= 0`` (a minimum is ≥ the bound
    exactly when every candidate is): a outside P, and for every edge no meeting with the segment and each of the
    four endpoint-to-segment distances ≥ the bound.  Why not the minimum: candidates that are equal — the vertex
    shared by two edges, or the same nearest pair found from both segments — are equal values built as different
    expressions, and deciding such a tie exactly costs a sign at the separation bound (10⁵ bits for a junction
    with nested radicals); against the bound each candidate is one comparison that is rarely a tie."""
    if point_in_polygon(K, a, poly) <= 0:
        return False  # inside or on the boundary: the distance is 0 < bound_sq
    return all(segment_edge_at_least(K, a, b, c, d, bound_sq) for c, d in edges(poly))


def segment_edge_at_least(K, a, b, c, d, bound_sq) -> bool:
    """|[a, b] − [c, d]|² ≥ bound_sq (> 0): the segments do not meet and each endpoint-to-segment distance is at
    least the bound (:func:`~.distances.sq_dist_segment_segment`'s four candidates, without their minimum)."""
    if segments_intersect(K, a, b, c, d):
        return False
    return (K.cmp(sq_dist_point_segment(K, a, c, d), bound_sq) >= 0
            and K.cmp(sq_dist_point_segment(K, b, c, d), bound_sq) >= 0
            and K.cmp(sq_dist_point_segment(K, c, a, b), bound_sq) >= 0
            and K.cmp(sq_dist_point_segment(K, d, a, b), bound_sq) >= 0)


def sq_dist_arc_polygon(K, arc: Arc, poly):
    """|arc − P|²: 0 when the arc meets the boundary or lies inside (its start inside), else the least edge
    distance (:func:`~amapf_verify.geometry.distances.sq_dist_segment_arc`)."""
    if point_in_polygon(K, arc.start, poly) <= 0:
        return K.zero
    if is_point_arc(K, arc):
        return sq_dist_point_polygon(K, arc.start, poly)
    best = None
    for c, d in edges(poly):
        v = sq_dist_segment_arc(K, c, d, arc)  # exactly 0 when the edge meets the arc
        if K.sign(v) == 0:
            return v
        if best is None or K.cmp(v, best) < 0:
            best = v
    return best


def polygon_defect(K, poly) -> "str | None":
    """Why the polygon is not simple and non-degenerate, or None when it is.

    Checks, exactly, in this order: at least 3 vertices; no repeated vertex; adjacent edges meet only at their
    shared vertex (no spike doubling back along itself); non-adjacent edges do not meet at all; non-zero area.  Edge pairs whose
    outward-rounded bounding boxes are disjoint are skipped (a rigorous float prefilter) — O(n²) boxes in numpy,
    exact tests only on the overlapping pairs."""
    n = len(poly)
    if n < 3:
        return f"a polygon needs at least 3 vertices, got {n}"
    # repeated vertices: exact keys when the coordinates are hashable (rationals), else pairwise
    try:
        seen = {}
        for i, v in enumerate(poly):
            key = (v[0], v[1])
            if key in seen:
                return f"vertex {i} repeats vertex {seen[key]}"
            seen[key] = i
    except TypeError:
        for i in range(n):
            for j in range(i):
                if points_equal(K, poly[i], poly[j]):
                    return f"vertex {i} repeats vertex {j}"
    for i in range(n):
        a, b, c = poly[i], poly[(i + 1) % n], poly[(i + 2) % n]
        if orientation(K, a, b, c) == 0 and K.sign(dot(vsub(b, a), vsub(c, b))) < 0:
            return f"edges {i} and {(i + 1) % n} overlap (the boundary doubles back at vertex {(i + 1) % n})"
    if n > 3:
        crossing = _first_crossing_edges(K, poly)
        if crossing is not None:
            return f"edges {crossing[0]} and {crossing[1]} intersect (the polygon is not simple)"
    if polygon_orientation(K, poly) == 0:
        return "zero area"
    return None


def overlapping_box_pairs(boxes):
    """Index pairs i < j of closed boxes ``[xmin, ymin, xmax, ymax]`` (rows) that overlap, in (i, j) order: an
    STRtree query on their envelopes — comparisons of the doubles as given, so exact for the boxes."""
    import shapely

    boxes = np.asarray(boxes, dtype=float).reshape(-1, 4)
    if len(boxes) < 2:
        return np.zeros((0, 2), dtype=np.int64)
    geoms = shapely.box(boxes[:, 0], boxes[:, 1], boxes[:, 2], boxes[:, 3])
    i, j = shapely.STRtree(geoms).query(geoms)
    keep = i < j
    pairs = np.stack([i[keep], j[keep]], axis=1)
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]


def _first_crossing_edges(K, poly):
    """The first pair (i, j) of non-adjacent edges that meet, or None (edge pairs found through their
    outward-rounded boxes: all pairs in numpy for small polygons, an STRtree for large ones)."""
    n = len(poly)
    box = _edge_boxes(K, poly)
    lo_x = np.minimum(box[0], box[2])
    hi_x = np.maximum(box[1], box[3])
    lo_y = np.minimum(box[4], box[6])
    hi_y = np.maximum(box[5], box[7])
    if n > 512:  # the n × n tables below would take n² memory
        pairs = overlapping_box_pairs(np.stack([lo_x, lo_y, hi_x, hi_y], axis=1))
        pairs = pairs[pairs[:, 1] - pairs[:, 0] >= 2]
        ii, jj = pairs[:, 0], pairs[:, 1]
    else:
        overlap = ((lo_x[:, None] <= hi_x[None, :]) & (lo_x[None, :] <= hi_x[:, None])
                   & (lo_y[:, None] <= hi_y[None, :]) & (lo_y[None, :] <= hi_y[:, None]))
        ii, jj = np.nonzero(np.triu(overlap, 2))
    for i, j in zip(ii.tolist(), jj.tolist()):
        if i == 0 and j == n - 1:
            continue  # adjacent through the closing edge
        if segments_intersect(K, poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n]):
            return (i, j)
    return None


def _edge_boxes(K, poly):
    """Outward-rounded float enclosures of each edge's endpoint coordinates: arrays
    (ax_lo, ax_hi, bx_lo, bx_hi, ay_lo, ay_hi, by_lo, by_hi)."""
    ivx = [K.interval(v[0]) for v in poly]
    ivy = [K.interval(v[1]) for v in poly]
    x = np.array(ivx, dtype=float).reshape(-1, 2)
    y = np.array(ivy, dtype=float).reshape(-1, 2)
    xn, yn = np.roll(x, -1, axis=0), np.roll(y, -1, axis=0)
    return (x[:, 0], x[:, 1], xn[:, 0], xn[:, 1], y[:, 0], y[:, 1], yn[:, 0], yn[:, 1])


# ----- local structure of the union at a point --------------------------------------------------------------
def polygon_sectors_at(K, v, poly):
    """The closed angular sectors of the polygon at the point v, as ccw sweeps ``(from_dir, to_dir)``.

    ``"interior"`` when v is strictly inside; ``[]`` when v is outside; on an edge's interior the half-plane on the
    polygon's side; at a vertex the sweep from the next edge to the previous one (ccw polygons) or the reverse
    (cw).  Orientation decides the side exactly; a vertex with collinear edges gives a half turn."""
    n = len(poly)
    loc = point_in_polygon(K, v, poly)
    if loc < 0:
        return "interior"
    if loc > 0:
        return []
    ccw = polygon_orientation(K, poly) > 0
    for i in range(n):
        if points_equal(K, v, poly[i]):
            e_next = vsub(poly[(i + 1) % n], v)
            e_prev = vsub(poly[i - 1], v)
            return [(e_next, e_prev) if ccw else (e_prev, e_next)]
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        if point_on_segment(K, v, a, b):
            fwd, back = vsub(b, a), vsub(a, b)
            return [(fwd, back) if ccw else (back, fwd)]
    raise AssertionError("point on the boundary but on no edge")  # point_in_polygon said 0: unreachable


def _direction_cmp(K):
    """Exact angular order of non-zero directions, starting at +x and going counter-clockwise."""

    def half(u):
        sy = K.sign(u[1])
        return 0 if sy > 0 or (sy == 0 and K.sign(u[0]) > 0) else 1

    def cmp(u, v):
        hu, hv = half(u), half(v)
        if hu != hv:
            return hu - hv
        return -K.sign(cross(u, v))

    return cmp


def _sectors_cover_everything(K, sectors) -> bool:
    """Do the closed ccw sectors cover every direction?  Every gap between consecutive sector bounds (the four
    axis directions added, so each gap is < π) is tested at a direction strictly inside it — u + v, a positive
    combination — against the sectors."""
    dirs = [s for sec in sectors for s in sec] + [(1, 0), (0, 1), (-1, 0), (0, -1)]
    cmp = _direction_cmp(K)
    dirs.sort(key=cmp_to_key(cmp))
    uniq = [dirs[0]]
    for d in dirs[1:]:
        if cmp(uniq[-1], d) != 0:
            uniq.append(d)
    for k, u in enumerate(uniq):
        v = uniq[(k + 1) % len(uniq)]
        mid = (u[0] + v[0], u[1] + v[1])
        if not any(in_ccw_sweep(K, s, e, mid) for s, e in sectors):
            return False
    return True


def _convex_hull_sector(K, sectors):
    """When the sectors all fit in a convex cone of angle < π, that cone as ``(from_dir, to_dir)``; else None.

    All sectors must be convex (cross(from, to) > 0); the hull's clockwise bound is one of the sector starts s*
    such that every bound direction x lies in the half-open half-plane [s*, s* + π); its other bound is the most
    counter-clockwise such x."""
    for s, e in sectors:
        if K.sign(cross(s, e)) <= 0:
            return None  # a half-plane or a reflex corner: not locally convex
    bounds = [x for sec in sectors for x in sec]
    for s_star, _ in sectors:
        ok = True
        for x in bounds:
            c = K.sign(cross(s_star, x))
            if c < 0 or (c == 0 and K.sign(dot(s_star, x)) < 0):
                ok = False
                break
        if not ok:
            continue
        e_star = bounds[0]
        for x in bounds[1:]:
            if K.sign(cross(e_star, x)) > 0:
                e_star = x
        if K.sign(cross(s_star, e_star)) <= 0:
            return None
        return (s_star, e_star)
    return None


class ObstacleRegion:
    """The union of (possibly touching or overlapping) polygons, with a rigorous float bounding-box index so that
    each query runs the exact predicates only against polygons whose box can matter."""

    def __init__(self, K, polygons):
        self.K = K
        self.polygons = [list(p) for p in polygons]
        boxes = []
        for poly in self.polygons:
            xs = [K.interval(v[0]) for v in poly]
            ys = [K.interval(v[1]) for v in poly]
            boxes.append((min(x[0] for x in xs), max(x[1] for x in xs), min(y[0] for y in ys),
                          max(y[1] for y in ys)))
        self.boxes = np.array(boxes, dtype=float).reshape(-1, 4)
        self._orientation = {}
        try:  # exact point → vertex index, per polygon: sectors at a polygon's own vertex need no point location
            self._vertex_index = [{(v[0], v[1]): i for i, v in enumerate(poly)} for poly in self.polygons]
        except TypeError:  # unhashable numbers: always locate
            self._vertex_index = None

    def sectors_at(self, v, k):
        """:func:`polygon_sectors_at` of polygon k at v, directly when v is one of its vertices."""
        idx = None
        if self._vertex_index is not None:
            try:
                idx = self._vertex_index[k].get((v[0], v[1]))
            except TypeError:
                idx = None
        if idx is None:
            return polygon_sectors_at(self.K, v, self.polygons[k])
        poly = self.polygons[k]
        if k not in self._orientation:
            self._orientation[k] = polygon_orientation(self.K, poly) > 0
        e_next, e_prev = vsub(poly[(idx + 1) % len(poly)], v), vsub(poly[idx - 1], v)
        return [(e_next, e_prev) if self._orientation[k] else (e_prev, e_next)]

    def candidates(self, p):
        """Indices of the polygons whose box contains (an enclosure of) p."""
        if not len(self.boxes):
            return []
        x, y = self.K.interval(p[0]), self.K.interval(p[1])
        b = self.boxes
        mask = (b[:, 0] <= x[1]) & (x[0] <= b[:, 1]) & (b[:, 2] <= y[1]) & (y[0] <= b[:, 3])
        return np.nonzero(mask)[0].tolist()

    def locate(self, p) -> int:
        """−1 in the interior of the union, 0 on its boundary, 1 outside (see module docstring)."""
        sectors = []
        for k in self.candidates(p):
            sec = self.sectors_at(p, k)
            if sec == "interior":
                return -1
            sectors.extend(sec)
        if not sectors:
            return 1
        return -1 if _sectors_cover_everything(self.K, sectors) else 0

    def _box_lower_bounds(self, lo_x, hi_x, lo_y, hi_y):
        """Rigorous float lower bounds of the squared distance from the box [lo_x, hi_x] × [lo_y, hi_y] to each
        polygon's box (gaps rounded down, the square sum shrunk by a few ulps)."""
        b = self.boxes
        with np.errstate(over="ignore", invalid="ignore"):
            gx = np.maximum(np.maximum(np.nextafter(b[:, 0] - hi_x, -np.inf), np.nextafter(lo_x - b[:, 1], -np.inf)),
                            0.0)
            gy = np.maximum(np.maximum(np.nextafter(b[:, 2] - hi_y, -np.inf), np.nextafter(lo_y - b[:, 3], -np.inf)),
                            0.0)
            return (gx * gx + gy * gy) * (1 - 2.0 ** -50)

    def _pruned_min(self, lower, exact_distance):
        """min over polygons of exact_distance(poly), visiting polygons by increasing box bound and stopping once
        the bound exceeds (the upper end of an enclosure of) the best distance found — never a float decision."""
        K = self.K
        best, best_hi = None, np.inf
        for k in np.argsort(lower, kind="stable").tolist():
            if lower[k] > best_hi:
                break
            v = exact_distance(self.polygons[k])
            if K.sign(v) == 0:
                return v
            if best is None or K.cmp(v, best) < 0:
                best, best_hi = v, K.interval(v)[1]
        if best is None:
            raise ValueError("distance to an empty obstacle region")
        return best

    def _bounds_of_points(self, pts):
        xs = [self.K.interval(p[0]) for p in pts]
        ys = [self.K.interval(p[1]) for p in pts]
        return min(x[0] for x in xs), max(x[1] for x in xs), min(y[0] for y in ys), max(y[1] for y in ys)

    def sq_dist_point(self, p):
        """|p − O|²: minimum over the polygons, pruned by their boxes."""
        lower = self._box_lower_bounds(*self._bounds_of_points([p]))
        return self._pruned_min(lower, lambda poly: sq_dist_point_polygon(self.K, p, poly))

    def sq_dist_segment(self, a, b):
        """|[a, b] − O|² (the segment lies in the box of its ends)."""
        lower = self._box_lower_bounds(*self._bounds_of_points([a, b]))
        return self._pruned_min(lower, lambda poly: sq_dist_segment_polygon(self.K, a, b, poly))

    def sq_dist_arc(self, arc):
        """|arc − O|² (the arc lies in the box of its circle)."""
        K = self.K
        rho = np.float64(K.interval(arc.radius_sq)[1]) ** 0.5 * (1 + 2.0 ** -50)
        cx, cy = K.interval(arc.center[0]), K.interval(arc.center[1])
        down, up = (lambda v: np.nextafter(v, -np.inf)), (lambda v: np.nextafter(v, np.inf))
        lower = self._box_lower_bounds(down(cx[0] - rho), up(cx[1] + rho), down(cy[0] - rho), up(cy[1] + rho))
        return self._pruned_min(lower, lambda poly: sq_dist_arc_polygon(K, arc, poly))

    def wrap_vertices(self, detailed: bool = False):
        """See :func:`wrap_vertices`."""
        K = self.K
        out = []
        seen = set()
        seen_unhashable = []
        for poly in self.polygons:
            for v in poly:
                try:
                    key = (v[0], v[1])
                    hash(key)
                    if key in seen:
                        continue
                    seen.add(key)
                except TypeError:
                    if any(points_equal(K, v, w) for w in seen_unhashable):
                        continue
                    seen_unhashable.append(v)
                sectors = []
                interior = False
                for k in self.candidates(v):
                    sec = self.sectors_at(v, k)
                    if sec == "interior":
                        interior = True
                        break
                    sectors.extend(sec)
                if interior or not sectors:
                    continue
                hull = _convex_hull_sector(K, sectors)
                if hull is not None:
                    out.append((v, hull[0], hull[1]) if detailed else v)
        return out


# ----- the region as free functions -------------------------------------------------------------------------
def point_in_region(K, p, polygons) -> int:
    """−1 in the interior of the union of the polygons, 0 on its boundary, 1 outside."""
    return ObstacleRegion(K, polygons).locate(p)


def sq_dist_point_region(K, p, polygons):
    """|p − O|², the minimum over the polygons (0 inside or touching)."""
    return ObstacleRegion(K, polygons).sq_dist_point(p)


def sq_dist_segment_region(K, a, b, polygons):
    return ObstacleRegion(K, polygons).sq_dist_segment(a, b)


def sq_dist_arc_region(K, arc, polygons):
    return ObstacleRegion(K, polygons).sq_dist_arc(arc)


def wrap_vertices(K, polygons, detailed: bool = False):
    """The vertices of the obstacle region's boundary where the region is locally convex — the only points a
    geodesic can bend round (the centres of its arcs).

    At each distinct vertex v the polygons whose closure holds v contribute closed sectors (a vertex corner, or a
    half-plane when v lies inside one of their edges); v is a wrap vertex iff it is interior to no polygon and all
    these sectors fit in one convex cone of angle < π.  So touching squares of a grid map contribute only the
    outer convex corners of their union: shared edges (half-planes), inner corners (≥ π) and checkerboard pinches
    (two opposite quadrants, hull ≥ π) are excluded, exactly.  In order of first appearance, without repeats;
    ``detailed=True`` gives ``(v, from_dir, to_dir)`` with the obstacle's cone at v (a ccw sweep)."""
    return ObstacleRegion(K, polygons).wrap_vertices(detailed)
