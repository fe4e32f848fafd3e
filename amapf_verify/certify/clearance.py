"""Obstacle clearance: every point of every piece at distance ≥ r from the obstacle region (the union of the true
polygons, edges and interiors — eq. 1, B_r(x) ∩ O = ∅) and at distance ≥ r inside ``bounds``.

A piece is at distance ≥ r from a polygon exactly when it is at distance ≥ r from every edge and does not lie
inside it (a piece at positive distance from every edge crosses none, so one of its points tells inside from out).
"""

from __future__ import annotations

import numpy as np

from ..geometry.arcs import arc_contains_direction
from ..geometry.containment import point_in_polygon
from ..geometry.distances import sq_dist_piece_segment
from ..geometry.pieces import Arc, Segment
from ..geometry.predicates import points_equal
from ..numbers.filtered import judge
from ..numbers.interval import IntervalArray, enclose
from .certificate import Violation, depth_in_r, measure, shortfall
from .filter import points_ia, sq_dist_points_segments


class Obstacles:
    """The instance's polygons and bounds in kernel K, with interval arrays of their edges for the filter."""

    def __init__(self, K, instance):
        self.K = K
        self.polys = [[(K.num(x), K.num(y)) for x, y in poly] for poly in instance.obstacles]
        self.shape_of = instance.shape_of  # piece → obstacle as given (a polygon with holes is several pieces)
        self.edges = [(k, poly[i], poly[(i + 1) % len(poly)]) for k, poly in enumerate(self.polys)
                      for i in range(len(poly))]
        self.bounds = None
        if instance.bounds is not None:
            (x0, y0), (x1, y1) = instance.bounds
            self.bounds = (K.num(x0), K.num(y0), K.num(x1), K.num(y1))
        if self.edges:
            self.ea = points_ia(K, [e[1] for e in self.edges])
            self.eb = points_ia(K, [e[2] for e in self.edges])
        # polygon bounding boxes as doubles enclosing them (outward-rounded through intervals)
        self.boxes = []
        for poly in self.polys:
            xs, ys = points_ia(K, poly)
            self.boxes.append((xs.lo.min(), ys.lo.min(), xs.hi.max(), ys.hi.max()))


def _t(ia: IntervalArray) -> IntervalArray:
    return ia.like(ia.lo.T, ia.hi.T)


def _orient(ax, ay, bx, by, cx, cy) -> IntervalArray:
    """cross(b − a, c − a) with a, b rows (k × 1) and c columns (1 × E) or any broadcastable shapes."""
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


def _col(ia: IntervalArray) -> IntervalArray:
    return ia.like(ia.lo[None, :], ia.hi[None, :])


def _row(ia: IntervalArray) -> IntervalArray:
    return ia.like(ia.lo[:, None], ia.hi[:, None])


def _same_side(o1: IntervalArray, o2: IntervalArray):
    return ((o1.lo > 0) & (o2.lo > 0)) | ((o1.hi < 0) & (o2.hi < 0))


def enclose_pieces_edges(K, obs: Obstacles, pieces) -> IntervalArray:
    """Enclosures (pieces × edges) of the squared piece-to-edge distance.  Segments: the four end-to-other
    distances, or [0, ·] unless one segment is decided strictly on one side of the other's line.  Arcs: at least
    (dist(centre, edge) − ρ)², at most the distance of either end of the arc."""
    k, E = len(pieces), len(obs.edges)
    lo, hi = np.zeros((k, E)), np.full((k, E), np.inf)
    (eax, eay), (ebx, eby) = obs.ea, obs.eb
    seg_idx = [i for i, p in enumerate(pieces) if isinstance(p, Segment)]
    arc_idx = [i for i, p in enumerate(pieces) if isinstance(p, Arc)]
    if seg_idx:
        sax, say = points_ia(K, [pieces[i].start for i in seg_idx])
        sbx, sby = points_ia(K, [pieces[i].end for i in seg_idx])
        d1 = _t(sq_dist_points_segments(eax, eay, ebx, eby, sax, say))
        d2 = _t(sq_dist_points_segments(eax, eay, ebx, eby, sbx, sby))
        d3 = sq_dist_points_segments(sax, say, sbx, sby, eax, eay)
        d4 = sq_dist_points_segments(sax, say, sbx, sby, ebx, eby)
        m4 = d1.minimum(d2).minimum(d3).minimum(d4)
        # a point piece (an idle agent, a zero-length segment) is just its point: the edge ends measured against a
        # zero-length segment would only widen the enclosure (its direction is undefined in intervals)
        point = np.array([points_equal(K, pieces[i].start, pieces[i].end) for i in seg_idx])[:, None]
        m4 = m4.like(np.where(point, d1.lo, m4.lo), np.where(point, d1.hi, m4.hi))
        A, B, C, D = (_row(sax), _row(say)), (_row(sbx), _row(sby)), (_col(eax), _col(eay)), (_col(ebx), _col(eby))
        apart = (_same_side(_orient(*A, *B, *C), _orient(*A, *B, *D))
                 | _same_side(_orient(*C, *D, *A), _orient(*C, *D, *B)))
        lo[seg_idx] = np.where(apart, m4.lo, 0.0)
        hi[seg_idx] = m4.hi
    if arc_idx:
        cx, cy = points_ia(K, [pieces[i].center for i in arc_idx])
        aax, aay = points_ia(K, [pieces[i].start for i in arc_idx])
        abx, aby = points_ia(K, [pieces[i].end for i in arc_idx])
        rho = _row(enclose(K, [pieces[i].radius_sq for i in arc_idx]).sqrt())
        centre = _t(sq_dist_points_segments(eax, eay, ebx, eby, cx, cy)).sqrt()
        lower = (centre - rho).nonneg().square()
        ends = _t(sq_dist_points_segments(eax, eay, ebx, eby, aax, aay)).minimum(
            _t(sq_dist_points_segments(eax, eay, ebx, eby, abx, aby)))
        lo[arc_idx], hi[arc_idx] = lower.lo, ends.hi
    return obs.ea[0].like(lo, hi)


def check_clearance(K, obs: Obstacles, items, r_sq, radius, minimum, out):
    """``items``: (move index | None, agent, piece index, piece) for every piece of the plan (order-independent,
    so all pieces go through the filter in one batch).  Appends clearance violations — one per piece and
    polygon, at its nearest edge — and bounds violations, and offers the minimum.  Returns exact evaluations."""
    if not items:
        return 0
    ps = [it[3] for it in items]

    def where_of(i, obstacle):
        move_index, agent, piece_index, _ = items[i]
        named = obs.shape_of(obstacle) if isinstance(obstacle, int) else obstacle
        return {"move": move_index, "agent": agent, "piece": piece_index, "obstacle": named}

    exact_count = 0
    worst: dict = {}  # (piece, polygon) -> smallest violating squared distance
    if obs.edges:
        enclosure = enclose_pieces_edges(K, obs, ps)

        def exact_sq(i, j):
            _, a, b = obs.edges[j]
            return sq_dist_piece_segment(K, ps[i], a, b)

        def violated(i, j, sq):
            key = (i, obs.edges[j][0])
            if key not in worst or K.cmp(sq, worst[key]) < 0:
                worst[key] = sq

        exact_count += judge(K, enclosure, r_sq, exact_sq, violated, minimum,
                             lambda i, j: where_of(i, obs.edges[j][0]))
        # a piece far from every edge of a polygon may still lie inside it
        ax, ay = points_ia(K, [p.start for p in ps])
        for poly_index, (x0, y0, x1, y1) in enumerate(obs.boxes):
            maybe = ~((ax.hi < x0) | (ax.lo > x1) | (ay.hi < y0) | (ay.lo > y1))
            for i in np.nonzero(maybe)[0]:
                i = int(i)
                if (i, poly_index) in worst:
                    continue
                exact_count += 1
                if point_in_polygon(K, ps[i].start, obs.polys[poly_index]) < 0:
                    worst[(i, poly_index)] = K.zero
                    minimum.offer(K.zero, where_of(i, poly_index))
    for (i, poly_index), sq in sorted(worst.items(), key=lambda kv: kv[0]):
        w = where_of(i, poly_index)
        out.append(_violation(K, "clearance", w, sq, radius,
                              f"agent {w['agent']} comes within {{d}} of obstacle {w['obstacle']} "
                              f"(needs {K.to_str(radius)})"))
    if obs.bounds is not None:
        for i, p in enumerate(ps):
            wd = _wall_distance(K, obs.bounds, p)
            w = where_of(i, "bounds")
            sq = wd * wd if K.sign(wd) > 0 else K.zero
            minimum.offer(sq, w)
            if K.cmp(wd, radius) < 0:
                out.append(_violation(K, "bounds", w, sq, radius, f"agent {w['agent']} comes within {{d}} of the "
                                      f"workspace bounds (needs {K.to_str(radius)})"))
    return exact_count


def _violation(K, check, where, sq, required, template):
    d, gap = measure(K, sq, required)
    message = template.format(d=f"{K.to_float(d):.17g}")
    if message.endswith(")"):  # "(needs r)" → "(needs r; short by …)": the size of the violation
        message = message[:-1] + f"; {shortfall(K, gap, required)})"
    return Violation(check, message, **where, distance=K.to_str(d), distance_float=K.to_float(d),
                     required=K.to_str(required), gap=K.to_str(gap), gap_float=K.to_float(gap),
                     depth_r=depth_in_r(K, gap, required))


def piece_extremes(K, p) -> list:
    """Points of the piece where x or y is extreme: the ends, and for an arc its axis points in range."""
    pts = [p.start, p.end]
    if isinstance(p, Arc) and K.sign(p.radius_sq) > 0:
        rho = K.sqrt(p.radius_sq)
        for ux, uy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            if arc_contains_direction(K, p, (K.num(ux), K.num(uy))):
                pts.append((p.center[0] + ux * rho, p.center[1] + uy * rho))
    return pts


def _wall_distance(K, bounds, piece):
    """min over the piece of the distance to the nearest wall of the box (negative outside it)."""
    x0, y0, x1, y1 = bounds
    best = None
    for x, y in piece_extremes(K, piece):
        for w in (x - x0, x1 - x, y - y0, y1 - y):
            if best is None or K.cmp(w, best) < 0:
                best = w
    return best
