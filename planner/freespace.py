"""The free centre space F of the paper (section 3): centres at distance ≥ r from the obstacles and the workspace
walls, and ≥ 2r from every filled goal (a goal τ, once filled, is the obstacle B_r(τ), i.e. B_2r(τ) in F).

Two views of the same set:

* a float *accelerator* (numpy tests on grids of the obstacle edges and the filled goals, :mod:`planner.bulk`;
  numpy for the walls) that admits batches of candidate points and curves with a slack — it may admit a curve that is not in F, never
  the reverse (up to the slack), so it only prunes;
* the membership test :meth:`FreeSpace.piece_in_free_space` (the F test): float pre-filters whose margin
  (:data:`MARGIN`, relative to the instance's scale) is orders of magnitude above the rounding error of a few double
  operations on these coordinates skip what is clearly far, and each remaining elementary decision goes through a
  decision step — in the planning kernel's predicates (:mod:`amapf_verify.geometry`; the float kernel's with its
  contact tolerance), or, for the exact kernels' assigned paths, by a fact the piece's construction makes exactly
  true, else by the interval filter kernel (:mod:`amapf_verify.numbers.interval_filter`, the geometry's exact code
  on outward-rounded intervals), else — an enclosure straddling the bound, such as a contact at exactly r or 2r no
  fact covers — exactly.  One test, so one place that says what "a piece in F" means; the verdict and its reason
  do not depend on the step.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import shapely

from amapf_verify import geometry as G
from amapf_verify.numbers import get_kernel
from amapf_verify.numbers.exact import MPQ as _MPQ
from amapf_verify.numbers.interval_filter import IK, Undecided

from .bulk import BlockerGrid, DeepRaster
from .paths import extreme_points

#: accelerator slack, relative to the instance scale: the accelerator admits what is within this of F
SLACK = 1e-9
#: pre-filter margin, relative to the instance scale: floats decide only when they are this far from the bound
MARGIN = 1e-6
#: float kernel only: contacts within this (relative to the scale) of the bound count as touching
FLOAT_TOLERANCE = 1e-9
#: segments per accelerator call (a larger request is cut): bounds the grids' temporaries, not the verdicts
ADMIT_CHUNK = 1 << 16


def instance_scale(instance) -> float:
    """The largest coordinate magnitude of the instance (at least 1 and r): what the float tolerances scale with."""
    coords = [abs(float(c)) for p in list(instance.starts) + list(instance.goals) for c in p]
    coords += [abs(float(c)) for poly in instance.obstacles for v in poly for c in v]
    if instance.bounds is not None:
        coords += [abs(float(c)) for p in instance.bounds for c in p]
    return max([1.0, float(instance.radius)] + coords)


class FreeSpace:
    """F for an instance, with filled goals added as the run goes (:meth:`fill`).  ``tolerance``: the float
    kernel's contact tolerance (absolute; default FLOAT_TOLERANCE · scale) — the float planner's margin run
    (:func:`planner.algorithm.float_margin`) gives a smaller one."""

    def __init__(self, K, instance, tolerance: "float | None" = None):
        self.K = K
        self.instance = instance
        self.r = K.num(instance.radius)
        self.r_sq = self.r * self.r
        self.four_r_sq = 4 * self.r_sq
        self.rf = float(instance.radius)
        self.scale = instance_scale(instance)
        self.slack = SLACK * self.scale
        self.margin = MARGIN * self.scale
        # bounds the F test compares with: exact kernels use r² and 4r²; the float kernel cannot decide the
        # contacts geodesics make by construction (distance exactly r or 2r) and accepts them within FLOAT_TOLERANCE
        self.tol = 0.0 if K.exact else (FLOAT_TOLERANCE * self.scale if tolerance is None else tolerance)
        if K.exact:
            self.r_sq_check, self.four_r_sq_check = self.r_sq, self.four_r_sq
        else:
            self.r_sq_check = (self.rf - self.tol) ** 2
            self.four_r_sq_check = (2 * self.rf - self.tol) ** 2
        self.polygons = [[(K.num(x), K.num(y)) for x, y in poly] for poly in instance.obstacles]
        self.polygons_f = [np.array([[float(x), float(y)] for x, y in poly]) for poly in instance.obstacles]
        # one shapely polygon per obstacle: rings of different lengths cannot go through one vectorised call
        self.shapes = np.array([shapely.polygons(pf) for pf in self.polygons_f], dtype=object)
        self.bounds = None
        if instance.bounds is not None:
            (x0, y0), (x1, y1) = instance.bounds
            self.bounds = (K.num(x0) + self.r, K.num(y0) + self.r, K.num(x1) - self.r, K.num(y1) - self.r)
            self.bounds_f = (float(x0) + self.rf, float(y0) + self.rf, float(x1) - self.rf, float(y1) - self.rf)
        self.goals = [(K.num(x), K.num(y)) for x, y in instance.goals]
        self.goals_f = np.array([[float(x), float(y)] for x, y in instance.goals]).reshape(-1, 2)
        self.filled: list[int] = []
        self._edge_cache = {}
        self._verdicts = {}  # piece key -> (filled goals accounted for, verdict)
        self._filled_grid = None
        # obstacle edges as blockers of bound r (the accelerator's index; the exact test reads self.polygons)
        edges = [np.stack([pf, np.roll(pf, -1, axis=0)], axis=1) for pf in self.polygons_f]
        edges = np.concatenate(edges) if edges else np.zeros((0, 2, 2))
        self.edge_grid = BlockerGrid(edges[:, 0], edges[:, 1], self.rf, scale=self.scale) if len(edges) else None
        # cells wholly within r − slack of the obstacles (3 slacks: the float union's rounding, the samples')
        self.deep = None
        if len(edges):
            if instance.bounds is not None:
                lo, hi = np.array(self.bounds_f[:2]) - self.rf, np.array(self.bounds_f[2:]) + self.rf
            else:
                lo, hi = edges.reshape(-1, 2).min(axis=0), edges.reshape(-1, 2).max(axis=0)
            # its set-up costs one point-in-region test per cell: worth it only in proportion to the obstacles
            self.deep = DeepRaster.of_region(self.shapes, lo, hi, self.rf - 3 * self.slack,
                                             max_cells=min(1 << 21, max(1 << 12, 512 * len(edges))))
        # the vertices a geodesic can bend round (obstacle region locally convex), decided once, exactly, on the
        # instance's rationals so that every kernel builds the same circles
        Kx = get_kernel("exact")
        wraps = G.wrap_vertices(Kx, [list(p) for p in instance.obstacles], detailed=True) if instance.obstacles else []
        self.wrap_vertices = [(K.num(v[0]), K.num(v[1])) for v, _, _ in wraps]
        self.wrap_vertices_f = np.array([[float(v[0]), float(v[1])] for v, _, _ in wraps]).reshape(-1, 2)
        # the two obstacle edges bounding each wrap vertex's cone, as vectors from the vertex (floats, for the
        # accelerator's cheap first test of the points on its circle)
        self.wrap_edges_f = np.array([[[float(d[0]), float(d[1])] for d in (a, b)] for _, a, b in wraps]).reshape(-1, 2, 2)

    # ----- the run --------------------------------------------------------------------------------------------
    def fill(self, goal: int) -> None:
        """Mark a goal filled: B_2r(τ) leaves F."""
        self.filled.append(goal)
        self._filled_grid = None

    @property
    def filled_grid(self):
        """The filled goals as point blockers of bound 2r (owner: the goal), rebuilt after a fill."""
        if self._filled_grid is None and self.filled:
            pts = self.goals_f[self.filled]
            self._filled_grid = BlockerGrid(pts, pts, 2 * self.rf, self.filled, scale=self.scale)
        return self._filled_grid

    # ----- accelerator ----------------------------------------------------------------------------------------
    def admit_segments(self, A, B, extra_slack=None, own_goal=None) -> np.ndarray:
        """Boolean mask over the segments [A_k, B_k] (points when A_k = B_k): True unless the segment is clearly
        out of F, i.e. nearer than r − slack to an obstacle edge or than 2r − slack to a filled goal
        (``own_goal[k]`` ≥ 0 is the filled goal whose circle segment k lies on and is exempt), or outside the walls
        by more than the slack.  ``extra_slack[k]`` widens the slack (chords standing for arcs: their sagitta).
        Obstacle interiors need no test of their own: every candidate's ends lie outside the obstacles (terminals,
        points at distance r of a wrap vertex, at distance 2r of a goal of clearance √5 r), so a segment that enters
        one crosses an edge.  Tested in bulk on grids (:mod:`planner.bulk`); only prunes."""
        A = np.asarray(A, dtype=float).reshape(-1, 2)
        B = np.asarray(B, dtype=float).reshape(-1, 2)
        n = len(A)
        if n > ADMIT_CHUNK:  # each verdict is the segment's own: chunks bound the grids' temporaries (memory)
            parts = []
            for lo in range(0, n, ADMIT_CHUNK):
                s = slice(lo, lo + ADMIT_CHUNK)
                parts.append(self.admit_segments(
                    A[s], B[s], None if extra_slack is None else np.broadcast_to(np.asarray(extra_slack, float), (n,))[s],
                    None if own_goal is None else np.asarray(own_goal, dtype=np.int64)[s]))
            return np.concatenate(parts)
        ok = np.ones(n, dtype=bool)
        if n == 0:
            return ok
        slack = np.full(n, self.slack) if extra_slack is None else self.slack + np.asarray(extra_slack, float)
        if self.bounds is not None:
            x0, y0, x1, y1 = self.bounds_f
            lo, hi = np.minimum(A, B), np.maximum(A, B)
            ok &= ((lo[:, 0] >= x0 - slack) & (lo[:, 1] >= y0 - slack) & (hi[:, 0] <= x1 + slack)
                   & (hi[:, 1] <= y1 + slack))
        if self.deep is not None and extra_slack is None:  # chords standing for arcs are not sampled
            idx = np.nonzero(ok)[0]
            ok[idx[self.deep.hits(A[idx], B[idx])]] = False
        if self.edge_grid is not None:
            idx = np.nonzero(ok)[0]
            ok[idx[self.edge_grid.blocked(A[idx], B[idx], slack[idx])]] = False
        if self.filled:
            idx = np.nonzero(ok)[0]
            own = None if own_goal is None else np.asarray(own_goal, dtype=np.int64)[idx]
            ok[idx[self.filled_grid.blocked(A[idx], B[idx], slack[idx], own)]] = False
        return ok

    def admit_points(self, P, own_goal=None) -> np.ndarray:
        """:meth:`admit_segments` for points."""
        return self.admit_segments(P, P, own_goal=own_goal)

    def admit(self, geoms, extra_slack=None, own_goal=None) -> np.ndarray:
        """:meth:`admit_segments` for shapely points and linestrings (a linestring is admitted when all its
        segments are; ``extra_slack`` and ``own_goal`` are per geometry)."""
        n = len(geoms)
        if n == 0:
            return np.ones(0, dtype=bool)
        xy, which = shapely.get_coordinates(geoms, return_index=True)
        nxt = np.r_[which[1:] == which[:-1], False]
        single = np.bincount(which, minlength=n) == 1  # points
        seg_from = np.nonzero(nxt | single[which])[0]
        seg_to = np.where(nxt[seg_from], seg_from + 1, seg_from)
        g = which[seg_from]
        es = None if extra_slack is None else np.broadcast_to(np.asarray(extra_slack, float), (n,))[g]
        og = None if own_goal is None else np.asarray(own_goal, dtype=np.int64)[g]
        ok_seg = self.admit_segments(xy[seg_from], xy[seg_to], es, og)
        ok = np.ones(n, dtype=bool)
        np.logical_and.at(ok, g, ok_seg)
        return ok

    def _edges(self, k):
        if k not in self._edge_cache:
            poly, pf = self.polygons[k], self.polygons_f[k]
            n = len(poly)
            self._edge_cache[k] = ([(poly[i], poly[(i + 1) % n]) for i in range(n)],
                                   shapely.linestrings(np.stack([pf, np.roll(pf, -1, axis=0)], axis=1)))
        return self._edge_cache[k]

    # ----- the F test: one test, its elementary decisions taken by a decision step ------------------------------
    def piece_in_free_space(self, piece, key=None, filter_piece=None, facts=None) -> "str | None":
        """None when the path piece lies in F, else what it violates (the first violation, in a fixed order: walls,
        obstacles by index, filled goals in the order filled).

        ``piece`` is a :class:`~amapf_verify.geometry.Segment` or :class:`~amapf_verify.geometry.Arc` with its
        shadow (:mod:`planner.paths`) in the planning kernel.  Walls, polygons, their edges and filled goals the float
        view puts clearly beyond the bound (by :data:`MARGIN`) are skipped; each remaining elementary decision (the
        wall test, a point in a polygon, one obstacle edge, one filled goal) is taken by the decision step:

        * without ``filter_piece``: in the planning kernel on the piece (:class:`_KernelDecisions`; the float kernel
          with its contact tolerance);
        * with ``filter_piece`` — the same piece in the interval filter kernel
          (:mod:`amapf_verify.numbers.interval_filter`: rationals exact, irrationals enclosed; exact kernels) — and its
          construction ``facts`` (:class:`PieceFacts`): by a fact, else by the interval filter, else exactly on
          ``piece`` (:class:`_FilteredDecisions`, counted in :attr:`decisions`).  The verdict and its reason are the
          same either way: a fact only settles what the exact decision would, the filter answers only when right.

        With a ``key`` (the same geometric piece in every graph rebuild) the verdict is remembered: F only shrinks,
        so a piece found in F is later re-tested against the goals filled since, and nothing else."""
        step = (_KernelDecisions(self, piece) if filter_piece is None
                else _FilteredDecisions(self, filter_piece, piece, facts or _NO_FACTS))
        if key is not None and key in self._verdicts:
            done, why = self._verdicts[key]
            if why is None:
                why = self._far_from_filled(step, self.filled[done:])
                self._verdicts[key] = (len(self.filled), why)
            return why
        shadow = step.piece.shadow
        line, sag = shadow.polyline(), shadow.sagitta
        why = None
        if self.bounds is not None:
            fx0, fy0, fx1, fy1 = self.bounds_f
            lo, hi = shadow.float_bbox()
            if not (lo[0] > fx0 + self.margin and lo[1] > fy0 + self.margin and hi[0] < fx1 - self.margin
                    and hi[1] < fy1 - self.margin):
                def leaves(nv, pc):
                    K, (x0, y0, x1, y1) = nv.K, nv.bounds
                    return any(K.cmp(p[0], x0) < 0 or K.cmp(p[1], y0) < 0 or K.cmp(p[0], x1) > 0
                               or K.cmp(p[1], y1) > 0 for p in extreme_points(K, pc))

                if step.decide(leaves):
                    why = "leaves the workspace box (closer than r to a wall)"
        if why is None and self.polygons:
            # the obstacles an R-tree finds near the piece's box (a superset of those within r + margin: a box is
            # never farther than its shape), then the float distances to those, in the order of their index
            lo, hi = np.asarray(line.bounds[:2]), np.asarray(line.bounds[2:])
            reach = self.rf + 2 * self.margin + sag
            cand = np.sort(self._obstacle_tree().query(shapely.box(*(lo - reach), *(hi + reach))))
            dists = shapely.distance(line, self.shapes[cand]) - sag
            for j in np.nonzero(dists <= self.rf + self.margin)[0]:
                why = self._far_from_polygon(step, int(cand[j]), line, sag, dists[j] > self.margin)
                if why is not None:
                    break
        if why is None:
            why = self._far_from_filled(step, self.filled)
        if key is not None:
            self._verdicts[key] = (len(self.filled), why)
        return why

    def _far_from_polygon(self, step, k, line, sag, clearly_outside) -> "str | None":
        """The piece keeps ≥ r from obstacle k: it does not start inside it (unless the float view puts it clearly
        outside), and every edge the float view cannot put beyond r + margin is decided.

        Three rules replace a distance by signs for the contacts at exactly r that geodesics make with the edges
        at the vertices they wrap.  (1) An arc of radius r round an edge's end point v is at distance ≥ r from the
        edge [v, w] iff its angular range stays in the closed half-plane (x − v)·(w − v) ≤ 0 (then v is the nearest
        point of the edge): two end signs and whether the arc sweeps the direction w − v.  (2) A segment tangent at
        its end X to the circle of radius r round v (a construction fact) keeps ≥ r from [v, w] iff
        (X − v)·(w − v) ≤ 0: then X lies on the boundary of the closed r-neighbourhood of the edge (a convex set with
        a C¹ boundary, the circle there) and the segment's line, tangent to that boundary at X, supports it — no
        point of the segment is nearer than r; otherwise X itself is nearer (it projects inside the edge).  (3) That
        dot product is exactly 0 when X is an end of the outer bitangent of two equal circles round v and w (its
        normal is perpendicular to w − v): the path running along the edge at distance r (a construction fact)."""
        pc, facts, nv = step.piece, step.facts, step.nv
        if not clearly_outside and not step.decide(
                lambda nv, pc: G.point_in_polygon(nv.K, pc.start, nv.polygons[k]) > 0):
            return f"starts inside obstacle {k}"
        near = np.nonzero(shapely.distance(line, self._edges(k)[1]) - sag <= self.rf + self.margin)[0]
        for e in near.tolist():
            a, b = nv.edges[k][e]
            if isinstance(pc, G.Arc):
                end = next((end for end, v in enumerate((a, b)) if step.arc_round(v)), None)
                if end is not None:  # rule (1)
                    if not (self._behind(step, k, e, end, 0) and self._behind(step, k, e, end, 1) and not step.decide(
                            lambda nv, pc: G.arc_contains_direction(nv.K, pc, _edge_vector(nv.edges[k][e], end)))):
                        return f"closer than r to obstacle {k}"
                elif step.decide(lambda nv, pc: G.compare_sq(
                        nv.K, G.sq_dist_segment_arc(nv.K, *nv.edges[k][e], pc), nv.r_sq) < 0):
                    return f"closer than r to obstacle {k}"
                continue
            tangent = next(((i, end) for i in (0, 1) for end, v in enumerate((a, b))
                            if facts.tangent_centre[i] == v and facts.tangent_radius_sq[i] == nv.r_sq), None)
            if tangent is not None:  # rule (2): one sign decides
                if not self._behind(step, k, e, tangent[1], tangent[0]):
                    return f"closer than r to obstacle {k}"
            elif step.decide(lambda nv, pc: G.compare_sq(
                    nv.K, G.sq_dist_segment_segment(nv.K, pc.start, pc.end, *nv.edges[k][e]), nv.r_sq) < 0):
                return f"closer than r to obstacle {k}"
        return None

    def _behind(self, step, k, e, end, which) -> bool:
        """(X − v)·(w − v) ≤ 0 for the piece's end point X (``which``: 0 start, 1 end) on the circle round the end v
        of edge e of obstacle k (``end``: 0 v = a, 1 v = b) — exactly 0 by construction (rule (3)) when X ends an
        outer bitangent of equal circles round v and w; the float kernel's up to its tolerance."""
        if step.facts.ortho[which] == step.nv.edges[k][e][1 - end]:  # (None when no fact)
            step.by_construction()
            return True

        def behind(nv, pc):
            v, w = nv.edges[k][e] if end == 0 else nv.edges[k][e][::-1]
            p = pc.start if which == 0 else pc.end
            d = (w[0] - v[0], w[1] - v[1])
            x = G.dot((p[0] - v[0], p[1] - v[1]), d)
            if nv.tol:  # the float kernel: up to its contact tolerance, scaled to |w − v|
                x = x - nv.tol * float(np.hypot(nv.K.to_float(d[0]), nv.K.to_float(d[1])))
            return nv.K.sign(x) <= 0

        return step.decide(behind)

    def _far_from_filled(self, step, goals) -> "str | None":
        """The piece keeps ≥ 2r from the filled goals: a goal whose circle (radius 2r) the piece lies on (an arc) or
        is tangent to at an end (a segment: the foot of the perpendicular from the goal is that end) is at exactly
        2r by construction."""
        if not len(goals):
            return None
        nv = step.nv
        # the float pre-filter of every goal in one call
        far = step.piece.shadow.float_distance(self.goals_f[np.asarray(goals, dtype=np.int64)]) > 2 * self.rf + self.margin
        for g, skip in zip(goals, far.tolist()):
            if skip:
                continue
            if step.facts.on_circle_of(nv.goals[g], nv.four_r_sq):
                step.by_construction()
            elif step.decide(lambda nv, pc: G.compare_sq(
                    nv.K, G.sq_dist_point_piece(nv.K, nv.goals[g], pc), nv.four_r_sq) < 0):
                return f"closer than 2r to filled goal {g}"
        return None

    def _kernel_numbers(self):
        """The F test's numbers in the planning kernel: the bounds it compares with (the float kernel's lowered by
        its contact tolerance ``tol``), obstacles, their edges, goals, walls."""
        if getattr(self, "_k_numbers", None) is None:
            self._k_numbers = SimpleNamespace(
                K=self.K, r_sq=self.r_sq_check, four_r_sq=self.four_r_sq_check, tol=self.tol, polygons=self.polygons,
                goals=self.goals, bounds=self.bounds, edges=[self._edges(k)[0] for k in range(len(self.polygons))])
        return self._k_numbers

    def _filter_numbers(self):
        """The F test's numbers in the interval filter kernel (rationals: the same mpq as the exact kernel's;
        a symbolic planning kernel's are read through their exact text)."""
        if getattr(self, "_ik_numbers", None) is None:
            E = get_kernel("exact")

            def q(x):
                return x if isinstance(x, _MPQ) else E.num(self.K.to_str(x))

            pt = lambda p: (q(p[0]), q(p[1]))  # noqa: E731
            polygons = [[pt(v) for v in poly] for poly in self.polygons]
            r = q(self.r)
            self._ik_numbers = SimpleNamespace(
                K=IK, r_sq=r * r, four_r_sq=4 * r * r, tol=0.0, polygons=polygons, goals=[pt(g) for g in self.goals],
                bounds=None if self.bounds is None else tuple(q(x) for x in self.bounds),
                edges=[[(poly[i], poly[(i + 1) % len(poly)]) for i in range(len(poly))] for poly in polygons])
        return self._ik_numbers

    def _obstacle_tree(self):
        """shapely's STRtree over the obstacles (made on first use)."""
        if getattr(self, "_shape_tree", None) is None:
            self._shape_tree = shapely.STRtree(self.shapes)
        return self._shape_tree

    @property
    def decisions(self) -> dict:
        """The filtered decisions (:class:`_FilteredDecisions`: the F test's with a filter piece, and
        :meth:`decide_filtered`'s): ``total``, those settled by a ``construction`` fact, those that went ``exact``
        (the interval filter decided the rest)."""
        if getattr(self, "_decisions", None) is None:
            self._decisions = {"total": 0, "construction": 0, "exact": 0}
        return self._decisions

    def decide_filtered(self, test, filter_args, kernel_args):
        """One counted decision ``test(numbers, args)``: on the interval filter kernel's numbers and
        ``filter_args``, or — when an enclosure straddles a sign it needs — on the planning kernel's and
        ``kernel_args`` (exact kernels)."""
        return _FilteredDecisions(self, filter_args, kernel_args, None).decide(test)


class _KernelDecisions:
    """The F test's decision step in the planning kernel: each decision on the piece itself (the float kernel's
    up to its contact tolerance, in its bounds); no construction facts."""

    def __init__(self, fs, piece):
        self.fs, self.piece, self.nv, self.facts = fs, piece, fs._kernel_numbers(), _NO_FACTS

    def decide(self, test):
        return test(self.nv, self.piece)

    def arc_round(self, v) -> bool:
        """The piece is an arc of radius r round the point v."""
        K, pc = self.nv.K, self.piece
        return G.points_equal(K, pc.center, v) and K.cmp(pc.radius * pc.radius, self.fs.r_sq) == 0

    def by_construction(self):
        raise AssertionError("no construction facts in the planning kernel's decision step")


class _FilteredDecisions:
    """The F test's decision step of the exact kernels: a decision on the piece in the interval filter kernel, or
    — when an enclosure straddles a sign it needs — exactly on the planning kernel's piece; construction facts
    settle what they make exactly true.  Counted in :attr:`FreeSpace.decisions`."""

    def __init__(self, fs, filter_piece, exact_piece, facts):
        self.fs, self.piece, self.exact_piece, self.facts = fs, filter_piece, exact_piece, facts
        self.nv, self.counts = fs._filter_numbers(), fs.decisions

    def decide(self, test):
        self.counts["total"] += 1
        try:
            return test(self.nv, self.piece)
        except (Undecided, ArithmeticError, ValueError):
            self.counts["exact"] += 1
            return test(self.fs._kernel_numbers(), self.exact_piece)

    def arc_round(self, v) -> bool:
        """The piece is an arc of radius r round v (rationals: the centre a wrap vertex or a goal, by construction)."""
        return self.piece.center == v and self.facts.radius_sq == self.nv.r_sq

    def by_construction(self):
        self.counts["total"] += 1
        self.counts["construction"] += 1


def _edge_vector(edge, end):
    """w − v for the edge (a, b) seen from its end ``end`` (0: v = a, 1: v = b)."""
    v, w = edge if end == 0 else edge[::-1]
    return (w[0] - v[0], w[1] - v[1])


class PieceFacts:
    """What a path piece's construction makes exactly true (:meth:`FreeSpace.piece_in_free_space` with a filter piece), with
    rational centres and squared radii: ``radius_sq`` — an arc's circle (its centre is the arc's own); for a
    segment, ``tangent_centre[i]`` / ``tangent_radius_sq[i]`` — the circle it is tangent to at its start (i = 0) or
    end (1), or None; ``ortho[i]`` — the centre w of the other circle when that end point is an end of an outer
    bitangent of two equal circles (then (X − v)·(w − v) = 0, v its own circle's centre)."""

    __slots__ = ("arc_centre", "radius_sq", "tangent_centre", "tangent_radius_sq", "ortho")

    def __init__(self, arc_centre=None, radius_sq=None, tangent_centre=(None, None), tangent_radius_sq=(None, None),
                 ortho=(None, None)):
        self.arc_centre, self.radius_sq = arc_centre, radius_sq
        self.tangent_centre, self.tangent_radius_sq, self.ortho = tangent_centre, tangent_radius_sq, ortho

    def on_circle_of(self, c, rho_sq) -> bool:
        """Every point of the piece nearest to c is at distance exactly √rho_sq by construction (c, rho_sq
        rational): an arc on that circle, or a segment tangent to it at an end."""
        if self.arc_centre is not None:
            return self.arc_centre == c and self.radius_sq == rho_sq
        return any(t is not None and t == c and rs == rho_sq
                   for t, rs in zip(self.tangent_centre, self.tangent_radius_sq))


_NO_FACTS = PieceFacts()  # the planning kernel's decision step takes no decision by construction
