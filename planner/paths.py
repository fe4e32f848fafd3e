"""Paths of the planner: sequences of straight pieces and circular arcs with exact kernel coordinates, plus a float
shadow of each piece for batch filtering (never for decisions that safety depends on)."""

from __future__ import annotations

import math

import numpy as np
import shapely

from amapf_verify import geometry as G
from amapf_verify.model import Arc as PlanArc
from amapf_verify.model import Line as PlanLine
from amapf_verify.model import Path as PlanPath

#: angular step of the polylines standing for arcs in float filters (their sagitta is added to the slack)
ARC_STEP = 0.2


def _f(K, p):
    return np.array([K.to_float(p[0]), K.to_float(p[1])])


class Seg:
    """The straight piece [a, b]."""

    kind = "line"

    def __init__(self, K, a, b, af=None, bf=None):
        self.a, self.b = a, b
        self.af = _f(K, a) if af is None else np.asarray(af, dtype=float)
        self.bf = _f(K, b) if bf is None else np.asarray(bf, dtype=float)
        self.sagitta = 0.0

    @property
    def start(self):
        return self.a

    @property
    def end(self):
        return self.b

    def length(self) -> float:
        return float(np.hypot(*(self.bf - self.af)))

    def float_bbox(self):
        return np.minimum(self.af, self.bf), np.maximum(self.af, self.bf)

    def polyline(self):
        return shapely.linestrings([self.af, self.bf])

    def extreme_points(self, K):
        return [self.a, self.b]

    def float_distance(self, P: np.ndarray) -> np.ndarray:
        d = self.bf - self.af
        L = float(d @ d)
        w = P - self.af
        t = np.clip((w @ d) / L, 0.0, 1.0) if L > 0 else np.zeros(len(P))
        return np.hypot(*(w - t[:, None] * d).T)

    def sq_dist_point(self, K, p):
        return G.sq_dist_point_segment(K, p, self.a, self.b)

    def sq_dist_polygon(self, K, poly):
        return G.sq_dist_segment_polygon(K, self.a, self.b, poly)

    def crossings(self, K, c, rho_sq):
        """(position, point, kind) of proper crossings of the circle, ordered along the piece."""
        return G.segment_circle_crossings(K, self.a, self.b, c, rho_sq)

    def points_at_distance(self, K, c, d_sq):
        return G.point_on_segment_at_distance(K, self.a, self.b, c, d_sq)

    def position(self, K, p):
        """A number increasing along the piece, for ordering points on it."""
        return (p[0] - self.a[0]) * (self.b[0] - self.a[0]) + (p[1] - self.a[1]) * (self.b[1] - self.a[1])

    def tail_from(self, K, p, pf=None):
        """The part of the piece from its point p to its end."""
        return Seg(K, p, self.b, pf, self.bf)

    def to_plan(self):
        return PlanLine(self.b)


class Arc:
    """The arc round ``center`` (radius ``rho``, a kernel number) from ``start`` to ``end``, ccw when ``ccw``."""

    kind = "arc"

    def __init__(self, K, center, start, end, ccw, rho, cf=None, sf=None, ef=None, rhof=None):
        self.arc = G.ArcPiece(center, start, end, bool(ccw))
        self.center, self.ccw, self.rho = center, bool(ccw), rho
        self.cf = _f(K, center) if cf is None else np.asarray(cf, dtype=float)
        self.sf = _f(K, start) if sf is None else np.asarray(sf, dtype=float)
        self.ef = _f(K, end) if ef is None else np.asarray(ef, dtype=float)
        self.rhof = K.to_float(rho) if rhof is None else float(rhof)
        a0 = math.atan2(*(self.sf - self.cf)[::-1])
        a1 = math.atan2(*(self.ef - self.cf)[::-1])
        sweep = (a1 - a0) if self.ccw else (a0 - a1)
        self.a0 = a0
        self.sweep = sweep % (2 * math.pi)
        steps = max(1, math.ceil(self.sweep / ARC_STEP))
        self.sagitta = self.rhof * (1 - math.cos(self.sweep / steps / 2))
        self._steps = steps

    @property
    def start(self):
        return self.arc.start

    @property
    def end(self):
        return self.arc.end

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

    def extreme_points(self, K):
        """The end points and the arc's extreme points in ±x, ±y (the walls are axis-parallel)."""
        out = [self.arc.start, self.arc.end]
        one, zero = K.one, K.zero
        for w in ((one, zero), (zero, one), (-one, zero), (zero, -one)):
            if G.arc_contains_direction(K, self.arc, w):
                out.append((self.center[0] + self.rho * w[0], self.center[1] + self.rho * w[1]))
        return out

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

    def sq_dist_point(self, K, p):
        return G.sq_dist_point_arc(K, p, self.arc)

    def sq_dist_polygon(self, K, poly):
        return G.sq_dist_arc_polygon(K, self.arc, poly)

    def crossings(self, K, c, rho_sq):
        return G.arc_circle_crossings(K, self.arc, c, rho_sq)

    def points_at_distance(self, K, c, d_sq):
        return G.arc_points_at_distance(K, self.arc, c, d_sq)

    def position(self, K, p):
        return G.arc_parameter(K, self.arc, p)

    def tail_from(self, K, p, pf=None):
        return Arc(K, self.center, p, self.arc.end, self.ccw, self.rho, self.cf, pf, self.ef, self.rhof)

    def to_plan(self):
        return PlanArc(self.center, self.arc.end, self.ccw)


class GPath:
    """A path γ from ``start`` through ``pieces`` (Seg / Arc, each starting where the previous one ends)."""

    __slots__ = ("start", "pieces", "length", "agent", "goal", "trace_index", "_dist_cache")

    def __init__(self, start, pieces, agent=None, goal=None):
        self.start = start
        self.pieces = list(pieces)
        self.length = float(sum(p.length() for p in self.pieces))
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
            d = np.min(np.stack([pc.float_distance(P) for pc in self.pieces]), axis=0)
        if key is not None:
            self._dist_cache[key] = d
        return d

    def to_plan(self) -> PlanPath:
        return PlanPath(self.start, [pc.to_plan() for pc in self.pieces])
