"""Paths of the planner: sequences of the geometry's pieces (:class:`~amapf_verify.geometry.pieces.Segment`,
:class:`~amapf_verify.geometry.pieces.Arc`) with exact kernel coordinates, each carrying a float shadow
(:class:`SegmentShadow`, :class:`ArcShadow`) for batch filtering — never for decisions that safety depends on."""

from __future__ import annotations

import math

import numpy as np
import shapely

from amapf_verify import geometry as G
from amapf_verify.model import Path as PlanPath

#: angular step of the polylines standing for arcs in float filters (their sagitta is added to the slack)
ARC_STEP = 0.2


def _f(K, p):
    return np.array([K.to_float(p[0]), K.to_float(p[1])])


class SegmentShadow:
    """The float picture of a :class:`~amapf_verify.geometry.pieces.Segment` for the planner's batch filters."""

    __slots__ = ("af", "bf", "sagitta")

    def __init__(self, af, bf):
        self.af, self.bf = af, bf
        self.sagitta = 0.0

    def length(self) -> float:
        return float(np.hypot(*(self.bf - self.af)))

    def float_bbox(self):
        return np.minimum(self.af, self.bf), np.maximum(self.af, self.bf)

    def polyline(self):
        return shapely.linestrings([self.af, self.bf])

    def float_distance(self, P: np.ndarray) -> np.ndarray:
        d = self.bf - self.af
        L = float(d @ d)
        w = P - self.af
        t = np.clip((w @ d) / L, 0.0, 1.0) if L > 0 else np.zeros(len(P))
        return np.hypot(*(w - t[:, None] * d).T)


class ArcShadow:
    """The float picture of an :class:`~amapf_verify.geometry.pieces.Arc`: centre, ends, radius, start angle and
    sweep, and the polyline (steps of :data:`ARC_STEP`) whose sagitta the filters add to their slack."""

    __slots__ = ("cf", "sf", "ef", "rhof", "ccw", "a0", "sweep", "sagitta", "_steps")

    def __init__(self, cf, sf, ef, rhof, ccw):
        self.cf, self.sf, self.ef, self.rhof, self.ccw = cf, sf, ef, rhof, ccw
        a0 = math.atan2(*(self.sf - self.cf)[::-1])
        a1 = math.atan2(*(self.ef - self.cf)[::-1])
        sweep = (a1 - a0) if self.ccw else (a0 - a1)
        self.a0 = a0
        self.sweep = sweep % (2 * math.pi)
        steps = max(1, math.ceil(self.sweep / ARC_STEP))
        self.sagitta = self.rhof * (1 - math.cos(self.sweep / steps / 2))
        self._steps = steps

    def length(self) -> float:
        return self.rhof * self.sweep

    def float_bbox(self):
        """A box holding the arc (its circle's box clipped by nothing: cheap and enough for a wall pre-filter)."""
        return self.cf - self.rhof, self.cf + self.rhof

    def sample(self) -> np.ndarray:
        sgn = 1.0 if self.ccw else -1.0
        ang = self.a0 + sgn * np.linspace(0.0, self.sweep, self._steps + 1)
        pts = self.cf + self.rhof * np.stack([np.cos(ang), np.sin(ang)], axis=1)
        pts[0], pts[-1] = self.sf, self.ef
        return pts

    def polyline(self):
        return shapely.linestrings(self.sample())

    def float_distance(self, P: np.ndarray) -> np.ndarray:
        w = P - self.cf
        d = np.hypot(w[:, 0], w[:, 1])
        ang = np.arctan2(w[:, 1], w[:, 0]) - self.a0
        if not self.ccw:
            ang = -ang
        ang = np.mod(ang, 2 * math.pi)
        inside = ang <= self.sweep
        ends = np.minimum(np.hypot(*(P - self.sf).T), np.hypot(*(P - self.ef).T))
        return np.where(inside, np.abs(d - self.rhof), ends)


def segment(K, a, b, af=None, bf=None) -> G.Segment:
    """The straight piece [a, b] with its float shadow (float end points given, or converted)."""
    af = _f(K, a) if af is None else np.asarray(af, dtype=float)
    bf = _f(K, b) if bf is None else np.asarray(bf, dtype=float)
    return G.Segment(a, b, SegmentShadow(af, bf))


def arc(K, center, start, end, ccw, rho, cf=None, sf=None, ef=None, rhof=None) -> G.Arc:
    """The arc round ``center`` (radius ``rho``, a kernel number) from ``start`` to ``end``, ccw when ``ccw``, with
    its float shadow."""
    cf = _f(K, center) if cf is None else np.asarray(cf, dtype=float)
    sf = _f(K, start) if sf is None else np.asarray(sf, dtype=float)
    ef = _f(K, end) if ef is None else np.asarray(ef, dtype=float)
    rhof = K.to_float(rho) if rhof is None else float(rhof)
    return G.Arc(center, start, end, bool(ccw), radius=rho, shadow=ArcShadow(cf, sf, ef, rhof, bool(ccw)))


def tail_from(K, piece, p, pf=None):
    """The part of the piece from its point p (float picture ``pf``, or converted) to its end."""
    pf = _f(K, p) if pf is None else np.asarray(pf, dtype=float)
    sh = piece.shadow
    if isinstance(piece, G.Segment):
        return piece.tail_from(p, SegmentShadow(pf, sh.bf))
    return piece.tail_from(p, ArcShadow(sh.cf, pf, sh.ef, sh.rhof, piece.ccw))


def extreme_points(K, piece):
    """The end points and, for an arc, its extreme points in ±x, ±y in range (the walls are axis-parallel)."""
    out = [piece.start, piece.end]
    if isinstance(piece, G.Arc):
        one, zero = K.one, K.zero
        for w in ((one, zero), (zero, one), (-one, zero), (zero, -one)):
            if G.arc_contains_direction(K, piece, w):
                out.append((piece.center[0] + piece.radius * w[0], piece.center[1] + piece.radius * w[1]))
    return out


class GPath:
    """A path γ from ``start`` through ``pieces`` (Segment / Arc with shadows, each starting where the previous one
    ends)."""

    __slots__ = ("start", "pieces", "length", "agent", "goal", "trace_index", "_dist_cache", "filter_pieces")

    def __init__(self, start, pieces, agent=None, goal=None, filter_pieces=None):
        self.start = start
        self.pieces = list(pieces)
        #: the same pieces in the interval filter kernel (exact planning kernels, assigned paths), or None
        self.filter_pieces = filter_pieces
        self.length = float(sum(p.shadow.length() for p in self.pieces))
        self.agent, self.goal = agent, goal
        self.trace_index = None
        self._dist_cache = {}

    @property
    def end(self):
        return self.pieces[-1].end if self.pieces else self.start

    def float_distance(self, P: np.ndarray, key=None) -> np.ndarray:
        """Float distances from every point of P to the path (cached under ``key``)."""
        if key is not None and key in self._dist_cache:
            return self._dist_cache[key]
        if not self.pieces:
            d = np.hypot(*(P - np.array([float(self.start[0]), float(self.start[1])])).T)
        else:
            d = np.min(np.stack([pc.shadow.float_distance(P) for pc in self.pieces]), axis=0)
        if key is not None:
            self._dist_cache[key] = d
        return d

    def to_plan(self) -> PlanPath:
        return PlanPath.from_pieces(self.start, self.pieces)
