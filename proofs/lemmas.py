"""The paper's lemmas as data: named parameters, and after a stated symmetry reduction, a finite list of *cases*.

A lemma "hypotheses ⇒ conclusion" is refuted by a point where the hypotheses hold and the conclusion fails.  We
write the set of such points as a finite union of **cases**; each case is a conjunction of polynomial constraints
``g ≥ 0`` / ``h > 0`` over a few real variables, inside an outer **box**.  The lemma holds iff every case is empty.

Every negated conclusion here is ``dist(P, [X, Y]) < d``.  With t the projection parameter of P on the line XY it is
the union of three polynomial cases: nearest point X (``(P−X)·(Y−X) ≤ 0`` and ``|PX|² < d²``), nearest point Y, and
nearest point interior (``0 ≤ (P−X)·(Y−X) ≤ |XY|²`` and ``cross(Y−X, P−X)² < d²|XY|²``).  Endpoint cases whose
distance bound contradicts a hypothesis outright are still listed (they close at once).

A case is **exact** when each of its points lifts to a counterexample of the original statement (its ``lift``
gives the exact points); a case obtained by *dropping* hypotheses (a weakening, used to eliminate variables) is not
exact: its emptiness still proves its part, but a point in it is no refutation.

``certificates`` of a case are multiplier vectors λ ≥ 0 (over its constraints, λ>0 on a strict one): on any point
of the case Φ = Σ λᵢ gᵢ > 0, so a box where Φ ≤ 0 is empty.  They encode the *exact local argument at the tight
points* that plain bisection cannot close (see each lemma), and are checked again on every box — never trusted.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import sympy as sp

from amapf_verify.geometry.distances import sq_dist_point_segment
from amapf_verify.model.constants import CLEARANCE, RELAXED_SEPARATION
from amapf_verify.numbers.parse import NumberSyntaxError, parse_expression

Expr = sp.Expr


def parse_value(text: str) -> sp.Expr:
    """Exact value text (``2.9``, ``7/2``, ``2*sqrt(3)``) as a sympy number, through the project's number grammar."""
    return parse_expression(str(text), lambda q: sp.Rational(int(q.numerator), int(q.denominator)), sp.sqrt)


def value_text(v: sp.Expr) -> str:
    """Exact text of a sympy number in the number grammar."""
    s = str(v)
    if "**" in s or "I" in s:
        raise ValueError(f"value {s} is outside the number grammar")
    return s


@dataclass(frozen=True)
class Param:
    name: str
    default: str  # exact text, the paper's value
    doc: str


@dataclass
class Constraint:
    expr: Expr  # polynomial in the case's variables
    strict: bool  # True: expr > 0, False: expr >= 0
    label: str

    def text(self) -> str:
        return f"{sp.sstr(self.expr)} {'>' if self.strict else '>='} 0"


@dataclass
class Case:
    name: str
    variables: tuple[str, ...]
    box: dict[str, tuple[sp.Rational, sp.Rational]]  # outer box, derived from the constraints (see note)
    constraints: list[Constraint]
    note: str
    exact: bool = True  # False: a weakening (hypotheses dropped); a point in it is no counterexample
    lift: Callable[[dict], dict] | None = None  # exact model -> original points {"A": (x, y), ...}
    certificates: list[dict[int, Expr]] = field(default_factory=list)  # multipliers by constraint index

    @property
    def symbols(self):
        return tuple(sp.Symbol(v, real=True) for v in self.variables)


@dataclass
class Lemma:
    name: str
    title: str
    statement: str
    params: tuple[Param, ...]
    reduction: str
    build: Callable[[dict], list[Case]]
    points: tuple[str, ...]
    check_counterexample: Callable  # (params, points) -> (bool, reason), exact
    seeds: Callable[[dict], list[dict]]  # float seed configurations for the numeric counterexample search
    sharp_param: str = "sep"
    universal: bool = True

    def defaults(self) -> dict[str, Expr]:
        return {p.name: parse_value(p.default) for p in self.params}


def _S(name):
    return sp.Symbol(name, real=True)


def _ub(v) -> sp.Rational:
    """A rational upper bound of a nonnegative algebraic number (outer boxes need rational corners)."""
    from .rational_interval import enclose

    v = sp.simplify(sp.sympify(v))
    if v.is_Rational:
        return v
    hi = enclose(v)[1]  # rigorous arb enclosure
    return sp.Rational(int(hi.numerator), int(hi.denominator))


def _lb(v) -> sp.Rational:
    from .rational_interval import enclose

    v = sp.simplify(sp.sympify(v))
    if v.is_Rational:
        return v
    lo = enclose(v)[0]
    return sp.Rational(int(lo.numerator), int(lo.denominator))


def _dot(p, q):
    return p[0] * q[0] + p[1] * q[1]


def _sub(p, q):
    return (p[0] - q[0], p[1] - q[1])


def _sq(p):
    return p[0] ** 2 + p[1] ** 2


# ----------------------------------------------------------------------------------------------------------------
# exact checks of the original statements (exact kernel: filtered exact real algebraic numbers)
# ----------------------------------------------------------------------------------------------------------------
def _kernel():
    from amapf_verify.numbers import get_kernel

    return get_kernel("exact")



def _kpts(K, points, names):
    out = {}
    for n in names:
        x, y = points[n]
        out[n] = (K.num(str(x)), K.num(str(y)))
    return out


def _kpar(K, params):
    return {k: K.num(value_text(v)) for k, v in params.items()}


def _d2(P, Q):
    return (P[0] - Q[0]) * (P[0] - Q[0]) + (P[1] - Q[1]) * (P[1] - Q[1])


# ================================================================================================================
# Lemma 1 (clearance; from Solovey et al.)
# ================================================================================================================
LEMMA1_REDUCTION = """\
Translate so the obstacle point o = (0,0).  f(t) = |v + t(x−v)|² is a convex quadratic; f(0) = |v|² ≥ clearance²
≥ radius² and f(1) = |x|² ≥ radius² by hypothesis, so a counterexample needs the foot P of o on the line vx to lie
on the segment with |P| < radius.  Rotate/reflect so the line is horizontal with P = (0, p), p ≥ 0, v = (u, p),
x = (−w, p), u, w ≥ 0.  Then |v|² = p² + u², |x|² = p² + w², |v − x| = u + w (the case 'interior' below), and every
point of that case lifts back to a counterexample.  Box: u, w ≤ u + w ≤ reach, p < radius.
Tight point (paper values): p = 1, u = 2, w = 0 — x is the tangent point from v, the conclusion's distance is 1
exactly at the segment's end.  Local argument (certificate λ = 1 on 'r²−p²>0' and on 'p²+u²−c²≥0'): their sum
u² + r² − c² ≤ reach² + r² − c² ≤ 0 on the box, i.e. the tangent length √(c²−r²) ≥ reach."""


def _lemma1_build(P):
    c, R, r = P["clearance"], P["reach"], P["radius"]
    p, u, w = _S("p"), _S("u"), _S("w")
    cons = [
        Constraint(r**2 - p**2, True, "|P| < radius (P on [v,x])"),
        Constraint(p**2 + u**2 - c**2, False, "|v| >= clearance"),
        Constraint(p**2 + w**2 - r**2, False, "|x - o| >= radius"),
        Constraint(R**2 - (u + w) ** 2, False, "|v - x| <= reach"),
        Constraint(p, False, "p >= 0"),
        Constraint(u, False, "u >= 0"),
        Constraint(w, False, "w >= 0"),
    ]
    box = {"p": (sp.Integer(0), _ub(r)), "u": (sp.Integer(0), _ub(R)), "w": (sp.Integer(0), _ub(R))}

    def lift(m):
        return {"o": (0, 0), "v": (m["u"], m["p"]), "x": (-m["w"], m["p"])}

    cases = [
        Case("interior", ("p", "u", "w"), box, cons, "foot of o on the segment, |P| < radius", True, lift,
             [{0: sp.Integer(1), 1: sp.Integer(1)}]),
    ]
    if sp.simplify(c - r).is_negative:  # clearance < radius: the endpoint v itself may be too close
        a = _S("a")
        cons_v = [Constraint(r**2 - a**2, True, "|v| < radius"), Constraint(a**2 - c**2, False, "|v| >= clearance"),
                  Constraint(a, False, "a >= 0")]
        cases.append(Case("end v", ("a",), {"a": (sp.Integer(0), _ub(r))}, cons_v, "nearest point v", True,
                          lambda m: {"o": (0, 0), "v": (m["a"], 0), "x": (m["a"], 0)}))
    return cases


def _lemma1_check(params, points):
    K = _kernel()
    q = _kpar(K, params)
    pt = _kpts(K, points, ("o", "v", "x"))
    o, v, x = pt["o"], pt["v"], pt["x"]
    if K.cmp(_d2(v, o), q["clearance"] * q["clearance"]) < 0:
        return False, "hypothesis |v-o| >= clearance fails"
    if K.cmp(_d2(x, o), q["radius"] * q["radius"]) < 0:
        return False, "hypothesis |x-o| >= radius fails"
    if K.cmp(_d2(v, x), q["reach"] * q["reach"]) > 0:
        return False, "hypothesis |v-x| <= reach fails"
    if K.cmp(sq_dist_point_segment(K, o, v, x), q["radius"] * q["radius"]) >= 0:
        return False, "conclusion holds: dist(o, [v,x]) >= radius"
    return True, "hypotheses hold and dist(o, [v,x]) < radius"


def _lemma1_seeds(P):
    c, R, r = (float(P[k]) for k in ("clearance", "reach", "radius"))
    import math

    u0 = math.sqrt(max(c * c - r * r, 0.0))
    return [{"o": (0, 0), "v": (u0, 0.999 * r), "x": (-(R - u0) * 0.9, 0.999 * r)},
            {"o": (0, 0), "v": (c, 0.0), "x": (c - R, 0.0)}]


LEMMA1 = Lemma(
    "lemma1", "obstacle clearance",
    "|v-o| >= clearance, |x-o| >= radius, |v-x| <= reach  =>  dist(o, [v,x]) >= radius",
    (Param("clearance", CLEARANCE, "lower bound on |v - o|"), Param("reach", "2", "upper bound on |v - x|"),
     Param("radius", "1", "agent radius")),
    LEMMA1_REDUCTION, _lemma1_build, ("o", "v", "x"), _lemma1_check, _lemma1_seeds, sharp_param="clearance",
)


# ================================================================================================================
# Lemma 2 (step 6(a), Theorem 3)
# ================================================================================================================
LEMMA2_REDUCTION = """\
A rigid motion (translation, rotation, reflection) preserves all distances, so WLOG A = (0,0), B = (ab, 0) and
C = (x, y) with y ≥ 0.  dist(C, [A,B]) < d splits into three cases by the projection x of C: 'end A' (x ≤ 0,
|AC| < d), 'interior' (0 ≤ x ≤ ab, y < d) and 'end B' (x ≥ ab, |BC| < d).  Boxes: x within d of the projection
range, 0 ≤ y ≤ d.  Each case is exact (its points are counterexamples).
Tight point at the sharp value sep² = ab² + d²: C = (0, d) (|BC| = sep, |AC| = d, distance d).  Local argument
(λ = 1 on 'd² − y² > 0' and on '|BC|² − sep² ≥ 0'): their sum (x − ab)² + d² − sep² ≤ ab² + d² − sep² on 0 ≤ x ≤ ab."""


def _lemma2_build(P):
    ab, ac, sep, d = P["ab"], P["ac"], P["sep"], P["dist"]
    x, y = _S("x"), _S("y")
    hyp = [
        Constraint(x**2 + y**2 - ac**2, False, "|AC| >= ac"),
        Constraint((x - ab) ** 2 + y**2 - sep**2, False, "|BC| >= sep"),
        Constraint(y, False, "y >= 0 (reflection)"),
    ]
    D = _ub(d)

    def lift(m):
        return {"A": (0, 0), "B": (ab, 0), "C": (m["x"], m["y"])}

    return [
        Case("end A", ("x", "y"), {"x": (-D, sp.Integer(0)), "y": (sp.Integer(0), D)},
             hyp + [Constraint(-x, False, "x <= 0"), Constraint(d**2 - x**2 - y**2, True, "|AC| < dist")],
             "nearest point A", True, lift, [{4: sp.Integer(1), 0: sp.Integer(1)}]),
        Case("interior", ("x", "y"), {"x": (sp.Integer(0), _ub(ab)), "y": (sp.Integer(0), D)},
             hyp + [Constraint(x, False, "x >= 0"), Constraint(ab - x, False, "x <= ab"),
                    Constraint(d**2 - y**2, True, "|y| < dist")],
             "foot of C inside [A,B]", True, lift, [{5: sp.Integer(1), 1: sp.Integer(1)}]),
        Case("end B", ("x", "y"), {"x": (_lb(ab), _ub(ab + d)), "y": (sp.Integer(0), D)},
             hyp + [Constraint(x - ab, False, "x >= ab"), Constraint(d**2 - (x - ab) ** 2 - y**2, True, "|BC| < dist")],
             "nearest point B", True, lift, [{4: sp.Integer(1), 1: sp.Integer(1)}]),
    ]


def _lemma2_check(params, points):
    K = _kernel()
    q = _kpar(K, params)
    pt = _kpts(K, points, ("A", "B", "C"))
    A, B, C = pt["A"], pt["B"], pt["C"]
    if K.cmp(_d2(A, B), q["ab"] * q["ab"]) != 0:
        return False, "hypothesis |AB| = ab fails"
    if K.cmp(_d2(A, C), q["ac"] * q["ac"]) < 0:
        return False, "hypothesis |AC| >= ac fails"
    if K.cmp(_d2(B, C), q["sep"] * q["sep"]) < 0:
        return False, "hypothesis |BC| >= sep fails"
    if K.cmp(sq_dist_point_segment(K, C, A, B), q["dist"] * q["dist"]) >= 0:
        return False, "conclusion holds"
    return True, "hypotheses hold and dist(C, [A,B]) < dist"


def _lemma2_seeds(P):
    ab, d = float(P["ab"]), float(P["dist"])
    return [{"A": (0, 0), "B": (ab, 0), "C": (0.001, d * 0.9999)}, {"A": (0, 0), "B": (ab, 0), "C": (ab / 2, d * 0.99)},
            {"A": (0, 0), "B": (ab, 0), "C": (ab + 0.5 * d, 0.5 * d)}]


LEMMA2 = Lemma(
    "lemma2", "step 6(a) triangle",
    "|AB| = ab, |AC| >= ac, |BC| >= sep  =>  dist(C, [A,B]) >= dist",
    (Param("sep", RELAXED_SEPARATION, "lower bound on |BC|"), Param("ab", "2", "|AB|"), Param("ac", "2", "lower bound on |AC|"),
     Param("dist", "2", "conclusion's distance")),
    LEMMA2_REDUCTION, _lemma2_build, ("A", "B", "C"), _lemma2_check, _lemma2_seeds,
)


# ================================================================================================================
# Lemma 4 (step 6(b), Theorem 4)
# ================================================================================================================
LEMMA4_REDUCTION = """\
WLOG (rigid motion) A = (0,0), B = (ab,0), C = (cx,cy), D = (dx,dy).  A counterexample has dist(D,[B,C]) < d or
dist(D,[A,B]) < d; split on |BD| < d:
 'BD < d': all hypotheses and |BD| < d (exact: D is within d of B, hence of both segments).  Tight point (paper
   values): C, D = (3, ±√3), the cap corners.  Local/global argument: with λ = (1; 1; 1/3, 1/3, 1/3) on
   (|BD|<2; |BC|≤2; |AC|,|AD|,|CD| ≥ sep) the certificate is Φ = 12 − sep² − ⅓|C + D − (6,0)|², a concave quadratic
   whose maximum 12 − sep² ≤ 0 (sympy computes it exactly): the disc-packing fact that three points pairwise ≥ 2√3
   apart do not fit in a closed disc of radius 2 with one strictly inside.
 'BC, |BD| ≥ d': rigid motion B = (0,0), C = (L,0), 0 ≤ L ≤ bc, D = (x,y), y ≥ 0, hypotheses on A dropped (a
   weakening): the foot of D inside [B,C] ('BC interior'), or nearest point C ('BC end C'; nearest point B is
   excluded by |BD| ≥ d).  Interior: |CD|² = (x−L)² + y² < L² + d² ≤ bc² + d² (slack at the paper's values 12 > 8).
 'AB, |BD| ≥ d': the A,B,D triangle in the lemma-2 frame (C dropped, weakening): interior foot or nearest point A.
The two weakened families are exactly Lemma 2 for triangle (B, C, D) with |BC| ≤ bc and for (B, A, D)."""


def _lemma4_build(P):
    ab, bc, sep, d = P["ab"], P["bc"], P["sep"], P["dist"]
    cx, cy, dx, dy = _S("cx"), _S("cy"), _S("dx"), _S("dy")
    A, B, C, D = (0, 0), (ab, 0), (cx, cy), (dx, dy)
    hyp = [
        Constraint(bc**2 - _sq(_sub(C, B)), False, "|BC| <= bc"),
        Constraint(_sq(C) - sep**2, False, "|AC| >= sep"),
        Constraint(_sq(D) - sep**2, False, "|AD| >= sep"),
        Constraint(_sq(_sub(C, D)) - sep**2, False, "|CD| >= sep"),
    ]
    BC_, Dd = _ub(bc), _ub(d)
    box1 = {"cx": (_lb(ab - bc), _ub(ab + bc)), "cy": (-BC_, BC_), "dx": (_lb(ab - d), _ub(ab + d)), "dy": (-Dd, Dd)}

    def lift1(m):
        return {"A": (0, 0), "B": (ab, 0), "C": (m["cx"], m["cy"]), "D": (m["dx"], m["dy"])}

    cases = [Case("BD < d", ("cx", "cy", "dx", "dy"), box1,
                  [Constraint(d**2 - _sq(_sub(D, B)), True, "|BD| < dist")] + hyp,
                  "D closer than dist to B (both segments end at B)", True, lift1,
                  [{0: sp.Integer(1), 1: sp.Integer(1), 2: sp.Rational(1, 3), 3: sp.Rational(1, 3), 4: sp.Rational(1, 3)}])]
    L, x, y = _S("L"), _S("x"), _S("y")
    weak = [Constraint(L, False, "L >= 0"), Constraint(bc - L, False, "|BC| = L <= bc"), Constraint(y, False, "y >= 0"),
            Constraint(x**2 + y**2 - d**2, False, "|BD| >= dist"),
            Constraint((x - L) ** 2 + y**2 - sep**2, False, "|CD| >= sep")]
    cases.append(Case("BC interior", ("L", "x", "y"), {"L": (sp.Integer(0), BC_), "x": (sp.Integer(0), BC_),
                                                         "y": (sp.Integer(0), Dd)},
                      weak + [Constraint(x, False, "x >= 0"), Constraint(L - x, False, "x <= L"),
                              Constraint(d**2 - y**2, True, "y < dist")],
                      "foot of D inside [B,C] (frame B=(0,0), C=(L,0))", False, None,
                      [{7: sp.Integer(1), 4: sp.Integer(1)}]))
    cases.append(Case("BC end C", ("L", "x", "y"), {"L": (sp.Integer(0), BC_), "x": (sp.Integer(0), _ub(bc + d)),
                                                      "y": (sp.Integer(0), Dd)},
                      weak + [Constraint(x - L, False, "x >= L"), Constraint(d**2 - (x - L) ** 2 - y**2, True, "|CD| < dist")],
                      "nearest point C", False, None, [{6: sp.Integer(1), 4: sp.Integer(1)}]))
    X, Y = _S("x"), _S("y")
    weakab = [Constraint(X**2 + Y**2 - sep**2, False, "|AD| >= sep"),
              Constraint((X - ab) ** 2 + Y**2 - d**2, False, "|BD| >= dist"), Constraint(Y, False, "y >= 0")]
    cases.append(Case("AB interior", ("x", "y"), {"x": (sp.Integer(0), _ub(ab)), "y": (sp.Integer(0), Dd)},
                      weakab + [Constraint(X, False, "x >= 0"), Constraint(ab - X, False, "x <= ab"),
                                Constraint(d**2 - Y**2, True, "y < dist")],
                      "foot of D inside [A,B]", False, None, [{5: sp.Integer(1), 0: sp.Integer(1)}]))
    cases.append(Case("AB end A", ("x", "y"), {"x": (-Dd, sp.Integer(0)), "y": (sp.Integer(0), Dd)},
                      weakab + [Constraint(-X, False, "x <= 0"), Constraint(d**2 - X**2 - Y**2, True, "|AD| < dist")],
                      "nearest point A", False, None, [{4: sp.Integer(1), 0: sp.Integer(1)}]))
    return cases


def _lemma4_check(params, points):
    K = _kernel()
    q = _kpar(K, params)
    pt = _kpts(K, points, ("A", "B", "C", "D"))
    A, B, C, D = pt["A"], pt["B"], pt["C"], pt["D"]
    s2 = q["sep"] * q["sep"]
    if K.cmp(_d2(A, B), q["ab"] * q["ab"]) != 0:
        return False, "hypothesis |AB| = ab fails"
    if K.cmp(_d2(B, C), q["bc"] * q["bc"]) > 0:
        return False, "hypothesis |BC| <= bc fails"
    for a, b, n in ((A, C, "AC"), (C, D, "CD"), (A, D, "AD")):
        if K.cmp(_d2(a, b), s2) < 0:
            return False, f"hypothesis |{n}| >= sep fails"
    d2 = q["dist"] * q["dist"]
    bad = [n for n, (X, Y) in (("BC", (B, C)), ("AB", (A, B))) if K.cmp(sq_dist_point_segment(K, D, X, Y), d2) < 0]
    if not bad:
        return False, "conclusion holds"
    return True, "hypotheses hold and dist(D, [" + "], [".join(bad) + "]) < dist"


def _lemma4_seeds(P):
    import math

    ab, bc, sep, d = (float(P[k]) for k in ("ab", "bc", "sep", "dist"))
    cx = (sep * sep + ab * ab - bc * bc) / (2 * ab)
    cy = math.sqrt(max(sep * sep - cx * cx, 0.0))
    return [{"A": (0, 0), "B": (ab, 0), "C": (cx, cy), "D": (cx + 0.01, -cy + 0.01)},
            {"A": (0, 0), "B": (ab, 0), "C": (cx, cy), "D": (sep, 0.0)},
            {"A": (0, 0), "B": (ab, 0), "C": (cx, cy), "D": (ab + 0.5, -d * 0.9)}]


LEMMA4 = Lemma(
    "lemma4", "step 6(b) polyline",
    "|AB| = ab, |BC| <= bc, |AC|, |CD|, |AD| >= sep  =>  dist(D,[B,C]) >= dist and dist(D,[A,B]) >= dist",
    (Param("sep", RELAXED_SEPARATION, "lower bound on |AC|, |CD|, |AD|"), Param("ab", "2", "|AB|"),
     Param("bc", "2", "upper bound on |BC|"), Param("dist", "2", "conclusion's distance")),
    LEMMA4_REDUCTION, _lemma4_build, ("A", "B", "C", "D"), _lemma4_check, _lemma4_seeds,
)


# ================================================================================================================
# Lemma 5 (the last-exit algorithm's step 6 when its junction lies inside B(τ, 2r): the cost detour, Theorem 6′)
# ================================================================================================================
LEMMA5_REDUCTION = """\
WLOG (rigid motion) A = (0,0), E = (d,0) (d = dist), P = (p,0) with 0 ≤ p ≤ d (P on [A,E]), C = (x,y).  A
counterexample has |CP| ≤ d, |AC| ≥ sep and |EC| > d; split on p:
 'P = A' (p = 0): |AC| = |CP| ≤ d < sep (the certificate |CP| ≤ d plus |AC| ≥ sep, with a small multiplier on the
   strict |EC| > d, is negative on the box).
 'P ≠ A' (p > 0): the case also lists products of its own constraints (implied, so the set is the same):
   p·(|EC|² − d²) > 0, p·(d² − |CP|²) ≥ 0, (d − p)·(d² − |CP|²) ≥ 0, (d − p)·(|AC|² − sep²) ≥ 0, (d − p)² ≥ 0.
   λ = 1 on the first four and d on the last gives, after cancellation (the products are expanded, so their
   monomials cancel exactly), Φ = (d − p)(2d² − sep²): ≤ 0 on p ≤ d iff sep² ≥ 2d².  By hand: |EC|² > d² and
   |CP|² ≤ d² give (d − p)(d + p − 2x) > 0, so p < d and 2px < p(d + p); |CP|² ≤ d² and |AC|² ≥ sep² give
   2px ≥ sep² − d² + p²; together sep² < d² + dp ≤ 2d².
So the lemma holds iff sep ≥ √2·d (2√2 for d = 2).  Tight point (sep = 2√2, d = 2): p = 2 (P = E), C = (2, ±2).
Each case is exact."""


def _lemma5_build(P):
    sep, d = P["sep"], P["dist"]
    p, x, y = _S("p"), _S("x"), _S("y")
    ec = sp.expand((x - d) ** 2 + y**2 - d**2)  # |EC|² − d² (> 0: the conclusion fails)
    cp = sp.expand(d**2 - (x - p) ** 2 - y**2)  # d² − |CP|² (≥ 0)
    ac = sp.expand(x**2 + y**2 - sep**2)  # |AC|² − sep² (≥ 0)
    D = _ub(d)
    box = {"p": (sp.Integer(0), D), "x": (-D, 2 * D), "y": (-D, D)}

    def lift(m):
        return {"A": (0, 0), "E": (d, 0), "P": (m["p"], 0), "C": (m["x"], m["y"])}

    base = [
        Constraint(ec, True, "|EC| > dist (conclusion fails)"),
        Constraint(cp, False, "|CP| <= dist"),
        Constraint(ac, False, "|AC| >= sep"),
        Constraint(p, False, "p >= 0 (P on [A,E])"),
        Constraint(d - p, False, "p <= dist (P on [A,E])"),
    ]
    at_a = [Constraint(ec.subs(p, 0), True, "|EC| > dist (conclusion fails)"),
            Constraint(cp.subs(p, 0), False, "|CP| <= dist (P = A)"), base[2]]
    cases = [Case("P = A", ("x", "y"), {"x": (-D, D), "y": (-D, D)}, at_a, "P = A: |AC| = |CP|", True,
                  lambda m: {"A": (0, 0), "E": (d, 0), "P": (0, 0), "C": (m["x"], m["y"])},
                  [{0: sp.Rational(1, 100), 1: sp.Integer(1), 2: sp.Integer(1)}])]
    prod = [
        Constraint(p, True, "p > 0 (P != A)"),
        Constraint(sp.expand(p * ec), True, "p·(|EC|² − dist²) > 0 (product of two strict constraints)"),
        Constraint(sp.expand(p * cp), False, "p·(dist² − |CP|²) >= 0 (product)"),
        Constraint(sp.expand((d - p) * cp), False, "(dist − p)·(dist² − |CP|²) >= 0 (product)"),
        Constraint(sp.expand((d - p) * ac), False, "(dist − p)·(|AC|² − sep²) >= 0 (product)"),
        Constraint(sp.expand((d - p) ** 2), False, "(dist − p)² >= 0 (square)"),
    ]
    cases.append(Case("P != A", ("p", "x", "y"), box, base + prod, "P inside (A, E]", True, lift,
                      [{6: sp.Integer(1), 7: sp.Integer(1), 8: sp.Integer(1), 9: sp.Integer(1), 10: d}]))
    return cases


def _lemma5_check(params, points):
    K = _kernel()
    q = _kpar(K, params)
    pt = _kpts(K, points, ("A", "E", "P", "C"))
    A, E, Pp, C = pt["A"], pt["E"], pt["P"], pt["C"]
    d2 = q["dist"] * q["dist"]
    if K.cmp(_d2(A, E), d2) != 0:
        return False, "hypothesis |AE| = dist fails"
    cross = (E[0] - A[0]) * (Pp[1] - A[1]) - (E[1] - A[1]) * (Pp[0] - A[0])
    if K.sign(cross) != 0 or K.sign(sq_dist_point_segment(K, Pp, A, E)) != 0:
        return False, "hypothesis P on [A,E] fails"
    if K.cmp(_d2(C, Pp), d2) > 0:
        return False, "hypothesis |CP| <= dist fails"
    if K.cmp(_d2(A, C), q["sep"] * q["sep"]) < 0:
        return False, "hypothesis |AC| >= sep fails"
    if K.cmp(_d2(E, C), d2) <= 0:
        return False, "conclusion holds"
    return True, "hypotheses hold and |EC| > dist"


def _lemma5_seeds(P):
    import math

    sep, d = float(P["sep"]), float(P["dist"])
    out = []
    for p in (0.999 * d, 0.99 * d, 0.95 * d, 0.9 * d):
        x = (sep * sep - d * d + p * p) / (2 * p)  # on both circles |CP| = d, |AC| = sep
        y = math.sqrt(max(d * d - (x - p) ** 2, 0.0))
        out.append({"A": (0, 0), "E": (d, 0), "P": (p, 0), "C": (x, y)})
    return out


LEMMA5 = Lemma(
    "lemma5", "last-exit junction inside B(τ, 2r): the detour from the entry point",
    "|AE| = dist, P on [A,E], |CP| <= dist, |AC| >= sep  =>  |EC| <= dist",
    (Param("sep", "2*sqrt(2)", "lower bound on |AC|"), Param("dist", "2", "|AE|, the bound on |CP|, the conclusion")),
    LEMMA5_REDUCTION, _lemma5_build, ("A", "E", "P", "C"), _lemma5_check, _lemma5_seeds,
)

LEMMAS: dict[str, Lemma] = {"lemma1": LEMMA1, "lemma2": LEMMA2, "lemma4": LEMMA4, "lemma5": LEMMA5}
UNIVERSAL = ("lemma1", "lemma2", "lemma4", "lemma5")


def resolve_params(lemma: Lemma, overrides: dict[str, str]) -> dict[str, Expr]:
    """The lemma's parameters with ``overrides`` (name -> exact text) applied; values must be positive reals."""
    from amapf_verify.errors import MalformedInput

    vals = lemma.defaults()
    names = {p.name for p in lemma.params}
    for k, text in overrides.items():
        if k not in names:
            raise MalformedInput(f"{lemma.name} has no parameter {k!r} (it has {', '.join(sorted(names))})", where="--set")
        vals[k] = parse_set_value(k, text)
    return vals


def parse_set_value(name: str, text: str) -> Expr:
    """One ``--set NAME=VALUE`` value: exact text of the number grammar, a positive real."""
    from amapf_verify.errors import MalformedInput

    try:
        v = parse_value(text)
    except NumberSyntaxError as exc:
        raise MalformedInput(str(exc), where="--set") from None
    if not (v.is_real and v.is_positive):
        raise MalformedInput(f"{name}={text}: must be a positive real", where="--set")
    return v
