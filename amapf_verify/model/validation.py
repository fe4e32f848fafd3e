"""Instance validation: well-formedness, and the algorithm's requirements on the start/goal configuration.

Requirements (paper §3, eq. 4–5; §4 relaxes the first): with disc radius r,

1. *separation* — every two points of S ∪ T are at distance ≥ separation·r (4 for the original algorithm,
   2√3 for the relaxed one, the default);
2. *clearance* — every point of S ∪ T is outside every obstacle and at distance ≥ √5·r from it (eq. 5), and, when
   the instance has ``bounds``, inside the box at distance ≥ √5·r from its sides (outside the box is obstacle).

Every comparison is of a squared distance with an exactly given squared bound (sep²r², 5r²), decided by the
chosen kernel.  Only the pairs of points and the point–edge pairs that a spatial index (shapely's STRtree,
:func:`amapf_verify.geometry.batch.near_pairs`) finds within reach of the bound are measured — every other one is
surely farther — so both tests are O(m log m) rather than O(m²) and O(m·edges).  For the ``exact`` and
``symbolic`` kernels they run through the numpy interval filters of :mod:`amapf_verify.geometry.batch` first, and
only the pairs they cannot decide go to the exact predicate (:func:`amapf_verify.numbers.filtered.resolve`, the filter-then-exact scheme the
certifier's batches use too); ``float`` evaluates the plain float predicate (what float says).

Malformed input — polygons that are not simple or have zero area or repeated vertices — raises
:class:`~amapf_verify.errors.MalformedInput` (exit 2); violated requirements are returned as
:class:`Violation` records (exit 1).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from .. import geometry as G
from ..errors import MalformedInput
from ..geometry import batch
from ..numbers import get_kernel
from ..numbers.filtered import decide, resolve
from ..numbers.interval import enclose_scalar
from .constants import CLEARANCE, LAST_EXIT_SEPARATION, RELAXED_SEPARATION, SEPARATION
from .instance import Instance, load_instance

#: short names accepted for the bounds (``--separation 2sqrt3``; an algorithm's name stands for its requirement)
BOUND_ALIASES = {"2sqrt3": RELAXED_SEPARATION, "2sqrt2": LAST_EXIT_SEPARATION, "sqrt5": CLEARANCE,
                 **SEPARATION}
DEFAULT_SEPARATION = RELAXED_SEPARATION
DEFAULT_CLEARANCE = CLEARANCE


#: the named bounds as :func:`parse_bound` computes them through sympy (tests/model/test_validation.py checks the
#: table against it): the algorithms' own bounds need no sympy import, which costs ~0.9 s in a fresh process
NAMED_BOUNDS = {"2*sqrt(3)": ("2*sqrt(3)", "12"), "sqrt(5)": ("sqrt(5)", "5"), "4": ("4", "16"),
                "2*sqrt(2)": ("2*sqrt(2)", "8")}


def parse_bound(text, what: str = "separation"):
    """An exactly given non-negative constant: ``(canonical_text, squared_text)``.

    Accepts the aliases ``2sqrt3`` / ``sqrt5``, ``NsqrtM`` (N·√M) and any text of the number grammar (``4``,
    ``3.3``, ``7/2``, ``2*sqrt(3)``); numbers are taken as exact.  The square is formed symbolically (sympy), so
    (2√3)² is the integer 12 and comparisons against it stay rational."""
    raw = str(text).strip().replace("√", "sqrt")
    canon = BOUND_ALIASES.get(raw.replace(" ", "").lower())
    if canon is None:
        m = re.fullmatch(r"(\d+(?:\.\d+)?)?\s*sqrt\s*(\d+(?:\.\d+)?)", raw)
        canon = f"{m.group(1) + '*' if m.group(1) else ''}sqrt({m.group(2)})" if m else raw
    if canon in NAMED_BOUNDS:
        return NAMED_BOUNDS[canon]
    return _parse_bound_sympy(raw, canon, what)


def _parse_bound_sympy(raw, canon, what):
    import sympy

    from ..numbers import NumberSyntaxError

    S = get_kernel("symbolic")
    try:
        value = S.num(canon)
    except (NumberSyntaxError, ValueError, ZeroDivisionError) as exc:
        raise MalformedInput(f"not an exact number: {raw!r} ({exc})", f"--{what}") from None
    if S.sign(value) < 0:
        raise MalformedInput(f"must be non-negative, got {raw!r}", f"--{what}")
    return S.to_str(value), S.to_str(sympy.expand(value * value))


# ----- results --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Violation:
    """One violated requirement.  ``points``: ``(set, index)`` pairs, set ``"start"`` or ``"goal"``;
    ``distance`` the exact distance (text) and its float, ``required`` the bound (text) and its float."""

    kind: str  # "separation" | "clearance" | "bounds"
    points: tuple
    distance: str
    distance_float: float
    required: str
    required_float: float
    obstacle: int | None = None
    side: str | None = None
    #: clearance: the point is in the obstacle's interior; bounds: the point is outside the box
    inside: bool = False

    def to_json(self) -> dict:
        out = {"kind": self.kind, "points": [{"set": s, "index": i} for s, i in self.points],
               "distance": self.distance, "distance_float": self.distance_float,
               "required": self.required, "required_float": self.required_float}
        if self.obstacle is not None:
            out["obstacle"] = self.obstacle
        if self.side is not None:
            out["side"] = self.side
        if self.kind != "separation":
            out["inside"] = self.inside
        return out

    def message(self) -> str:
        who = " and ".join(f"{s} {i}" for s, i in self.points)
        got = f"{self.distance_float:.17g} (exactly {self.distance})"
        need = f"{self.required} ≈ {self.required_float:.17g}"
        if self.kind == "separation":
            return f"separation: {who} are {got} apart, need ≥ {need}"
        if self.kind == "clearance":
            if self.inside:
                return f"clearance: {who} lies inside obstacle {self.obstacle}, need ≥ {need} outside it"
            return f"clearance: {who} is {got} from obstacle {self.obstacle}, need ≥ {need}"
        if self.inside:
            return f"bounds: {who} is outside the workspace box (beyond {self.side} by {got}), need ≥ {need} inside"
        return f"bounds: {who} is {got} from the box side {self.side}, need ≥ {need}"


@dataclass
class ValidationResult:
    valid: bool
    violations: list = field(default_factory=list)
    kernel: str = "exact"
    separation: str = DEFAULT_SEPARATION
    clearance: str = DEFAULT_CLEARANCE
    #: how the pair and obstacle tests were decided: {"pairs", "pairs_filtered", "pairs_exact", ...}
    stats: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        return {"valid": self.valid, "violations": [v.to_json() for v in self.violations]}


# ----- the checks -----------------------------------------------------------------------------------------
def check_well_formed(K, instance: Instance, where: str = "instance") -> None:
    """Raise MalformedInput naming the first obstacle that is not a simple, non-degenerate polygon."""
    for k, poly in enumerate(instance.obstacles):
        pts = [(K.num(x), K.num(y)) for x, y in poly]
        defect = G.polygon_defect(K, pts)
        if defect is not None:
            raise MalformedInput(f"obstacle is not a simple non-degenerate polygon: {defect}",
                                 f"{where}: obstacles[{instance.shape_of(k)}]")


def validate(instance, separation=DEFAULT_SEPARATION, clearance=DEFAULT_CLEARANCE, kernel="exact",
             where: str | None = None) -> ValidationResult:
    """Check an instance (an :class:`Instance`, or anything :func:`load_instance` reads) against the separation
    and clearance requirements with the named kernel.  Returns a :class:`ValidationResult`; raises
    MalformedInput for malformed input (including non-simple polygons)."""
    if not isinstance(instance, Instance):
        where = where or (str(instance) if not isinstance(instance, dict) else "instance")
        instance = load_instance(instance)
    where = where or "instance"
    K = get_kernel(kernel)
    sep_text, sep_sq_text = parse_bound(separation, "separation")
    clr_text, clr_sq_text = parse_bound(clearance, "clearance")
    check_well_formed(K, instance, where)

    r = K.num(instance.radius)
    r_sq = r * r
    sep_sq = K.num(sep_sq_text) * r_sq
    clr_sq = K.num(clr_sq_text) * r_sq
    E = get_kernel("exact")  # the required bounds are reported exactly, whatever kernel decides
    sep_req = E.num(sep_text) * E.num(instance.radius)
    clr_req = E.num(clr_text) * E.num(instance.radius)
    labels = [("start", i) for i in range(len(instance.starts))] + [("goal", i) for i in range(len(instance.goals))]
    points = [(K.num(x), K.num(y)) for x, y in list(instance.starts) + list(instance.goals)]
    stats: dict = {}

    def dist(sq):
        return K.to_str(K.sqrt(sq)), K.to_float(K.sqrt(sq))

    violations = []
    for i, j, sq in _separation_violations(K, points, sep_sq, stats):
        d, df = dist(sq)
        violations.append(Violation("separation", (labels[i], labels[j]), d, df, E.to_str(sep_req),
                                    E.to_float(sep_req)))
    polys = [[(K.num(x), K.num(y)) for x, y in poly] for poly in instance.obstacles]
    for i, k, sq, inside in _by_shape(K, instance, points, polys, _clearance_violations(K, points, polys, clr_sq,
                                                                                         stats)):
        d, df = dist(sq)
        violations.append(Violation("clearance", (labels[i],), d, df, E.to_str(clr_req), E.to_float(clr_req),
                                    obstacle=k, inside=inside))
    if instance.bounds is not None:
        (x0, y0), (x1, y1) = [(K.num(x), K.num(y)) for x, y in instance.bounds]
        for i, (px, py) in enumerate(points):
            for side, gap in (("xmin", px - x0), ("xmax", x1 - px), ("ymin", py - y0), ("ymax", y1 - py)):
                s = K.sign(gap)
                if s < 0 or K.cmp(gap * gap, clr_sq) < 0:
                    violations.append(Violation("bounds", (labels[i],), K.to_str(gap), K.to_float(gap),
                                                E.to_str(clr_req), E.to_float(clr_req), side=side, inside=s < 0))
    return ValidationResult(valid=not violations, violations=violations, kernel=K.name, separation=sep_text,
                            clearance=clr_text, stats=stats)


def _separation_violations(K, points, sep_sq, stats):
    """(i, j, squared distance) for every pair i < j closer than √sep_sq, in (i, j) order.  Only the pairs a
    spatial index (:func:`~amapf_verify.geometry.batch.near_pairs`) finds within reach of the bound are measured:
    every other pair is surely farther apart (O(m log m), not the m² pairs)."""
    n = len(points)
    stats["pairs"] = n * (n - 1) // 2
    if n < 2:
        return []
    P = batch.points_iv(K, points)
    bound_hi = K.interval(sep_sq)[1] if K.exact else float(sep_sq)
    box = (P.x.lo, P.y.lo, P.x.hi, P.y.hi)
    i, j = batch.near_pairs(box, box, math.nextafter(math.sqrt(bound_hi), math.inf))
    i, j = i[i < j], j[i < j]
    stats["pairs_near"] = len(i)
    if not K.exact:
        # what float says: the float kernel's own predicate, dx·dx + dy·dy against the rounded bound (a pair the
        # index leaves out has |dx| or |dy| above √bound, so its float square is ≥ the bound too)
        xs = np.array([p[0] for p in points], dtype=float)
        ys = np.array([p[1] for p in points], dtype=float)
        dx, dy = xs[i] - xs[j], ys[i] - ys[j]
        sq = dx * dx + dy * dy
        stats["pairs_float"] = stats["pairs"]
        return [(int(i[t]), int(j[t]), float(sq[t])) for t in np.nonzero(sq < sep_sq)[0].tolist()]
    signs, undecided = batch.compare_sq_dist_point_pairs(K, P, i, j, sep_sq)
    stats["pairs_exact"] = int(undecided.sum())
    stats["pairs_filtered"] = stats["pairs"] - stats["pairs_exact"]

    def exact_sign(t):
        return G.compare_sq(K, G.squared_distance(K, points[i[t]], points[j[t]]), sep_sq)

    exact = resolve(signs, undecided, exact_sign)
    return [(int(i[t]), int(j[t]), G.squared_distance(K, points[i[t]], points[j[t]]))
            for t in np.nonzero(exact < 0)[0].tolist()]


def _by_shape(K, instance, points, polys, found):
    """Clearance violations per (point, obstacle as given): a polygon with holes is held as several simple pieces
    (:mod:`amapf_verify.geometry.holes`), so a point near it may be near several; the least distance is kept,
    and a point at distance 0 is inside when it is interior to the union of the shape's pieces (a point on a cut
    between two pieces is inside the shape although on the boundary of both)."""
    if instance.piece_origin is None:
        return found
    best = {}
    for i, k, sq, inside in found:
        key = (i, instance.shape_of(k))
        if key not in best or K.cmp(sq, best[key][0]) < 0:
            best[key] = (sq, inside or (key in best and best[key][1]))
        elif inside:
            best[key] = (best[key][0], True)
    out = []
    for (i, shape), (sq, inside) in sorted(best.items()):
        if not inside and K.sign(sq) == 0:
            pieces = [polys[k] for k in range(len(polys)) if instance.shape_of(k) == shape]
            inside = G.point_in_region(K, points[i], pieces) < 0
        out.append((i, shape, sq, inside))
    return out


def _near_obstacle_pairs(K, P, polys, bound_sq):
    """(point, obstacle) index arrays of the pairs not proven far: a rigorous lower bound of the distance to the
    obstacle's bounding box (gaps rounded down, the square sum shrunk by 8 ulps) against the bound's upper end."""
    boxes = np.array([(min(K.interval(v[0])[0] for v in poly), max(K.interval(v[0])[1] for v in poly),
                       min(K.interval(v[1])[0] for v in poly), max(K.interval(v[1])[1] for v in poly))
                      for poly in polys], dtype=float).reshape(-1, 4)
    b_hi = K.interval(bound_sq)[1]
    out_i, out_k = [], []
    block = max(1, 2_000_000 // max(1, len(polys)))
    for start in range(0, len(P), block):
        sl = slice(start, min(len(P), start + block))
        xlo, xhi = P.x.lo[sl, None], P.x.hi[sl, None]
        ylo, yhi = P.y.lo[sl, None], P.y.hi[sl, None]
        with np.errstate(over="ignore", invalid="ignore"):
            gx = np.maximum(np.maximum(np.nextafter(boxes[None, :, 0] - xhi, -np.inf),
                                       np.nextafter(xlo - boxes[None, :, 1], -np.inf)), 0.0)
            gy = np.maximum(np.maximum(np.nextafter(boxes[None, :, 2] - yhi, -np.inf),
                                       np.nextafter(ylo - boxes[None, :, 3], -np.inf)), 0.0)
            low = (gx * gx + gy * gy) * (1 - 2.0 ** -50)
        ii, kk = np.nonzero(~(low > b_hi))
        out_i.append(ii + start)
        out_k.append(kk)
    return np.concatenate(out_i), np.concatenate(out_k)


def _clearance_violations(K, points, polys, clr_sq, stats):
    """(point, obstacle, squared distance, inside) for every point closer than √clr_sq to an obstacle (or in it).

    Exact kernels: only the point–edge pairs a spatial index (:func:`~amapf_verify.geometry.batch.near_pairs`)
    finds within reach of the bound are measured in intervals — every other edge is surely farther — and each
    point is located in the polygons whose box holds it; a (point, obstacle) pair that is not surely clear is
    decided exactly."""
    out = []
    stats["point_obstacle"] = len(points) * len(polys)
    stats["point_obstacle_exact"] = 0
    if not points or not polys:
        return out
    P = batch.points_iv(K, points)
    near_i, near_k = _near_obstacle_pairs(K, P, polys, clr_sq)
    if not K.exact:
        for k in np.unique(near_k).tolist():
            poly = polys[k]
            for i in near_i[near_k == k].tolist():  # what float says: the float kernel's own predicates
                sq = G.sq_dist_point_polygon(K, points[i], poly)
                if K.cmp(sq, clr_sq) < 0:
                    out.append((i, k, sq, G.point_in_polygon(K, points[i], poly) < 0))
        out.sort(key=lambda t: (t[0], t[1]))
        return out
    # every edge of every polygon, the polygon it belongs to, its ends
    edge_poly = np.repeat(np.arange(len(polys)), [len(poly) for poly in polys])
    A = batch.points_iv(K, [v for poly in polys for v in poly])
    B = batch.points_iv(K, [poly[(e + 1) % len(poly)] for poly in polys for e in range(len(poly))])
    hull = (np.minimum(A.x.lo, B.x.lo), np.minimum(A.y.lo, B.y.lo), np.maximum(A.x.hi, B.x.hi),
            np.maximum(A.y.hi, B.y.hi))
    reach = math.nextafter(math.sqrt(K.interval(clr_sq)[1]), math.inf)  # ≥ the bound's distance
    pi, ei = batch.near_pairs((P.x.lo, P.y.lo, P.x.hi, P.y.hi), hull, reach)
    stats["point_edge_pairs_measured"] = len(pi)
    signs, undecided = decide(batch.iv_sq_dist_points_segments_paired(P.take(pi), A.take(ei), B.take(ei)),
                              enclose_scalar(K, clr_sq))
    close = undecided | (signs < 0)  # an edge not surely at ≥ the bound
    suspects = set(zip(pi[close].tolist(), edge_poly[ei[close]].tolist()))
    for k in np.unique(near_k).tolist():  # a point clear of every edge may still lie inside
        near = near_i[near_k == k]
        loc, loc_u = batch.points_in_polygon(K, P.take(near), polys[k])
        suspects.update((int(i), k) for i in near[loc_u | (loc < 0)].tolist())
    for i, k in sorted(suspects):
        stats["point_obstacle_exact"] += 1
        sq = G.sq_dist_point_polygon(K, points[i], polys[k])
        if K.cmp(sq, clr_sq) < 0:
            out.append((i, k, sq, G.point_in_polygon(K, points[i], polys[k]) < 0))
    return out
