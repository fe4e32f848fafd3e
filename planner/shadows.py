"""Shadows: per source and direction, a length beyond which a straight candidate edge is surely out of F.

The tangent graph's candidates are segments leaving a *source* — a terminal point, or a circle (centre C, radius R)
along one of its tangents, in the sense of travel ccw or cw — in a direction, with a length.  Most of them (over
90 % on a dense warehouse) run into an obstacle after a few metres; the float accelerator (:mod:`planner.bulk`)
finds that by marching each one.  A shadow profile finds it by one lookup: for each source, sense and direction
bin it keeps a length ``f`` at which *every* ray of that bin has surely entered a *blocker* — a convex set of
points closer than r − 3·slack to an obstacle (a convex piece of an obstacle ⊕ the disc of that radius) or closer
than 2r − 3·slack to a filled goal (that disc).  A candidate longer than f is out of F, and the accelerator drops
it as well (it is blocked with a margin of two slacks against the accelerator's one), so the shadows, which only
prune before it, leave the admitted edge set unchanged (tests/planner/test_shadows.py).  Candidates are looked up
in polar form — for a (terminal, circle) or (circle, circle) pair the directions and lengths of its tangents are
closed-form angles — before any tangent point is made, so a pruned pair costs a few operations.

Why a bin is covered (soundness).  For a circle source, each point x outside the closed disc lies on exactly one
ccw tangent ray — the one whose tangent point has normal angle φ(x) = arg(x − C) − arccos(R / |x − C|) — and one
cw ray, at arg(x − C) + arccos(R / |x − C|) (a terminal: R = 0, the ray at arg(x − C)).  A blocker Q = core ⊕
B(ρ) is convex and disjoint from the disc (the core is checked to be farther than ρ + R from C), so arg has a
continuous lift on Q within less than π, φ is continuous on Q and φ(Q) is an interval.  It contains the φ of the
two tangent rays touching each vertex disc B(v, ρ) ⊂ Q — α_v − arccos((R ± ρ) / |v − C|) (ccw), α_v +
arccos((R ± ρ) / |v − C|) (cw), α_v = arg(v − C) — hence the hull of them over the core's vertices: every φ in
it is φ(x) of some x ∈ Q, which lies on the ray of φ at distance at most max_v |v − C| + ρ + R from its tangent
point.  Bins are covered only when they lie ANGLE_PAD inside that interval (far more than the rounding of the
angles, whose arguments stay away from ±1: the core is a margin of 10⁻⁶·scale farther than needed), and the
lengths are rounded up.  Which blockers a source is measured against (its nearest ones) only decides how much is
pruned.  Hand-written: no library offers angular occlusion bounds of tangent rays.
"""

from __future__ import annotations

import math

import numpy as np

#: direction bins per source (and sense)
BINS = 512
#: a bin is covered only when it lies this far (radians) inside a blocker's interval of directions
ANGLE_PAD = 1e-8
#: blockers each source is measured against: its nearest obstacle pieces, and the filled goals within
#: GOAL_REACH·r (whose shadows are narrow farther away)
NEAREST = 32
GOAL_REACH = 12.0
#: (source, blocker) pairs per numpy batch
PAIR_BATCH = 1 << 15


def _convex_pieces(polygons_f):
    """Triangles covering each obstacle polygon (shapely's constrained Delaunay triangulation; convex polygons
    of ≤ 6 vertices are kept whole).  Without a triangulation (shapely < 2.1) non-convex polygons are left out,
    which only prunes less."""
    import shapely

    pieces = {}
    for pf in polygons_f:
        pf = np.asarray(pf, float)
        if len(pf) < 3:
            continue
        e = np.roll(pf, -1, axis=0) - pf
        cr = e[:, 0] * np.roll(e, -1, axis=0)[:, 1] - e[:, 1] * np.roll(e, -1, axis=0)[:, 0]
        if len(pf) <= 6 and (np.all(cr > 0) or np.all(cr < 0)):
            pieces.setdefault(len(pf), []).append(pf)
            continue
        if not hasattr(shapely, "constrained_delaunay_triangles"):
            continue
        tri = shapely.get_parts(shapely.constrained_delaunay_triangles(shapely.polygons(pf)))
        for t in tri:
            xy = shapely.get_coordinates(t)[:3]
            if len(xy) == 3 and abs((xy[1, 0] - xy[0, 0]) * (xy[2, 1] - xy[0, 1])
                                    - (xy[1, 1] - xy[0, 1]) * (xy[2, 0] - xy[0, 0])) > 0:
                pieces.setdefault(3, []).append(xy)
    return {k: np.array(v).reshape(-1, k, 2) for k, v in pieces.items()}


class _Group:
    """Blockers of one shape: convex cores (n, k, 2) ⊕ the disc of radius rho."""

    def __init__(self, core, rho):
        self.core = np.asarray(core, float)
        self.rho = float(rho)
        self.centre = self.core.mean(axis=1)
        self.radius = np.max(np.hypot(*(self.core - self.centre[:, None]).transpose(2, 0, 1)), axis=1) + rho


def _core_distance(P, core):
    """Float distance from points P (n, 2) to convex polygons core (n, k, 2) (0 inside; a point when k = 1)."""
    if core.shape[1] == 1:
        return np.hypot(*(P - core[:, 0]).T)
    A, B = core, np.roll(core, -1, axis=1)
    d = B - A
    w = P[:, None, :] - A
    L = np.einsum("ijk,ijk->ij", d, d)
    t = np.clip(np.einsum("ijk,ijk->ij", w, d) / np.maximum(L, 1e-300), 0.0, 1.0)
    dist = np.hypot(*(w - t[..., None] * d).transpose(2, 0, 1)).min(axis=1)
    cr = d[..., 0] * w[..., 1] - d[..., 1] * w[..., 0]
    inside = np.all(cr >= 0, axis=1) | np.all(cr <= 0, axis=1)
    return np.where(inside, 0.0, dist)


class Shadows:
    """Shadow profiles of the terminals (by code: start i → i, goal g → m + g) and of the circles (by position, as
    in :class:`planner.geodesics.SegmentCandidates`), kept up to date with the filled goals by :meth:`sync`."""

    def __init__(self, fs, terminals):
        self.fs = fs
        self.w = 2 * math.pi / BINS
        self.rho_obstacle = fs.rf - 3 * fs.slack
        self.rho_goal = 2 * fs.rf - 3 * fs.slack
        self.margin = 1e-6 * fs.scale  # a core this much farther than rho + R: the blocker misses the disc
        self.groups = [_Group(core, self.rho_obstacle) for core in _convex_pieces(fs.polygons_f).values()]
        self.n_goals = 0  # filled goals made blockers
        self.term_xy = np.asarray(terminals, float).reshape(-1, 2)
        self.term = np.full((len(self.term_xy), BINS), np.inf, np.float32)
        self.circ = np.full((0, 2, BINS), np.inf, np.float32)
        self.C = np.zeros((0, 2))
        self.R = np.zeros(0)
        for g in self.groups:
            self._nearest(g, self.term_xy, np.zeros(len(self.term_xy)), self.term, None)

    # ----- building ------------------------------------------------------------------------------------------
    def sync(self, C, R) -> None:
        """Add the goals filled since the last call as blockers (to every profile near them), then make the
        profiles of the circles beyond the last call's (positions stable: vertices, then goals in fill order)."""
        fs = self.fs
        old = len(self.C)
        new_goals = fs.filled[self.n_goals:]
        if len(new_goals):
            g = _Group(fs.goals_f[new_goals].reshape(-1, 1, 2), self.rho_goal)
            self.n_goals = len(fs.filled)
            self._near_goals(g, self.term_xy, np.zeros(len(self.term_xy)), self.term, None)
            if old:
                self._near_goals(g, self.C, self.R, None, self.circ)
            self.groups.append(g)
        if len(C) > old:
            C, R = np.asarray(C, float).reshape(-1, 2), np.asarray(R, float)
            self.C, self.R = C.copy(), R.copy()
            if len(C) > len(self.circ):  # room for more circles than asked (goals fill a few at a time)
                grown = np.full((max(len(C), len(self.circ) * 3 // 2), 2, BINS), np.inf, np.float32)
                grown[:old] = self.circ[:old]
                self.circ = grown
            new = np.arange(old, len(C))
            for g in self.groups:
                if g.core.shape[1] == 1:
                    self._near_goals(g, C[new], R[new], None, self.circ, offset=old)
                else:
                    self._nearest(g, C[new], R[new], None, self.circ, offset=old)

    def _nearest(self, g, S, SR, term, circ, offset=0):
        from scipy.spatial import cKDTree

        if not len(S) or not len(g.core):
            return
        k = min(NEAREST, len(g.core))
        _, q = cKDTree(g.centre).query(S, k=k)
        q = q.reshape(len(S), k)
        self._measure(g, np.repeat(np.arange(len(S)), k), q.ravel(), S, SR, term, circ, offset)

    def _near_goals(self, g, S, SR, term, circ, offset=0):
        from scipy.spatial import cKDTree

        if not len(S) or not len(g.core):
            return
        reach = GOAL_REACH * self.fs.rf
        hits = cKDTree(S).query_ball_point(g.centre, reach + g.radius.max())
        q = np.repeat(np.arange(len(g.core)), [len(h) for h in hits])
        s = np.concatenate([np.asarray(h, np.int64) for h in hits]) if len(q) else np.zeros(0, np.int64)
        self._measure(g, s, q, S, SR, term, circ, offset)

    def _measure(self, g, s, q, S, SR, term, circ, offset):
        """Cover the bins of the (source s, blocker q) pairs: term (point sources) or circ (circles, 2 senses).

        The blocker is its core ⊕ the disc of radius rho; the φ of the tangent rays touching the disc round a core
        vertex v (at distance d, direction α) are α ∓ arccos((R ∓ rho) / d) (ccw: α − arccos(R / |x − C|) over
        the disc; cw: α + …), and the blocker's interval spans those of its vertices."""
        rho = g.rho
        for lo in range(0, len(s), PAIR_BATCH):
            ss, qq = s[lo:lo + PAIR_BATCH], q[lo:lo + PAIR_BATCH]
            C, R = S[ss], SR[ss]
            ok = _core_distance(C, g.core[qq]) > rho + R + self.margin
            ss, qq, C, R = ss[ok], qq[ok], C[ok], R[ok]
            if not len(ss):
                continue
            V = g.core[qq] - C[:, None, :]  # (n, k, 2)
            d = np.hypot(V[..., 0], V[..., 1])
            ref = g.centre[qq] - C
            a_ref = np.arctan2(ref[:, 1], ref[:, 0])
            rel = np.mod(np.arctan2(V[..., 1], V[..., 0]) - a_ref[:, None] + math.pi, 2 * math.pi) - math.pi
            far = (d.max(axis=1) + rho + R) * (1 + 1e-6) + self.margin  # rounded up (float32 rounds by 6e-8)
            inner = np.arccos(np.clip((R[:, None] + rho) / d, -1.0, 1.0))  # the disc's near tangent
            outer = np.arccos(np.clip((R[:, None] - rho) / d, -1.0, 1.0))  # its far tangent
            if term is not None:  # R = 0: the ray directions α ± arcsin(rho / d) = α − π/2 + (π − outer, inner)
                self._cover(term.reshape(-1), ss, a_ref + (rel - (outer - math.pi / 2)).min(axis=1),
                            a_ref + (rel + (math.pi / 2 - inner)).max(axis=1), far, 1, 0)
            else:
                flat = circ.reshape(-1)
                self._cover(flat, offset + ss, a_ref + (rel - outer).min(axis=1), a_ref + (rel - inner).max(axis=1),
                            far, 2, 0)
                self._cover(flat, offset + ss, a_ref + (rel + inner).min(axis=1), a_ref + (rel + outer).max(axis=1),
                            far, 2, 1)

    def _cover(self, flat, src, lo, hi, far, senses, sense):
        """flat[(src·senses + sense)·BINS + k] ← min(·, far) for the bins k lying ANGLE_PAD inside [lo, hi]."""
        k0 = np.ceil((lo + ANGLE_PAD) / self.w).astype(np.int64)
        k1 = np.floor((hi - ANGLE_PAD) / self.w).astype(np.int64) - 1
        n = np.clip(k1 - k0 + 1, 0, BINS)
        if not n.sum():
            return
        row = np.repeat((src * senses + sense) * BINS, n)
        k = np.repeat(k0 - np.cumsum(n) + n, n) + np.arange(n.sum())
        np.minimum.at(flat, row + np.mod(k, BINS), np.repeat(far, n).astype(np.float32))

    # ----- lookups -------------------------------------------------------------------------------------------
    def _bins(self, angle):
        # floor by truncation of a positive number (angles above −8 turns); its rounding (≈ 1e-15 rad) is far
        # inside ANGLE_PAD
        return (np.asarray(angle) * (1 / self.w) + 8 * BINS).astype(np.int64) & (BINS - 1)

    def point_bound(self, codes, angle) -> np.ndarray:
        """The shadow bound of the rays from terminals ``codes`` at direction ``angle`` (radians, > −8 turns)."""
        return self.term[codes, self._bins(angle)]

    def circle_bound(self, circles, sense, angle) -> np.ndarray:
        """The shadow bound of the tangent rays leaving ``circles`` in ``sense`` (0 ccw, 1 cw) at the tangent point
        of normal angle ``angle`` (radians, > −8 turns)."""
        return self.circ[circles, sense, self._bins(angle)]

    def _bin(self, x, y):
        return self._bins(np.arctan2(y, x))

    def from_points(self, codes, D, L) -> np.ndarray:
        """Mask: the segments from terminals ``codes`` along D (not normalised) of length L are surely out of F."""
        return L > self.term[codes, self._bin(D[:, 0], D[:, 1])]

    def from_circles(self, circles, n, D, L) -> np.ndarray:
        """Mask: the segments leaving circles ``circles`` at the tangent point of unit normal n along D (a tangent
        direction, not normalised) with length L are surely out of F."""
        sense = (n[:, 0] * D[:, 1] - n[:, 1] * D[:, 0] <= 0).astype(np.int64)  # 0 ccw, 1 cw
        return L > self.circ[circles, sense, self._bin(n[:, 0], n[:, 1])]
