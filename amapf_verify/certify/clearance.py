"""Obstacle clearance: every point of every piece at distance ≥ r from the obstacle region (the union of the true
polygons, edges and interiors — eq. 1, B_r(x) ∩ O = ∅) and at distance ≥ r inside ``bounds``.

A piece is at distance ≥ r from a polygon exactly when it is at distance ≥ r from every edge and does not lie
inside it (a piece at positive distance from every edge crosses none, so one of its points tells inside from out).

Only what is near is measured: the piece–edge pairs whose boxes come within a reach of a few r (shapely's STRtree,
:func:`~amapf_verify.geometry.batch.near_pairs`), enclosed in intervals, computed exactly where the enclosure cannot
decide; a far pair can neither violate nor — once a nearer pair is known — hold the minimum.  A piece is located in
the polygons whose box holds its start (one array pass, exactly where that cannot tell), and measured against the
walls unless its box is surely farther from them than r and than the least distance so far.
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry.arcs import arc_contains_direction
from ..geometry.batch import PointsIv, near_pairs, points_in_polygon
from ..geometry.containment import point_in_polygon
from ..geometry.distances import sq_dist_piece_segment, sq_dist_point_segment
from ..geometry.pieces import Arc, Segment
from ..geometry.predicates import kmin, points_equal
from ..numbers.filtered import judge_pairs
from ..numbers.interval import IntervalArray, enclose
from .certificate import Minimum, Violation, depth_in_r, measure, shortfall
from .filter import boxes, points_ia, sq_dist_point_segment_pairs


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
            (ax, ay), (bx, by) = self.ea, self.eb
            self.ea_eb_hull = (ax.like(np.minimum(ax.lo, bx.lo), np.maximum(ax.hi, bx.hi)),
                               ay.like(np.minimum(ay.lo, by.lo), np.maximum(ay.hi, by.hi)))
        # polygon bounding boxes as doubles enclosing them (outward-rounded through intervals)
        self.boxes = []
        for poly in self.polys:
            xs, ys = points_ia(K, poly)
            self.boxes.append((xs.lo.min(), ys.lo.min(), xs.hi.max(), ys.hi.max()))


def _orient(ax, ay, bx, by, cx, cy) -> IntervalArray:
    """cross(b − a, c − a) with a, b rows (k × 1) and c columns (1 × E) or any broadcastable shapes."""
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


def _same_side(o1: IntervalArray, o2: IntervalArray):
    return ((o1.lo > 0) & (o2.lo > 0)) | ((o1.hi < 0) & (o2.hi < 0))


#: pairs of a piece and an edge whose boxes are farther apart than √PRUNE_FACTOR · r are not measured (they can
#: neither violate nor hold the minimum once a pair within that reach is found — until then the reach grows)
PRUNE_FACTOR = 16


class PieceArrays:
    """The pieces' ends (and arcs' centres and radii) as interval arrays, and their bounding boxes (an arc's is its
    whole circle's)."""

    def __init__(self, K, pieces):
        self.is_arc = np.array([isinstance(p, Arc) for p in pieces], dtype=bool)
        self.start = points_ia(K, [p.start for p in pieces])
        self.end = points_ia(K, [p.end for p in pieces])
        arcs = [p for p in pieces if isinstance(p, Arc)]
        (sx, sy), (ex, ey) = self.start, self.end
        x0, y0 = np.minimum(sx.lo, ex.lo), np.minimum(sy.lo, ey.lo)
        x1, y1 = np.maximum(sx.hi, ex.hi), np.maximum(sy.hi, ey.hi)
        if arcs:
            self.centre = points_ia(K, [p.center for p in arcs])
            self.rho = enclose(K, [p.radius_sq for p in arcs]).sqrt()
            (cx, cy), rho = self.centre, self.rho
            x0[self.is_arc], y0[self.is_arc] = (cx - rho).lo, (cy - rho).lo
            x1[self.is_arc], y1[self.is_arc] = (cx + rho).hi, (cy + rho).hi
            self.arc_row = np.cumsum(self.is_arc) - 1  # piece index → its row among the arcs
        self.boxes = (x0, y0, x1, y1)
        self.point = np.array([points_equal(K, p.start, p.end) for p in pieces], dtype=bool)


def _at(pts, idx):
    return pts[0].take(idx), pts[1].take(idx)


def enclose_pairs(K, obs: Obstacles, P: PieceArrays, rows, cols):
    """Enclosures of the squared distance from piece ``rows[t]`` to edge ``cols[t]``.  Segments: the four
    end-to-other distances, or [0, ·] unless one segment is decided strictly on one side of the other's line.
    Arcs: at least (dist(centre, edge) − ρ)², at most the distance of either end of the arc.

    Returns (enclosures, apart, candidates): for segment pairs ``apart[t]`` says the filter proved them apart (so
    they do not meet) and ``candidates[t]`` which of the four end-to-other distances may be the least — the ones
    :func:`exact_sq_segment_edge` then computes exactly."""
    lo, hi = np.zeros(len(rows)), np.full(len(rows), np.inf)
    apart_all, candidates = np.zeros(len(rows), dtype=bool), np.ones((len(rows), 4), dtype=bool)
    C, D = _at(obs.ea, cols), _at(obs.eb, cols)
    seg = ~P.is_arc[rows]
    if seg.any():
        r = rows[seg]
        A, B, Cs, Ds = _at(P.start, r), _at(P.end, r), _at(C, seg), _at(D, seg)
        # the candidates of geometry.distances.sq_dist_segment_segment, in its order: a, b to [c, d]; c, d to [a, b]
        d = [sq_dist_point_segment_pairs(*Cs, *Ds, *A), sq_dist_point_segment_pairs(*Cs, *Ds, *B),
             sq_dist_point_segment_pairs(*A, *B, *Cs), sq_dist_point_segment_pairs(*A, *B, *Ds)]
        m4 = d[0].minimum(d[1]).minimum(d[2]).minimum(d[3])
        # a point piece (an idle agent, a zero-length segment) is just its point: the edge ends measured against a
        # zero-length segment would only widen the enclosure (its direction is undefined in intervals)
        point = P.point[r]
        m4 = m4.like(np.where(point, d[0].lo, m4.lo), np.where(point, d[0].hi, m4.hi))
        apart = (_same_side(_orient(*A, *B, *Cs), _orient(*A, *B, *Ds))
                 | _same_side(_orient(*Cs, *Ds, *A), _orient(*Cs, *Ds, *B)))
        lo[seg], hi[seg] = np.where(apart, m4.lo, 0.0), m4.hi
        if K.exact:  # rigorous enclosures only: the float kernel keeps its own predicates, every candidate
            apart_all[seg] = apart
            # a candidate whose lower end exceeds another's upper end is surely not the least (NaN: keep all)
            keep = np.stack([x.lo for x in d], axis=1) <= np.min([x.hi for x in d], axis=0)[:, None]
            candidates[seg] = keep | ~keep.any(axis=1)[:, None]
    arc = ~seg
    if arc.any():
        r = rows[arc]
        Ca, Da = _at(C, arc), _at(D, arc)
        centre = sq_dist_point_segment_pairs(*Ca, *Da, *_at(P.centre, P.arc_row[r])).sqrt()
        lower = (centre - P.rho.take(P.arc_row[r])).nonneg().square()
        ends = sq_dist_point_segment_pairs(*Ca, *Da, *_at(P.start, r)).minimum(
            sq_dist_point_segment_pairs(*Ca, *Da, *_at(P.end, r)))
        lo[arc], hi[arc] = lower.lo, ends.hi
    return obs.ea[0].like(lo, hi), apart_all, candidates


def exact_sq_segment_edge(K, piece, c, d, candidates):
    """|piece − [c, d]|² for a segment piece the filter proved apart from the edge: exactly what
    :func:`~amapf_verify.geometry.distances.sq_dist_segment_segment` computes for segments that do not meet (the
    least of its four end-to-other candidates, the first on ties: the certificate prints its exact text), without
    the intersection test and with only the ``candidates`` that may be the least."""
    a, b = piece.start, piece.end
    terms = [lambda: sq_dist_point_segment(K, a, c, d), lambda: sq_dist_point_segment(K, b, c, d),
             lambda: sq_dist_point_segment(K, c, a, b), lambda: sq_dist_point_segment(K, d, a, b)]
    return kmin(K, [term() for term, keep in zip(terms, candidates) if keep])


def check_clearance(K, obs: Obstacles, items, r_sq, radius, minimum, out):
    """``items``: (move index | None, agent, piece index, piece) for every piece of the plan (order-independent,
    so all pieces go through the filter in one batch).  Appends clearance violations — one per piece and
    polygon, at its nearest edge — and bounds violations, and offers the minimum.  Returns exact evaluations.

    Only the piece–edge pairs whose boxes come within √PRUNE_FACTOR · r are measured (shapely's STRtree finds
    them); every other pair is farther than that, so it neither violates nor — once a measured pair within that
    reach is found — holds the minimum.  If none is found, the reach grows fourfold until one is, or every pair is
    measured."""
    if not items:
        return 0
    ps = [it[3] for it in items]

    def where_of(i, obstacle):
        move_index, agent, piece_index, _ = items[i]
        named = obs.shape_of(obstacle) if isinstance(obstacle, int) else obstacle
        return {"move": move_index, "agent": agent, "piece": piece_index, "obstacle": named}

    exact_count = 0
    worst: dict = {}  # (piece, polygon) -> smallest violating squared distance
    radius_hi = K.interval(radius)[1] if K.exact else float(radius)
    P = PieceArrays(K, ps)
    if obs.edges:
        measured = {}  # (piece, edge) → exact squared distance, kept when the reach grows

        batch = {}  # this pass: pair keys (row-major, sorted), and the filter's hints for segment pairs

        def exact_sq(i, j):
            if (i, j) not in measured:
                _, a, b = obs.edges[j]
                t = int(np.searchsorted(batch["keys"], i * len(obs.edges) + j))
                if batch["apart"][t]:
                    measured[(i, j)] = exact_sq_segment_edge(K, ps[i], a, b, batch["candidates"][t])
                else:
                    measured[(i, j)] = sq_dist_piece_segment(K, ps[i], a, b)
            return measured[(i, j)]

        def violated(i, j, sq):
            key = (i, obs.edges[j][0])
            if key not in worst or K.cmp(sq, worst[key]) < 0:
                worst[key] = sq

        b_hi = K.interval(r_sq)[1] if K.exact else float(r_sq)
        reach = math.nextafter(math.sqrt(PRUNE_FACTOR * b_hi), math.inf)  # ≥ √(PRUNE_FACTOR · r²)
        edge_boxes = boxes(*obs.ea_eb_hull)
        while True:
            rows, cols = near_pairs(P.boxes, edge_boxes, reach)
            worst.clear()
            nearest = Minimum(K)  # the minimum of this batch, offered to ``minimum`` once it is known to be the one
            enclosure, batch["apart"], batch["candidates"] = enclose_pairs(K, obs, P, rows, cols)
            batch["keys"] = rows * len(obs.edges) + cols
            judge_pairs(K, rows, cols, enclosure, r_sq, exact_sq, violated, nearest,
                        lambda i, j: where_of(i, obs.edges[j][0]))
            if len(rows) == len(ps) * len(obs.edges) or nearest.hi <= math.nextafter(reach * reach, -math.inf):
                break
            reach *= 4  # no pair surely within reach: the least distance may be farther, look farther
        exact_count += len(measured)
        if nearest.sq is not None:
            minimum.offer(nearest.sq, nearest.where)
        # a piece far from every edge of a polygon may still lie inside it: its start, located in each polygon
        # whose box holds it (the interval filter first, exactly where it cannot tell)
        ax, ay = P.start
        for poly_index, (x0, y0, x1, y1) in enumerate(obs.boxes):
            maybe = ~((ax.hi < x0) | (ax.lo > x1) | (ay.hi < y0) | (ay.lo > y1))
            todo = [int(i) for i in np.nonzero(maybe)[0] if (int(i), poly_index) not in worst]
            if not todo:
                continue
            if K.exact:
                loc, undecided = points_in_polygon(K, PointsIv(ax.take(todo), ay.take(todo)), obs.polys[poly_index])
            else:  # the float kernel's own predicate, as it says
                loc, undecided = None, np.ones(len(todo), dtype=bool)
            for t, i in enumerate(todo):
                if undecided[t]:
                    exact_count += 1
                    inside = point_in_polygon(K, ps[i].start, obs.polys[poly_index]) < 0
                else:
                    inside = loc[t] < 0
                if inside:
                    worst[(i, poly_index)] = K.zero
                    minimum.offer(K.zero, where_of(i, poly_index))
    for (i, poly_index), sq in sorted(worst.items(), key=lambda kv: kv[0]):
        w = where_of(i, poly_index)
        out.append(_violation(K, "clearance", w, sq, radius,
                              f"agent {w['agent']} comes within {{d}} of obstacle {w['obstacle']} "
                              f"(needs {K.to_str(radius)})"))
    if obs.bounds is not None:
        for i, (p, gap) in enumerate(zip(ps, _wall_gaps(K, obs.bounds, P.boxes))):
            if gap > radius_hi and gap * gap * (1 - 2.0 ** -50) > minimum.hi:
                continue  # surely farther from every wall than r and than the least distance so far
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


def _wall_gaps(K, bounds, piece_boxes):
    """A double lower bound of each piece's distance to the nearest wall (from the pieces' boxes; ≤ 0 when the
    box reaches a wall)."""
    x0, y0, x1, y1 = (K.interval(b) if K.exact else (float(b), float(b)) for b in bounds)
    bx0, by0, bx1, by1 = piece_boxes
    with np.errstate(over="ignore", invalid="ignore"):
        gaps = [np.nextafter(bx0 - x0[1], -np.inf), np.nextafter(by0 - y0[1], -np.inf),
                np.nextafter(x1[0] - bx1, -np.inf), np.nextafter(y1[0] - by1, -np.inf)]
    return np.minimum(np.minimum(gaps[0], gaps[1]), np.minimum(gaps[2], gaps[3])).tolist()


def _wall_distance(K, bounds, piece):
    """min over the piece of the distance to the nearest wall of the box (negative outside it)."""
    x0, y0, x1, y1 = bounds
    best = None
    for x, y in piece_extremes(K, piece):
        for w in (x - x0, x1 - x, y - y0, y1 - y):
            if best is None or K.cmp(w, best) < 0:
                best = w
    return best
