"""Per-run checks of the lemma instances in a planner trace (docs/formats.md, ``amapf-verify-trace/1``), exactly.

For every iteration (exact kernel; the trace's numbers are re-read exactly):
  * 6(a): the Lemma 2 triangle A = γ_j(t), B = s_i against every standing agent C: hypotheses |AB| = 2r,
    |AC| ≥ 2r, |BC| ≥ 2√3 r, and the conclusion dist(C, [A, B]) ≥ 2r;
  * 6(b): Lemma 3 — γ_j has exactly one point at distance 2r from τ and its last piece is the straight segment from
    that point to τ; and Lemma 4 with A = τ, B = γ_j(t'), C = s_i against every standing D;
  * every added straight segment [s_i, junction]: Lemma 1's hypotheses (|s_i − o| ≥ √5 r for obstacle points o,
    |s_i − junction| ≤ 2r) and its conclusion (segment at distance ≥ r from every obstacle; filled goal discs are
    obstacles of radius r).
For a ``last-exit`` trace (proofs/last_exit.py) the separation is 2√2 r instead of 2√3 r: every step-6 move is a
Lemma 2 triangle (|BC| ≥ 2√2 r); a filled goal is a disc of radius 2r (Lemma 1 with clearance 2√2 r, radius 2r:
|s_i − g| ≥ 2√2 r, conclusion dist(g, [s_i, junction]) ≥ 2r); and a move whose junction P lies inside B(τ, 2r)
("6b") is checked for Lemma 3 and for Lemma 5 with A = τ, E = the entry point, P, C = s_i (hypotheses |AE| = 2r,
P on [A, E], |CP| ≤ 2r, |AC| ≥ 2√2 r; conclusion |EC| ≤ 2r), and its cost detour [E, s_i] for Lemma 1 (clear of
every obstacle by r and of every filled goal, τ included, by 2r).  Standing agents, polygons and filled goals far
from a segment are passed by a float filter (:func:`clearly_far`) whose margin is 10⁷ times its rounding error;
polygons whose vertex boxes are farther than the bound from the segment's box are skipped (:class:`PolygonBoxes`,
a shapely STRtree); a segment's distance to a polygon is decided against the bound edge by edge, never as an
exact minimum (:func:`segment_clear_of_polygon`: ties between equal candidates built from nested radicals cost
10⁵-bit signs), each test in the interval filter kernel first and exactly where it is undecided.
A violated hypothesis is reported with the iteration, the move and the points; a violated conclusion with
hypotheses holding would refute the lemma (never expected).  Distances and containment are the geometry's exact
ones (:mod:`amapf_verify.geometry.distances`, :mod:`~amapf_verify.geometry.polygons`); the circle constructions
along a path are still local (their degenerate arcs differ: a closed arc here is a full circle).
"""

from __future__ import annotations

import math
from functools import lru_cache

from amapf_verify.geometry.containment import point_in_polygon
from amapf_verify.geometry.distances import sq_dist_point_segment
from amapf_verify.geometry.polygons import edges, segment_edge_at_least, sq_dist_point_polygon
from amapf_verify.geometry.predicates import point_on_segment
from amapf_verify.numbers import exact, get_kernel
from amapf_verify.numbers import interval as iv
from amapf_verify.numbers.interval_filter import IK, Undecided, of_kernel_number
from amapf_verify.numbers.parse import parse_expression
from amapf_verify.model.constants import CLEARANCE_SQ, LAST_EXIT_SEPARATION_SQ, RELAXED_SEPARATION_SQ

K = get_kernel("exact")

#: how the filtered polygon tests were decided (bench/bench_per_run.py prints them): polygons skipped by their
#: boxes, polygon tests made, edge tests the interval filter decided, edge tests it left to the exact kernel
FILTER_STATS = {"polygons_skipped": 0, "polygon_tests": 0, "edges_filtered": 0, "edges_exact": 0}


#: structural keys of expression nodes, and the one √ node per radicand structure (see :func:`_shared_sqrt`)
_STRUCTURE: dict = {}
_SQRT_OF: dict = {}
SHARED_SQRT_CACHE = 1 << 18


def _structure_key(x, memo):
    """A key equal for equal expression trees (rationals by value, nodes by operation and operands' keys)."""
    if isinstance(x, exact.MPQ):
        return ("q", x)
    k = memo.get(id(x))
    if k is None:
        k = (x.op, _structure_key(x.a, memo), None if x.b is None else _structure_key(x.b, memo))
        k = memo[id(x)] = _STRUCTURE.setdefault(k, len(_STRUCTURE))
    return k


def _shared_sqrt(x):
    """√x, one node for every radicand of the same structure.  A trace's text repeats sub-expressions (a shared
    node is written out at each use), so a plain parse makes a new radical per occurrence: the separation bound
    grows with 2^(distinct radicals), and the exact ties of Lemma 5 (P on [A, E], |AE| = 2r) cost 4–5× more bits.
    The value is the same either way; only the sharing differs."""
    if not isinstance(x, exact.Real):
        return K._checked_sqrt(x)
    if len(_STRUCTURE) > SHARED_SQRT_CACHE:
        _STRUCTURE.clear()
        _SQRT_OF.clear()
    key = _structure_key(x, {})
    node = _SQRT_OF.get(key)
    if node is None:
        node = _SQRT_OF[key] = K._checked_sqrt(x)
    return node


@lru_cache(maxsize=1 << 16)
def _num_cached(x):
    if isinstance(x, str) and "sqrt" in x:
        return parse_expression(x, K.from_rational, _shared_sqrt)
    return K.num(x)


def _num(x):
    """A trace number, exactly: the same text recurs in every iteration (standing agents, junctions), and a
    junction's text is an expression with nested radicals — parsed once, equal texts give the one node, and
    equal radicands one radical (:func:`_shared_sqrt`)."""
    try:
        return _num_cached(x)
    except TypeError:  # unhashable: parse as it is
        return K.num(x)


def _pt(p):
    """A trace/instance point as exact numbers (ints, exact mpq from the exact JSON reader, or number text)."""
    return (_num(p[0]), _num(p[1]))


def _shown(p) -> str:
    """A trace/instance point as a message prints it: the exact text of a plain parse of what the file says (the
    shared-radical parse of :func:`_num` is the same value, but its expression may print differently)."""
    return f"{K.to_str(K.num(p[0]))},{K.to_str(K.num(p[1]))}"


class PolygonBoxes:
    """The obstacle pieces' boxes in a shapely STRtree, built once per trace: the boxes are outward-rounded
    enclosures of the vertices (a closed polygon lies in its vertices' box).  :meth:`near` skips a polygon only
    when its box and the segment's box are more than √bound apart in x or in y — then every point of the polygon
    is more than √bound from every point of the segment (|p − q| ≥ |p_x − q_x|), so that polygon provably
    satisfies any test of the form "distance ≥ √bound"."""

    def __init__(self, polygons):
        import shapely

        self.n = len(polygons)
        if not polygons:
            self.tree = None
            return
        lo_x, lo_y, hi_x, hi_y = [], [], [], []
        for poly in polygons:
            xs, ys = [K.interval(v[0]) for v in poly], [K.interval(v[1]) for v in poly]
            lo_x.append(min(lo for lo, _ in xs))
            hi_x.append(max(hi for _, hi in xs))
            lo_y.append(min(lo for lo, _ in ys))
            hi_y.append(max(hi for _, hi in ys))
        self.tree = shapely.STRtree(shapely.box(lo_x, lo_y, hi_x, hi_y))

    def near(self, a, b, bound_sq) -> list:
        """Indices (ascending) of the polygons that may come within √bound_sq of the segment [a, b]."""
        if self.tree is None:
            return []
        import shapely

        rho = iv.sqrt(K.interval(bound_sq))[1]  # ≥ √bound_sq
        ax, ay, bx, by = (K.interval(c) for c in (a[0], a[1], b[0], b[1]))
        # the segment's box widened by rho, each end rounded outward (one ulp beyond the nearest rounding)
        lo_x = math.nextafter(min(ax[0], bx[0]) - rho, -math.inf)
        lo_y = math.nextafter(min(ay[0], by[0]) - rho, -math.inf)
        hi_x = math.nextafter(max(ax[1], bx[1]) + rho, math.inf)
        hi_y = math.nextafter(max(ay[1], by[1]) + rho, math.inf)
        # envelope intersection of closed boxes: comparisons of the doubles as given (touching boxes are kept)
        hits = sorted(int(i) for i in self.tree.query(shapely.box(lo_x, lo_y, hi_x, hi_y)))
        FILTER_STATS["polygons_skipped"] += self.n - len(hits)
        return hits


def _ik_point(p):
    return (of_kernel_number(K, p[0]), of_kernel_number(K, p[1]))


def segment_clear_of_polygon(a, b, poly, bound_sq) -> bool:
    """|[a, b] − poly|² ≥ bound_sq (> 0), exactly: what ``K.cmp(sq_dist_segment_polygon(K, a, b, poly), bound_sq)
    >= 0`` says, decided edge by edge against the bound (:func:`~amapf_verify.geometry.polygons.
    segment_polygon_at_least`: no minimum, so no exact ties between equal candidates).  Each test runs first in
    the interval filter kernel (an answer it gives is the exact kernel's: every sign it took was decided by an
    enclosure); where it raises Undecided that test is made in the exact kernel."""
    FILTER_STATS["polygon_tests"] += 1
    ia, ib, ibound = _ik_point(a), _ik_point(b), of_kernel_number(K, bound_sq)
    ipoly = [_ik_point(v) for v in poly]
    try:
        outside = point_in_polygon(IK, ia, ipoly) > 0
    except Undecided:
        outside = point_in_polygon(K, a, poly) > 0
    if not outside:
        return False  # inside or on the boundary: distance 0
    for (c, d), (ic, id_) in zip(edges(poly), edges(ipoly)):
        try:
            ok = segment_edge_at_least(IK, ia, ib, ic, id_, ibound)
            FILTER_STATS["edges_filtered"] += 1
        except Undecided:
            ok = segment_edge_at_least(K, a, b, c, d, bound_sq)
            FILTER_STATS["edges_exact"] += 1
        if not ok:
            return False
    return True


def _d2(p, q):
    return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1])


def _f(p):
    return (K.to_float(p[0]), K.to_float(p[1]))


def _fseg_d2(P, X, Y) -> float:
    dx, dy = Y[0] - X[0], Y[1] - X[1]
    wx, wy = P[0] - X[0], P[1] - X[1]
    L = dx * dx + dy * dy
    t = min(1.0, max(0.0, (wx * dx + wy * dy) / L)) if L > 0 else 0.0
    ex, ey = X[0] + t * dx - P[0], X[1] + t * dy - P[1]
    return ex * ex + ey * ey


def clearly_far(P, X, Y, bound2: float, scale2: float) -> bool:
    """A float filter: True only when dist(P, [X, Y])² exceeds ``bound2`` by far more than any rounding error.

    The points are the kernel's numbers correctly rounded to doubles (relative error ≤ 2⁻⁵³); every squared
    distance below is a few operations on coordinates of magnitude ≤ √scale2, so its absolute error is
    ≤ ~50·2⁻⁵²·(1 + scale2) < 10⁻¹⁴·(1 + scale2) (the nearest point X + t·(Y − X) is off by a few ulps of the
    coordinates whatever |XY|).  A margin of 10⁻⁷·(1 + scale2) is 10⁷ times that: a True here is what the exact
    comparison would say.  False decides nothing (the exact check runs)."""
    return _fseg_d2(P, X, Y) > bound2 + 1e-7 * (1.0 + scale2)


def polygon_clearly_clear(v, fv, fx, poly, fpoly, clear2_f: float, r2_f: float) -> bool:
    """A filter for Lemma 1 against one polygon: True only when |v − poly| ≥ √clear2 and dist([v, x], poly) ≥ r
    certainly.  v (exact, rational) is outside the polygon (exact), and every edge is farther than the bounds
    from v and from the segment's midpoint by more than the half-length (triangle inequality: every point of
    [v, x] is within half its length of the midpoint) — with :func:`clearly_far`'s margin."""
    mx, my = (fv[0] + fx[0]) / 2, (fv[1] + fx[1]) / 2
    h = ((fx[0] - fv[0]) ** 2 + (fx[1] - fv[1]) ** 2) ** 0.5 / 2 * (1 + 1e-12) + 1e-12
    seg_bound = (r2_f ** 0.5 + h) ** 2
    scale2 = max(abs(c) for c in fv + fx + tuple(q for p in fpoly for q in p)) ** 2
    n = len(fpoly)
    for k in range(n):
        a, b = fpoly[k], fpoly[(k + 1) % n]
        if not (clearly_far(fv, a, b, clear2_f, scale2) and clearly_far((mx, my), a, b, seg_bound, scale2)):
            return False
    return K.sign(sq_dist_point_polygon(K, v, poly)) > 0  # outside (the distance is 0 inside)


def _path_pieces(path):
    """[(kind, start, end, center, ccw)] with exact points."""
    cur = _pt(path["start"])
    out = []
    for pc in path["pieces"]:
        if "line" in pc:
            nxt = _pt(pc["line"])
            out.append(("line", cur, nxt, None, None))
        else:
            a = pc["arc"]
            nxt = _pt(a["to"])
            out.append(("arc", cur, nxt, _pt(a["center"]), bool(a.get("ccw", True))))
        cur = nxt
    return out


def _line_points_at(P0, P1, tau, R2):
    """Parameters t ∈ [0,1] (as kernel numbers) with |P0 + t(P1 − P0) − τ|² = R²."""
    d = (P1[0] - P0[0], P1[1] - P0[1])
    w = (P0[0] - tau[0], P0[1] - tau[1])
    a = d[0] * d[0] + d[1] * d[1]
    b = 2 * (w[0] * d[0] + w[1] * d[1])
    c = w[0] * w[0] + w[1] * w[1] - R2
    if K.sign(a) == 0:
        return [K.zero] if K.sign(c) == 0 else []
    disc = b * b - 4 * a * c
    if K.sign(disc) < 0:
        return []
    r = K.sqrt(disc)
    ts = [(-b - r) / (2 * a)] + ([(-b + r) / (2 * a)] if K.sign(disc) > 0 else [])
    return [t for t in ts if K.sign(t) >= 0 and K.cmp(t, K.one) <= 0]


def _on_arc(p, s, e, c, ccw) -> bool:
    """p on the circle of the arc s→e around c (ccw or cw): angular test with exact signs."""
    if not ccw:
        s, e = e, s

    def half(u, w):
        cr = (u[0]) * (w[1]) - (u[1]) * (w[0])
        dt = u[0] * w[0] + u[1] * w[1]
        return 0 if (K.sign(cr) > 0 or (K.sign(cr) == 0 and K.sign(dt) > 0)) else 1

    u = (s[0] - c[0], s[1] - c[1])
    vp, ve = (p[0] - c[0], p[1] - c[1]), (e[0] - c[0], e[1] - c[1])
    if K.sign(_d2(s, e)) == 0:
        return True  # full circle
    hp, he = half(u, vp), half(u, ve)
    if K.sign(_d2(p, s)) == 0:
        return True
    if hp != he:
        return hp < he
    return K.sign(vp[0] * ve[1] - vp[1] * ve[0]) >= 0


def _arc_points_at(s, e, c, ccw, tau, R2):
    """Points of the arc at squared distance R2 from τ (circle–circle intersection, exact)."""
    rho2 = _d2(s, c)
    dd = _d2(c, tau)
    if K.sign(dd) == 0:
        return [s] if K.cmp(rho2, R2) == 0 else []  # concentric: all or nothing; report one
    a = (rho2 - R2 + dd) / (2 * K.sqrt(dd))
    h2 = rho2 - a * a
    if K.sign(h2) < 0:
        return []
    dist = K.sqrt(dd)
    ux, uy = (tau[0] - c[0]) / dist, (tau[1] - c[1]) / dist
    m = (c[0] + a * ux, c[1] + a * uy)
    h = K.sqrt(h2)
    pts = [(m[0] - h * uy, m[1] + h * ux)] + ([(m[0] + h * uy, m[1] - h * ux)] if K.sign(h2) > 0 else [])
    return [p for p in pts if _on_arc(p, s, e, c, ccw)]


def lemma3_check(path, tau, r):
    """(ok, n_points, detail): γ has exactly one point at distance 2r from τ and its last piece is that segment."""
    R2 = 4 * r * r
    pieces = _path_pieces(path)
    pts = []
    for kind, s, e, c, ccw in pieces:
        cand = ([(s[0] + t * (e[0] - s[0]), s[1] + t * (e[1] - s[1])) for t in _line_points_at(s, e, tau, R2)]
                if kind == "line" else _arc_points_at(s, e, c, ccw, tau, R2))
        for p in cand:
            if not any(K.sign(_d2(p, q)) == 0 for q in pts):
                pts.append(p)
    ok = len(pts) == 1
    detail = f"{len(pts)} point(s) of γ_j at distance 2r from τ"
    if ok:
        kind, s, e, _, _ = pieces[-1]
        p = pts[0]
        on_last = kind == "line" and point_on_segment(K, p, s, e)
        at_end = K.sign(_d2(e, tau)) == 0
        if not (on_last and at_end):
            ok = False
            detail += "; the path from it to τ is not one straight segment"
    return ok, len(pts), detail


def check_trace(trace: dict, instance: dict) -> dict:
    r = K.num(str(trace.get("radius", instance.get("radius", 1))))
    two_r2 = 4 * r * r
    last_exit = trace.get("algorithm") == "last-exit"
    sep2 = K.num(LAST_EXIT_SEPARATION_SQ if last_exit else RELAXED_SEPARATION_SQ) * r * r
    sep_text = "2sqrt(2)r" if last_exit else "2sqrt(3)r"
    clear2 = K.num(CLEARANCE_SQ) * r * r
    # a filled goal as an obstacle: a disc of radius r with clearance √5 r (2√3 ≥ √5 + 1), or for last-exit a disc
    # of radius 2r around the centre, at least 2√2 r away (Lemma 1 with clearance 2√2, reach 2, radius 2)
    filled_hyp2 = sep2 if last_exit else (K.sqrt(clear2) + r) * (K.sqrt(clear2) + r)
    from amapf_verify.model.instance import obstacle_pieces

    # simple polygons whose union is the obstacle region (a polygon with holes is held as several pieces)
    obstacles = [[_pt(p) for p in poly] for poly in obstacle_pieces(instance.get("obstacles", []))]
    obstacles_f = [[_f(p) for p in poly] for poly in obstacles]
    boxes = PolygonBoxes(obstacles)
    goals = [_pt(g) for g in instance["goals"]]
    starts = [_pt(s) for s in instance["starts"]]
    viol, counts = [], {"lemma1": 0, "lemma2": 0, "lemma3": 0, "lemma4": 0, "lemma5": 0}
    false_lemma = []
    for it in trace.get("iterations", []):
        idx, br = it.get("index"), it.get("branch")
        raw_standing = it.get("standing", [])
        standing = [_pt(p) for p in raw_standing]
        tag = f"iteration {idx} (branch {br}, move agent {it.get('move', {}).get('agent')})"
        if (br == "6a" or last_exit) and it.get("lemma2"):
            A, B = _pt(it["lemma2"]["A"]), _pt(it["lemma2"]["B"])
            fA, fB = _f(A), _f(B)
            two_r2_f, sep2_f = K.to_float(two_r2), K.to_float(sep2)
            for C, raw_C in zip(standing, raw_standing):
                counts["lemma2"] += 1
                fC = _f(C)
                if clearly_far(fC, fA, fB, max(two_r2_f, sep2_f), max(abs(v) for v in fA + fB + fC) ** 2):
                    continue  # farther than 2r and sep from the whole segment: hypotheses and conclusion hold
                hyp = [("|AB| = 2r", K.cmp(_d2(A, B), two_r2) == 0), ("|AC| >= 2r", K.cmp(_d2(A, C), two_r2) >= 0),
                       (f"|BC| >= {sep_text}", K.cmp(_d2(B, C), sep2) >= 0)]
                concl = K.cmp(sq_dist_point_segment(K, C, A, B), two_r2) >= 0
                bad = [h for h, ok in hyp if not ok]
                if bad:
                    viol.append(f"{tag}: lemma2 hypothesis {', '.join(bad)} fails for A={_shown(it['lemma2']['A'])}"
                                f" B={_shown(it['lemma2']['B'])} C={_shown(raw_C)}")
                if not concl:
                    (false_lemma if not bad else viol).append(f"{tag}: lemma2 conclusion fails for C={_shown(raw_C)}")
        if br == "6b":
            j = it.get("standalone_agent")
            tau = goals[it["standalone_goal"]]
            gp = next((a["path"] for a in it.get("assignment", []) if a["agent"] == j), None)
            if gp is not None:
                counts["lemma3"] += 1
                ok, n, detail = lemma3_check(trace["paths"][gp], tau, r)
                if not ok:
                    viol.append(f"{tag}: lemma3 fails: {detail}")
            if it.get("lemma5"):
                _check_lemma5(it, tag, goals, obstacles, boxes, r, two_r2, sep2, sep_text, counts, viol,
                              false_lemma)
            if it.get("lemma4"):
                A, B, C = (_pt(it["lemma4"][k]) for k in ("A", "B", "C"))
                for D, raw_D in zip(standing, raw_standing):
                    counts["lemma4"] += 1
                    hyp = [("|AB| = 2r", K.cmp(_d2(A, B), two_r2) == 0), ("|BC| <= 2r", K.cmp(_d2(B, C), two_r2) <= 0),
                           ("|AC| >= 2sqrt(3)r", K.cmp(_d2(A, C), sep2) >= 0),
                           ("|CD| >= 2sqrt(3)r", K.cmp(_d2(C, D), sep2) >= 0),
                           ("|AD| >= 2sqrt(3)r", K.cmp(_d2(A, D), sep2) >= 0)]
                    bad = [h for h, ok in hyp if not ok]
                    concl = (K.cmp(sq_dist_point_segment(K, D, B, C), two_r2) >= 0
                             and K.cmp(sq_dist_point_segment(K, D, A, B), two_r2) >= 0)
                    if bad:
                        viol.append(f"{tag}: lemma4 hypothesis {', '.join(bad)} fails for D={_shown(raw_D)}")
                    if not concl:
                        (false_lemma if not bad else viol).append(f"{tag}: lemma4 conclusion fails for D="
                                                                  f"{_shown(raw_D)}")
        if br in ("6a", "6b") and it.get("junction") is not None and it.get("blocker") is not None:
            v, x = starts[it["blocker"]], _pt(it["junction"])
            counts["lemma1"] += 1
            fv, fx = _f(v), _f(x)
            bound_f = max(K.to_float(filled_hyp2), K.to_float(two_r2))
            # a filled goal farther than both bounds from the whole segment satisfies hypothesis and conclusion
            filled = [g for g in (goals[g] for g in it.get("filled_goals", []))
                      if not clearly_far(_f(g), fv, fx, bound_f, max(abs(c) for c in fv + fx + _f(g)) ** 2)]
            # a polygon whose box is farther than max(√5 r, r) from the segment's satisfies the hypothesis
            # (v is on the segment) and the conclusion; the others are filtered by polygon_clearly_clear
            far_sq = clear2 if K.cmp(clear2, r * r) >= 0 else r * r
            near = [obstacles[k] for k in boxes.near(v, x, far_sq)
                    if not polygon_clearly_clear(v, fv, fx, obstacles[k], obstacles_f[k], K.to_float(clear2),
                                                 K.to_float(r * r))]
            hyp_ok = all(K.cmp(sq_dist_point_polygon(K, v, poly), clear2) >= 0 for poly in near) and all(
                K.cmp(_d2(v, g), filled_hyp2) >= 0 for g in filled)
            if K.cmp(_d2(v, x), two_r2) > 0:
                viol.append(f"{tag}: lemma1 hypothesis |v - x| <= 2r fails")
            if not hyp_ok:
                viol.append(f"{tag}: lemma1 hypothesis clearance >= sqrt(5) r fails at v={_shown(instance['starts'][it['blocker']])}")
            concl = all(segment_clear_of_polygon(v, x, poly, r * r) for poly in near) and all(
                K.cmp(sq_dist_point_segment(K, g, v, x), two_r2) >= 0 for g in filled)
            if not concl:
                (false_lemma if hyp_ok else viol).append(f"{tag}: lemma1 conclusion fails: segment [s_i, junction] "
                                                         f"within r of an obstacle")
    return {"checked": counts, "violations": viol, "lemma_failures": false_lemma}


def _check_lemma5(it, tag, goals, obstacles, boxes, r, two_r2, sep2, sep_text, counts, viol, false_lemma) -> None:
    """Lemma 5 at a last-exit "6b" move, and Lemma 1 for its cost detour [E, s_i] (the next F's path of agent j)."""
    A, E, P, C = (_pt(it["lemma5"][k]) for k in ("A", "E", "P", "C"))
    counts["lemma5"] += 1
    hyp = [("|AE| = 2r", K.cmp(_d2(A, E), two_r2) == 0), ("P on [A,E]", point_on_segment(K, P, A, E)),
           ("|CP| <= 2r", K.cmp(_d2(C, P), two_r2) <= 0), (f"|AC| >= {sep_text}", K.cmp(_d2(A, C), sep2) >= 0)]
    bad = [h for h, ok in hyp if not ok]
    where = " ".join(f"{k}={_shown(it['lemma5'][k])}" for k in ("A", "E", "C"))
    if bad:
        viol.append(f"{tag}: lemma5 hypothesis {', '.join(bad)} fails for {where}")
    if K.cmp(_d2(E, C), two_r2) > 0:
        (false_lemma if not bad else viol).append(f"{tag}: lemma5 conclusion |EC| <= 2r fails for {where}")
    # the detour [E, s_i] in the next F: Lemma 1 against the polygons (|s_i − o| ≥ √5 r) and the filled goals
    # with τ (|s_i − g| ≥ sep, |E − g| ≥ 2r); its conclusion is what the cost bound uses
    counts["lemma1"] += 1
    filled = [goals[g] for g in it.get("filled_goals", [])] + [A]
    # a goal clearly farther than 2r from the whole detour (clearly_far) is farther than 2r from E too: that
    # hypothesis and the conclusion hold for it; the others are decided exactly
    fE, fC, two_r2_f = _f(E), _f(C), K.to_float(two_r2)
    far = [clearly_far(fg, fE, fC, two_r2_f, max(abs(c) for c in fE + fC + fg) ** 2) for fg in map(_f, filled)]
    hyp_ok = not bad and all(K.cmp(_d2(C, g), sep2) >= 0 and (clear or K.cmp(_d2(E, g), two_r2) >= 0)
                             for g, clear in zip(filled, far))
    # polygons whose boxes are farther than r from the segment's are clear of it (PolygonBoxes.near)
    concl = all(segment_clear_of_polygon(E, C, obstacles[k], r * r) for k in boxes.near(E, C, r * r)) and all(
        clear or K.cmp(sq_dist_point_segment(K, g, E, C), two_r2) >= 0 for g, clear in zip(filled, far))
    if not concl:
        (false_lemma if hyp_ok else viol).append(f"{tag}: lemma1 conclusion fails for the detour [E, s_i] ({where})")


def merge(reports):
    out = {"checked": {"lemma1": 0, "lemma2": 0, "lemma3": 0, "lemma4": 0, "lemma5": 0}, "violations": [],
           "lemma_failures": []}
    for r in reports:
        for k, v in r["checked"].items():
            out["checked"][k] = out["checked"].get(k, 0) + v
        out["violations"] += r["violations"]
        out["lemma_failures"] += r["lemma_failures"]
    return out


def as_result(rep) -> dict:
    """A ``prove``-style result for lemma 3 (refuted only if the lemma's statement itself failed on a trace)."""
    c = rep["checked"]
    failed3 = [v for v in rep["violations"] if "lemma3" in v]
    status = "refuted" if rep["lemma_failures"] or failed3 else "certified"
    return {"lemma": "lemma3", "status": status,
            "method": "per-run exact checks (" + ", ".join(f"{k}: {n}" for k, n in sorted(c.items())) + ")",
            "seconds": 0.0, "counterexample": None, "violations": rep["lemma_failures"] + rep["violations"]}


def check_files(trace_path, instance_path) -> dict:
    """Check a trace file against its instance file; both are read exactly (JSON numbers as written)."""
    from amapf_verify.errors import MalformedInput
    from amapf_verify.jsonio import load_exact

    trace = load_exact(trace_path, "trace file")
    inst = load_exact(instance_path, "instance file")
    if not isinstance(trace, dict) or trace.get("format") != "amapf-verify-trace/1":
        raise MalformedInput("not an amapf-verify-trace/1 file", where=str(trace_path))
    if not isinstance(inst, dict) or "goals" not in inst or "starts" not in inst:
        raise MalformedInput("not an instance (needs starts and goals)", where=str(instance_path))
    return check_trace(trace, inst)
