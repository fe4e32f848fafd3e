"""The free centre space F of the paper (section 3): centres at distance ≥ r from the obstacles and the workspace
walls, and ≥ 2r from every filled goal (a goal τ, once filled, is the obstacle B_r(τ), i.e. B_2r(τ) in F).

Two views of the same set:

* a float *accelerator* (shapely STRtree over the obstacle polygons and the filled goals, numpy for the walls)
  that admits batches of candidate points and curves with a slack — it may admit a curve that is not in F, never
  the reverse (up to the slack), so it only prunes;
* the exact membership test :meth:`FreeSpace.piece_in_free_space` through the kernel's predicates
  (:mod:`amapf_verify.geometry`), with a float pre-filter whose margin (:data:`MARGIN`, relative to the instance's
  scale) is orders of magnitude above the rounding error of a few double operations on these coordinates.
"""

from __future__ import annotations

import numpy as np
import shapely

from amapf_verify import geometry as G
from amapf_verify.numbers import get_kernel

from .paths import Arc

#: accelerator slack, relative to the instance scale: the accelerator admits what is within this of F
SLACK = 1e-9
#: pre-filter margin, relative to the instance scale: floats decide only when they are this far from the bound
MARGIN = 1e-6
#: float kernel only: contacts within this (relative to the scale) of the bound count as touching
FLOAT_TOLERANCE = 1e-9


class FreeSpace:
    """F for an instance, with filled goals added as the run goes (:meth:`fill`)."""

    def __init__(self, K, instance):
        self.K = K
        self.instance = instance
        self.r = K.num(instance.radius)
        self.r_sq = self.r * self.r
        self.four_r_sq = 4 * self.r_sq
        self.rf = float(instance.radius)
        coords = [abs(float(c)) for p in list(instance.starts) + list(instance.goals) for c in p]
        coords += [abs(float(c)) for poly in instance.obstacles for v in poly for c in v]
        if instance.bounds is not None:
            coords += [abs(float(c)) for p in instance.bounds for c in p]
        self.scale = max([1.0, self.rf] + coords)
        self.slack = SLACK * self.scale
        self.margin = MARGIN * self.scale
        # bounds the F test compares with: exact kernels use r² and 4r²; the float kernel cannot decide the
        # contacts geodesics make by construction (distance exactly r or 2r) and accepts them within FLOAT_TOLERANCE
        self.tol = 0.0 if K.exact else FLOAT_TOLERANCE * self.scale
        if K.exact:
            self.r_sq_check, self.four_r_sq_check = self.r_sq, self.four_r_sq
        else:
            self.r_sq_check = (self.rf - self.tol) ** 2
            self.four_r_sq_check = (2 * self.rf - self.tol) ** 2
        self.polygons = [[(K.num(x), K.num(y)) for x, y in poly] for poly in instance.obstacles]
        self.polygons_f = [np.array([[float(x), float(y)] for x, y in poly]) for poly in instance.obstacles]
        # one shapely polygon per obstacle: rings of different lengths cannot go through one vectorised call
        self.shapes = np.array([shapely.polygons(pf) for pf in self.polygons_f], dtype=object)
        self.tree = shapely.STRtree(self.shapes) if len(self.shapes) else None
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
        self._filled_tree = None
        # the vertices a geodesic can bend round (obstacle region locally convex), decided once, exactly, on the
        # instance's rationals so that every kernel builds the same circles
        Kx = get_kernel("exact")
        wraps = G.wrap_vertices(Kx, [list(p) for p in instance.obstacles]) if instance.obstacles else []
        self.wrap_vertices = [(K.num(v[0]), K.num(v[1])) for v in wraps]
        self.wrap_vertices_f = np.array([[float(v[0]), float(v[1])] for v in wraps]).reshape(-1, 2)

    # ----- the run --------------------------------------------------------------------------------------------
    def fill(self, goal: int) -> None:
        """Mark a goal filled: B_2r(τ) leaves F."""
        self.filled.append(goal)
        self._filled_tree = None

    @property
    def filled_tree(self):
        if self._filled_tree is None and self.filled:
            self._filled_tree = shapely.STRtree(shapely.points(self.goals_f[self.filled]))
        return self._filled_tree

    # ----- accelerator ----------------------------------------------------------------------------------------
    def admit(self, geoms, extra_slack=None, own_goal=None) -> np.ndarray:
        """Boolean mask over shapely geometries (points / linestrings): True unless the geometry is clearly out
        of F, i.e. nearer than r − slack to an obstacle or than 2r − slack to a filled goal (``own_goal[k]`` ≥ 0
        is the filled goal whose circle geometry k lies on and is exempt), or outside the walls by more than the
        slack.  ``extra_slack[k]`` widens the slack (polylines standing for arcs: their sagitta).  (A coarse
        first stage against prepared buffer polygons was tried and measured slower than these STRtree queries.)"""
        n = len(geoms)
        ok = np.ones(n, dtype=bool)
        if n == 0:
            return ok
        slack = self.slack if extra_slack is None else self.slack + np.asarray(extra_slack, dtype=float)
        if self.bounds is not None:
            x0, y0, x1, y1 = self.bounds_f
            b = shapely.bounds(geoms)
            ok &= (b[:, 0] >= x0 - slack) & (b[:, 1] >= y0 - slack) & (b[:, 2] <= x1 + slack) & (b[:, 3] <= y1 + slack)
        if self.tree is not None:
            hit = self.tree.query(geoms, predicate="dwithin", distance=np.maximum(self.rf - slack, 0.0))
            ok[hit[0]] = False
        if self.filled:
            idx = np.nonzero(ok)[0]
            sub_slack = slack[idx] if np.ndim(slack) else slack
            hit_i, tree_i = self.filled_tree.query(geoms[idx], predicate="dwithin", distance=2 * self.rf - sub_slack)
            if own_goal is not None:
                own = np.asarray(own_goal)[idx][hit_i]
                hit_i = hit_i[own != np.asarray(self.filled)[tree_i]]
            ok[idx[hit_i]] = False
        return ok

    def _edges(self, k):
        if k not in self._edge_cache:
            poly, pf = self.polygons[k], self.polygons_f[k]
            n = len(poly)
            self._edge_cache[k] = ([(poly[i], poly[(i + 1) % n]) for i in range(n)],
                                   shapely.linestrings(np.stack([pf, np.roll(pf, -1, axis=0)], axis=1)))
        return self._edge_cache[k]

    def _piece_far_from_polygon(self, piece, k, line, sag, clearly_outside=False) -> "str | None":
        """Exactly: the piece keeps ≥ r from obstacle k — it does not start inside it and every edge the float
        view cannot put beyond r + margin is checked.  An arc round a vertex v of the polygon is at distance ≥ r
        from an edge [v, w] iff its angular range stays in the closed half-plane (x − v)·(w − v) ≤ 0 (then v is
        the nearest point of the edge, at distance r); this is decided by three signs instead of a distance."""
        K = self.K
        edges, edge_lines = self._edges(k)
        # the piece starts outside unless it comes near the polygon (floats decide when clearly apart)
        if not clearly_outside and G.point_in_polygon(K, piece.start, self.polygons[k]) <= 0:
            return f"starts inside obstacle {k}"
        near = np.nonzero(shapely.distance(line, edge_lines) - sag <= self.rf + self.margin)[0]
        for e in near:
            a, b = edges[e]
            if isinstance(piece, Arc):
                c = piece.center
                for v, w in ((a, b), (b, a)):
                    if G.points_equal(K, c, v) and K.cmp(piece.rho * piece.rho, self.r_sq) == 0:
                        d = (w[0] - v[0], w[1] - v[1])
                        d_tol = self.tol * float(np.hypot(K.to_float(d[0]), K.to_float(d[1])))

                        def behind(p):  # (p − v)·d ≤ 0 (float kernel: up to the tolerance)
                            x = G.dot((p[0] - v[0], p[1] - v[1]), d)
                            return K.sign(x if K.exact else x - d_tol) <= 0

                        ok = behind(piece.start) and behind(piece.end) and not G.arc_contains_direction(K, piece.arc, d)
                        if not ok:
                            return f"closer than r to obstacle {k}"
                        break
                else:
                    if G.compare_sq(K, G.sq_dist_segment_arc(K, a, b, piece.arc), self.r_sq_check) < 0:
                        return f"closer than r to obstacle {k}"
            elif G.compare_sq(K, G.sq_dist_segment_segment(K, piece.a, piece.b, a, b), self.r_sq_check) < 0:
                return f"closer than r to obstacle {k}"
        return None

    # ----- exact membership -----------------------------------------------------------------------------------
    def piece_in_free_space(self, piece, key=None) -> "str | None":
        """None when the path piece lies in F (decided by the kernel), else what it violates.

        ``piece`` is a :class:`planner.paths.Seg` or :class:`planner.paths.Arc`.  Polygons, walls and filled goals
        the float view puts clearly beyond the bound (by :data:`MARGIN`) are skipped; the rest is exact.  With a
        ``key`` (the same geometric piece in every graph rebuild) the verdict is remembered: F only shrinks, so a
        piece found in F is later re-tested against the goals filled since, and nothing else."""
        K = self.K
        if key is not None and key in self._verdicts:
            done, why = self._verdicts[key]
            if why is not None:
                return why
            why = self._far_from_filled(piece, self.filled[done:])
            self._verdicts[key] = (len(self.filled), why)
            return why
        line = piece.polyline()
        sag = piece.sagitta
        why = None
        if self.bounds is not None:
            x0, y0, x1, y1 = self.bounds
            fx0, fy0, fx1, fy1 = self.bounds_f
            lo, hi = piece.float_bbox()
            if not (lo[0] > fx0 + self.margin and lo[1] > fy0 + self.margin and hi[0] < fx1 - self.margin
                    and hi[1] < fy1 - self.margin):
                for p in piece.extreme_points(K):
                    if K.cmp(p[0], x0) < 0 or K.cmp(p[1], y0) < 0 or K.cmp(p[0], x1) > 0 or K.cmp(p[1], y1) > 0:
                        why = "leaves the workspace box (closer than r to a wall)"
                        break
        if why is None and self.polygons:
            dists = shapely.distance(line, self.shapes) - sag
            for k in np.nonzero(dists <= self.rf + self.margin)[0]:
                why = self._piece_far_from_polygon(piece, int(k), line, sag, dists[k] > self.margin)
                if why is not None:
                    break
        if why is None:
            why = self._far_from_filled(piece, self.filled)
        if key is not None:
            self._verdicts[key] = (len(self.filled), why)
        return why

    def _far_from_filled(self, piece, goals) -> "str | None":
        K = self.K
        for g in goals:
            gf = self.goals_f[g]
            if piece.float_distance(gf[None, :])[0] > 2 * self.rf + self.margin:
                continue
            sq = piece.sq_dist_point(K, self.goals[g])
            if G.compare_sq(K, sq, self.four_r_sq_check) < 0:
                return f"closer than 2r to filled goal {g}"
        return None
