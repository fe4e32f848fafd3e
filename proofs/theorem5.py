"""Theorem 5 (a min-sum assignment has a standalone goal) as a chain of certified geometric lemmas.

The argument (docs/proofs.md, "Theorem 5"), radius 1, separation σ between all starts and goals:

* **Combinatorial step.**  If no goal is standalone, every goal t_k is within 2 of the path of some other agent
  b(k) ≠ k.  The map k ↦ b(k) has no fixed point, so it has a cycle k₁ → k₂ → … → k_l → k₁ (l ≥ 2): the path of
  k_{i+1} comes within 2 of t_{k_i}.  If every such *blocking* implies g(s_b, t_k) < g(s_b, t_b) (the **key
  inequality**), reassigning s_{k_{i+1}} → t_{k_i} along the cycle is strictly cheaper: the assignment was not
  optimal.  So the theorem holds whenever the key inequality does.
* **Free space** (geodesics are segments): the key inequality is lemma ``t5_key`` — |st| ≥ σ, |tt′| ≥ σ,
  dist(t′, [s,t]) < 2 ⇒ |st′| < |st| — true iff σ ≥ 4/√3 = 4√3/3 (tight: s, t, t′ equilateral of side 4/√3, t′ at
  height exactly 2).  Below 4/√3 the theorem itself fails: the **hexagram** (goals an equilateral triangle of
  side σ, each start the outer apex of the equilateral triangle on one side) has two optimal assignments and in
  both every goal is within σ√3/2 < 2 of another path (:func:`hexagram`).
* **With obstacles** (clearance √5, and at later iterations the filled goal discs): the key inequality follows
  from lemma 1 (a segment from a goal to a point of F shorter than 2 lies in F), ``t5_tangent`` (the last straight
  piece of a geodesic to a goal is ≥ 2 long) and ``t5_entry`` (where a straight piece enters B(t′, 2) it is
  still > 2 from its end t) — the last two need σ ≥ 2√2 for the filled-goal discs and for ``t5_entry``.
"""

from __future__ import annotations

import time

import sympy as sp

from amapf_verify.geometry.distances import sq_dist_point_segment
from amapf_verify.model.constants import (CLEARANCE, LEMMA2_SHARP_SEPARATION, RELAXED_SEPARATION,
                                         THEOREM5_FREE_SEPARATION)

from .lemmas import (LEMMAS, Case, Constraint, Lemma, Param, _d2, _kernel, _kpar, _kpts, _S, _ub, parse_value,
                     value_text)

#: the sharp free-space separation, in units of r
SIGMA_FREE = parse_value(THEOREM5_FREE_SEPARATION)
#: the separation above which the obstacle chain is certified
SIGMA_OBSTACLES = parse_value(LEMMA2_SHARP_SEPARATION)

# ================================================================================================================
# t5_key — the free-space key inequality
# ================================================================================================================
KEY_REDUCTION = """\
Rigid motion: s = (0,0), t = (L,0), t′ = (x,y), y ≥ 0.  A counterexample has |st′|² ≥ |st|² (x² + y² ≥ L²) and
dist(t′, [s,t]) < d, split by the foot of t′: 'end s' (x ≤ 0, |st′| < d), 'end t' (x ≥ L, |tt′| < d), and the
interior (0 ≤ x ≤ L, y < d) split at x = L − σ/2: 'near s' (x ≤ L − σ/2, written (L − σ/2)² ≥ x² with x ≥ 0) and
'near t' (x ≥ L − σ/2, written σ²/4 ≥ (x − L)² with x ≤ L).  Each case is exact.  Implied constraint added:
L² ≥ σ² (from L ≥ σ > 0).  Boxes: y ≤ d; 'near s' gives L + x < 2d²/σ (y² ≥ L² − x² ≥ (σ/2)(L + x)); 'near t'
gives L − x > √(σ² − d²) hence L + x < d²/√(σ² − d²) (z3 re-checks every bound).
Certificates (λ = 1 on each listed constraint), constant after cancellation:
  near t:  (d² − y²) + (|tt′|² − σ²) + (σ²/4 − (x − L)²)                 = d² − 3σ²/4
  near s:  (d² − y²) + (x² + y² − L²) + ((L − σ/2)² − x²) + σ(L − σ)     = d² − 3σ²/4
  ends:    (d² − |t′ − end|²) + (…)                                        = d² − σ²
So the lemma holds iff 3σ²/4 ≥ d², i.e. σ ≥ 2d/√3 (= 4/√3 for d = 2): the height of an equilateral triangle of
side σ is σ√3/2.  Tight point: L = σ, t′ = (σ/2, σ√3/2)."""


def _key_build(P):
    sep, d = P["sep"], P["block"]
    L, x, y = _S("L"), _S("x"), _S("y")
    hyp = [
        Constraint(sp.expand(sep * L - sep**2), False, "|st| >= sep (times sep)"),
        Constraint(L**2 - sep**2, False, "|st|^2 >= sep^2 (implied)"),
        Constraint((x - L) ** 2 + y**2 - sep**2, False, "|tt'| >= sep"),
        Constraint(x**2 + y**2 - L**2, False, "|st'| >= |st| (conclusion fails)"),
        Constraint(y, False, "y >= 0 (reflection)"),
    ]
    w2 = sep**2 - d**2
    if bool(w2 > 0):
        lmax = _ub(sp.Max(sep, 2 * d**2 / sep, d**2 / (2 * sp.sqrt(w2)) + sep / 4, d))
    else:  # σ ≤ d: the lemma is false (t′ may sit next to t); any box serves the counterexample search
        lmax = _ub(4 * d + sep)
    D = _ub(d)

    def lift(m):
        return {"s": (0, 0), "t": (m["L"], 0), "tp": (m["x"], m["y"])}

    zero = sp.Integer(0)
    return [
        Case("end s", ("L", "x", "y"), {"L": (zero, lmax), "x": (-D, zero), "y": (zero, D)},
             hyp + [Constraint(-x, False, "x <= 0"), Constraint(d**2 - x**2 - y**2, True, "|st'| < block")],
             "nearest point s", True, lift, [{6: 1, 3: 1, 1: 1}]),
        Case("near s", ("L", "x", "y"), {"L": (zero, lmax), "x": (zero, lmax), "y": (zero, D)},
             hyp + [Constraint(x, False, "x >= 0"),
                    Constraint(sp.expand(L**2 - sep * L + sep**2 / 4) - x**2, False, "x <= L - sep/2"),
                    Constraint(d**2 - y**2, True, "y < block")],
             "foot of t' inside [s,t], x <= L - sep/2", True, lift, [{7: 1, 3: 1, 6: 1, 0: 1}]),
        Case("near t", ("L", "x", "y"), {"L": (zero, lmax), "x": (zero, lmax), "y": (zero, D)},
             hyp + [Constraint(L - x, False, "x <= L"),
                    Constraint(sep**2 / 4 - (x - L) ** 2, False, "x >= L - sep/2"),
                    Constraint(d**2 - y**2, True, "y < block")],
             "foot of t' inside [s,t], x >= L - sep/2", True, lift, [{7: 1, 2: 1, 6: 1}]),
        Case("end t", ("L", "x", "y"), {"L": (zero, lmax), "x": (zero, lmax + D), "y": (zero, D)},
             hyp + [Constraint(x - L, False, "x >= L"),
                    Constraint(d**2 - (x - L) ** 2 - y**2, True, "|tt'| < block")],
             "nearest point t", True, lift, [{6: 1, 2: 1}]),
    ]


def _key_check(params, points):
    K = _kernel()
    q = _kpar(K, params)
    pt = _kpts(K, points, ("s", "t", "tp"))
    s, t, tp = pt["s"], pt["t"], pt["tp"]
    s2 = q["sep"] * q["sep"]
    if K.cmp(_d2(s, t), s2) < 0:
        return False, "hypothesis |st| >= sep fails"
    if K.cmp(_d2(t, tp), s2) < 0:
        return False, "hypothesis |tt'| >= sep fails"
    if K.cmp(sq_dist_point_segment(K, tp, s, t), q["block"] * q["block"]) >= 0:
        return False, "hypothesis dist(t', [s,t]) < block fails"
    if K.cmp(_d2(s, tp), _d2(s, t)) < 0:
        return False, "conclusion holds: |st'| < |st|"
    return True, "hypotheses hold and |st'| >= |st|"


def _key_seeds(P):
    import math

    sep, d = float(P["sep"]), float(P["block"])
    return [[sep, sep / 2, sep * math.sqrt(3) / 2 * 0.999999], [sep * 1.01, sep / 2, min(d * 0.999, sep)]]


T5_KEY = Lemma(
    "t5_key", "Theorem 5 key inequality (free space)",
    "|st| >= sep, |tt'| >= sep, dist(t', [s,t]) < block  =>  |st'| < |st|",
    (Param("sep", RELAXED_SEPARATION, "separation of starts and goals"), Param("block", "2", "blocking distance 2r")),
    KEY_REDUCTION, _key_build, ("s", "t", "tp"), _key_check, _key_seeds,
)

# ================================================================================================================
# t5_tangent — the last straight piece of a geodesic to a goal is long
# ================================================================================================================
TANGENT_REDUCTION = """\
The last straight piece [p, t] of a geodesic to goal t leaves a circle of F's boundary at p tangentially: a
circle of radius `radius` round an obstacle corner o (radius 1, |to| ≥ √5 by clearance) or round a filled goal
(radius 2, |to| ≥ σ).  Rigid motion: o = (0,0), p = (ρ, 0), the tangent line x = ρ, t = (ρ, y), y ≥ 0.  Negated
conclusion y² < reach²; certificate (λ = 1, 1): (reach² − y²) + (ρ² + y² − clearance²) = reach² + ρ² − clearance²
≤ 0 iff clearance² ≥ ρ² + reach² (√5 for ρ = 1, 2√2 for ρ = 2).  Tangent length √(|to|² − ρ²)."""


def _tangent_build(P):
    c, rho, R = P["clearance"], P["radius"], P["reach"]
    y = _S("y")
    cons = [Constraint(rho**2 + y**2 - c**2, False, "|t - o| >= clearance"), Constraint(y, False, "y >= 0"),
            Constraint(R**2 - y**2, True, "|t - p| < reach")]
    return [Case("tangent", ("y",), {"y": (sp.Integer(0), _ub(R))}, cons, "t on the tangent at p", True,
                 lambda m: {"o": (0, 0), "p": (rho, 0), "t": (rho, m["y"])}, [{2: 1, 0: 1}])]


def _tangent_check(params, points):
    K = _kernel()
    q = _kpar(K, params)
    pt = _kpts(K, points, ("o", "p", "t"))
    o, p, t = pt["o"], pt["p"], pt["t"]
    if K.cmp(_d2(t, o), q["clearance"] * q["clearance"]) < 0:
        return False, "hypothesis |t-o| >= clearance fails"
    if K.cmp(_d2(p, o), q["radius"] * q["radius"]) != 0:
        return False, "hypothesis |p-o| = radius fails"
    if K.sign((t[0] - p[0]) * (p[0] - o[0]) + (t[1] - p[1]) * (p[1] - o[1])) != 0:
        return False, "hypothesis (t-p).(p-o) = 0 fails"
    if K.cmp(_d2(t, p), q["reach"] * q["reach"]) >= 0:
        return False, "conclusion holds"
    return True, "hypotheses hold and |t-p| < reach"


T5_TANGENT = Lemma(
    "t5_tangent", "last straight piece of a geodesic to a goal",
    "|t-o| >= clearance, |p-o| = radius, (t-p).(p-o) = 0  =>  |t-p| >= reach",
    (Param("clearance", CLEARANCE, "clearance of the goal from the circle's centre"),
     Param("radius", "1", "radius of the boundary circle of F"), Param("reach", "2", "conclusion's length")),
    TANGENT_REDUCTION, _tangent_build, ("o", "p", "t"), _tangent_check,
    lambda P: [[0.0]], sharp_param="clearance",
)

# ================================================================================================================
# t5_entry — where a straight piece enters B(t', 2), its end t is still more than 2 away
# ================================================================================================================
ENTRY_REDUCTION = """\
Rigid motion: t′ = (0,0), the entry point x₀ = (d, 0) on the circle |x₀ − t′| = d, t = (x, y), y ≥ 0.  The piece
[x₀, t] enters the open disc: (t − x₀)·(t′ − x₀) = d(d − x) > 0, i.e. x < d.  Negated conclusion |t − x₀|² ≤ d²,
written 2dx − x² − y² ≥ 0 (so x ≥ 0, y ≤ d: the box).  Certificate (λ = 1, 1, 2d):
(|t|² − σ²) + (2dx − x² − y²) + 2d(d − x) = 2d² − σ² ≤ 0 iff σ ≥ √2·d (2√2 for d = 2): by the law of cosines
|tt′|² < |x₀t|² + d² at an acute angle.  Tight point: t = (d, d), x₀t ⟂ x₀t′."""


def _entry_build(P):
    sep, d = P["sep"], P["block"]
    x, y = _S("x"), _S("y")
    cons = [Constraint(x**2 + y**2 - sep**2, False, "|t - t'| >= sep"), Constraint(y, False, "y >= 0"),
            Constraint(2 * d * x - x**2 - y**2, False, "|t - x0| <= block (conclusion fails)"),
            Constraint(d - x, True, "(t - x0).(t' - x0) > 0 (the piece enters the disc)")]
    D = _ub(d)
    return [Case("entry", ("x", "y"), {"x": (sp.Integer(0), D), "y": (sp.Integer(0), D)}, cons,
                 "t beyond the entry point x0", True,
                 lambda m: {"tp": (0, 0), "x0": (d, 0), "t": (m["x"], m["y"])}, [{0: 1, 2: 1, 3: 2 * d}])]


def _entry_check(params, points):
    K = _kernel()
    q = _kpar(K, params)
    pt = _kpts(K, points, ("tp", "x0", "t"))
    tp, x0, t = pt["tp"], pt["x0"], pt["t"]
    if K.cmp(_d2(x0, tp), q["block"] * q["block"]) != 0:
        return False, "hypothesis |x0 - t'| = block fails"
    if K.cmp(_d2(t, tp), q["sep"] * q["sep"]) < 0:
        return False, "hypothesis |t - t'| >= sep fails"
    if K.sign((t[0] - x0[0]) * (tp[0] - x0[0]) + (t[1] - x0[1]) * (tp[1] - x0[1])) <= 0:
        return False, "hypothesis (t - x0).(t' - x0) > 0 fails"
    if K.cmp(_d2(t, x0), q["block"] * q["block"]) > 0:
        return False, "conclusion holds"
    return True, "hypotheses hold and |t - x0| <= block"


T5_ENTRY = Lemma(
    "t5_entry", "entry into a goal's 2r-disc",
    "|x0 - t'| = block, |t - t'| >= sep, (t - x0).(t' - x0) > 0  =>  |t - x0| > block",
    (Param("sep", RELAXED_SEPARATION, "separation of goals"), Param("block", "2", "blocking distance 2r")),
    ENTRY_REDUCTION, _entry_build, ("tp", "x0", "t"), _entry_check,
    lambda P: [[float(P["block"]) * 0.999, float(P["block"]) * 0.999]],
)

LEMMAS.update({"t5_key": T5_KEY, "t5_tangent": T5_TANGENT, "t5_entry": T5_ENTRY})


def chain(sep) -> list[tuple[str, str, Lemma, dict]]:
    """(scope, role, lemma, params) of every lemma the argument uses at separation ``sep`` (radius 1)."""
    from .lemmas import LEMMA1

    two, one, five = sp.Integer(2), sp.Integer(1), sp.sqrt(5)
    return [
        ("free_space", "key inequality for segments", T5_KEY, {"sep": sep, "block": two}),
        ("obstacles", "segment from a goal, shorter than 2r, stays clear of polygons (lemma 1)", LEMMA1,
         {"clearance": five, "reach": two, "radius": one}),
        ("obstacles", "last straight piece after a polygon corner is >= 2r", T5_TANGENT,
         {"clearance": five, "radius": one, "reach": two}),
        ("obstacles", "segment from a goal, shorter than 2r, stays clear of filled goals (lemma 1, radius 2r)",
         LEMMA1, {"clearance": sep, "reach": two, "radius": two}),
        ("obstacles", "last straight piece after a filled goal is >= 2r", T5_TANGENT,
         {"clearance": sep, "radius": two, "reach": two}),
        ("obstacles", "entry into B(t', 2r) is > 2r from the piece's end", T5_ENTRY, {"sep": sep, "block": two}),
    ]


# ================================================================================================================
# the tight configuration: the hexagram
# ================================================================================================================
def hexagram(side, digits: int = 12) -> dict:
    """The 3-cycle counterexample instance for separation < 4/√3, with rational coordinates.

    Goals t_k: an equilateral triangle of side ``a``, centred at 0; start s_k: the outer apex of the equilateral
    triangle on side t_{k+1}t_{k+2} (|s_k t_{k±1}| = a, |s_k t_k| = √3 a).  Both cyclic assignments are optimal
    (cost 3a); in each, every goal is at height a√3/2 < 2 over another path.  ``a`` is taken halfway between
    ``side`` and 4/√3 and the coordinates rounded to ``digits`` decimals, so every pairwise distance stays ≥
    ``side`` and every blocking distance < 2 (both re-checked exactly by :func:`check_instance`)."""
    import math

    side_f = float(side)
    a = (side_f + float(SIGMA_FREE)) / 2
    R = a / math.sqrt(3)
    den = 10**digits

    def q(v):
        from fractions import Fraction

        return str(Fraction(round(v * den), den))

    goals = [[q(R * math.cos(math.radians(th))), q(R * math.sin(math.radians(th)))] for th in (90, 210, 330)]
    starts = [[q(2 * R * math.cos(math.radians(th))), q(2 * R * math.sin(math.radians(th)))] for th in (270, 30, 150)]
    return {"name": f"hexagram below the Theorem 5 bound (separation {value_text(sp.sympify(side))})",
            "radius": 1, "obstacles": [], "starts": starts, "goals": goals}


def check_instance(instance_json: dict, sep) -> dict:
    """Exact check that an obstacle-free instance refutes Theorem 5 at separation ``sep``: validated at ``sep``
    (exact) and an optimal assignment without a standalone goal (:mod:`amapf_verify.certify.theorem5`)."""
    from amapf_verify.certify.theorem5 import check_free_space
    from amapf_verify.model import load_instance
    from amapf_verify.model.validation import validate

    inst = load_instance(instance_json)
    val = validate(inst, separation=value_text(sp.sympify(sep)), clearance=CLEARANCE, kernel="exact")
    res = check_free_space(inst)
    ok = val.valid and res["verdict"] == "no-standalone-goal"
    return {"refutes": ok, "valid_at_sep": val.valid, "verdict": res["verdict"], "reason": res["reason"],
            "optimal_assignments": [{k: a[k] for k in ("assignment", "optimal", "cost", "standalone_goals", "blocked")}
                                    for a in res["assignments"]]}


# ================================================================================================================
# with filled goals below 2√2: a state with no standalone goal above 4/√3 (the two-disc 2-cycle)
# ================================================================================================================
#: the largest separation at which :func:`two_disc_state` is certified here (exact check, docs/proofs.md)
SIGMA_FILLED_REFUTED = sp.Rational(2471, 1000)
#: the radial one-disc family refutes the key inequality for every σ below √(4 + (2√3 − 2π/3)²) (outside the
#: number grammar: π); its float value, for reports
SIGMA_ONE_DISC_KEY_TEXT = "sqrt(4 + (2*sqrt(3) - 2*pi/3)^2)"
SIGMA_ONE_DISC_KEY_FLOAT = (4 + (2 * 3**0.5 - 2 * 3.141592653589793 / 3) ** 2) ** 0.5

TWO_DISC_NOTE = """\
The failure mode of the key inequality with a filled goal (a disc of radius 2r round o, |to| ≥ σ): γ wraps the
disc and leaves it at p for t, |pt| = √(|to|² − 4) ≈ √(σ² − 4) < 2.  A goal t′ sits radially outside p at
|pt′| = ρ − 2 < 2 (so γ blocks t′), |t′o| = ρ close to 4.  The geodesic from s to t′ cannot go radially: it leaves
the circle at t′'s own tangent point, acos(2/ρ) before p, and saves only 2·acos(2/ρ) of arc for a tangent of
√(ρ² − 4).  So g(s,t′) − g(s,t) = √(ρ² − 4) − 2·acos(2/ρ) − |pt|, which tends to 2√3 − 2π/3 − √(σ² − 4) as ρ → 4:
positive for σ < √(4 + (2√3 − 2π/3)²) ≈ 2.42407.  Two such agents A, B whose goals block each other's paths
(each wraps its own filled disc: t_B radially outside p_A and t_A radially outside p_B, the right triangles
p_A t_A t_B and p_B t_B t_A on one Thales circle, mirror images) make a 2-cycle whose swap is *dearer* than the
identity, and where the second disc also lengthens the other agent's swap path, the state survives above 2.424."""


def two_disc_state(sep, rho: float = 3.99, slack: float = 0.01, back: float = 1.5, tangent: float = 3.0,
                   digits: int = 6) -> dict:
    """The 2-cycle state with two filled goals at separation ``sep`` (floats only build it; :func:`check_state`
    decides it exactly).  Goals 0, 1 (t_A, t_B) and starts 0, 1 (s_A, s_B) remain; goals 2, 3 are the filled discs
    o_1, o_2, whose agents (starts 2, 3) are placed far away, as if they had moved.  ``rho`` = |t_B o_1| = |t_A o_2|
    (< 4, so each goal is within 2r of the other path); |p_A t_A| = √(σ² − (ρ − 2)²) + ``slack``; each start lies
    ``back`` radians back along its circle from p and then ``tangent`` back on the tangent there."""
    import math
    from fractions import Fraction

    sig = float(sep)
    r2 = rho - 2
    ell = math.sqrt(sig**2 - r2**2) + slack
    h = math.hypot(r2, ell)
    tA, tB = (0.0, 0.0), (h, 0.0)
    pA = (ell * ell / h, ell * r2 / h)  # on the Thales circle over t_A t_B: |p_A t_A| = ell, |p_A t_B| = ρ − 2
    o1 = (pA[0] + 2 * (pA[0] - tB[0]) / r2, pA[1] + 2 * (pA[1] - tB[1]) / r2)
    pB, o2 = (h - pA[0], pA[1]), (h - o1[0], o1[1])  # the mirror image in the perpendicular bisector of t_A t_B

    def start_behind(o, p, goal):
        """``back`` rad back along the circle from p (against the travel towards ``goal``), then ``tangent``."""
        ux, uy = (p[0] - o[0]) / 2, (p[1] - o[1]) / 2
        sg = 1 if ux * (goal[1] - p[1]) - uy * (goal[0] - p[0]) > 0 else -1
        th = math.atan2(uy, ux) - sg * back
        q = (o[0] + 2 * math.cos(th), o[1] + 2 * math.sin(th))
        return (q[0] + tangent * sg * math.sin(th), q[1] - tangent * sg * math.cos(th))

    sA, sB = start_behind(o1, pA, tA), start_behind(o2, pB, tB)
    den = 10**digits

    def qp(p):
        return [str(Fraction(round(p[0] * den), den)), str(Fraction(round(p[1] * den), den))]

    gone = [(o1[0] - 30, -40.0), (o2[0] + 30, -40.0)]  # the agents that filled o_1, o_2: far from everything
    return {"name": f"two filled goals, 2-cycle without a standalone goal (separation {value_text(sp.sympify(sep))})",
            "radius": 1, "obstacles": [], "starts": [qp(p) for p in (sA, sB, *gone)],
            "goals": [qp(p) for p in (tA, tB, o1, o2)]}


def check_state(instance_json: dict, filled, sep) -> dict:
    """Exact check that a *state* refutes the standalone-goal claim at separation ``sep``: the instance (every
    start and goal, the filled ones included) validated at ``sep``, the goals ``filled`` filled (B_2r leaves F)
    with their agents gone, and then every optimal assignment of the rest examined
    (:mod:`amapf_verify.certify.theorem5` on the planner's exact tangent-graph geodesics, as
    ``plan --allow-below-bound`` does on a planner state)."""
    from amapf_verify.certify.theorem5 import examine
    from amapf_verify.model import load_instance
    from amapf_verify.model.validation import validate
    from planner.algorithm import _Planner
    from planner.theorem5_state import planner_state_costs

    inst = load_instance(instance_json)
    val = validate(inst, separation=value_text(sp.sympify(sep)), clearance=CLEARANCE, kernel="exact")
    p = _Planner(inst, "relaxed", "exact", False, False)
    for g in filled:  # the agent with start index g reached goal g (step 5) and left
        p.fs.fill(g)
        p.rem_goals.remove(g)
        p.rem_starts.remove(g)
    goals, paths, costs = planner_state_costs(p)
    res = examine(goals, inst.radius, paths, costs)
    ok = val.valid and res["verdict"] == "no-standalone-goal"
    return {"refutes": ok, "valid_at_sep": val.valid, "verdict": res["verdict"], "reason": res["reason"],
            "filled_goals": list(filled),
            "scope": "a state (filled goals as discs of radius 2r, centres >= sep from every remaining start and goal "
                     "and from each other), not shown reachable by the planner from an initial instance",
            "optimal_assignments": [{k: a[k] for k in ("assignment", "optimal", "cost_interval", "standalone_goals",
                                                      "blocked")} for a in res["assignments"]]}


def filled_counterexample(sep) -> "dict | None":
    """An exactly checked two-disc state without a standalone goal at separation ``sep`` (4/√3 ≤ sep ≤
    :data:`SIGMA_FILLED_REFUTED`), or None.  A state valid at σ is valid at every smaller separation, so the one
    built at the top of the range serves every ``sep`` in it."""
    sep = sp.sympify(sep)
    if bool(sep > SIGMA_FILLED_REFUTED):
        return None
    build_at = SIGMA_FILLED_REFUTED
    inst = two_disc_state(build_at, **TWO_DISC_PARAMS)
    chk = check_state(inst, (2, 3), sep)
    return {"instance": inst, "filled_goals": [2, 3], "check": chk} if chk["refutes"] else None


#: the construction parameters certified at :data:`SIGMA_FILLED_REFUTED`
TWO_DISC_PARAMS = {"rho": 3.9999, "slack": 0.0005, "back": 1.0, "tangent": 6.0}


# ================================================================================================================
# the theorem: run the chain; the sharp separation
# ================================================================================================================
def prove_theorem5(sep, engines=("bnb", "z3", "cvc5"), timeout: float = 30.0, pool=None, search: bool = True,
                   scopes=("free_space", "obstacles"), known: "dict | None" = None, bnb_time: float = 5.0,
                   whole_timeout: "float | None" = None, race: bool = True) -> dict:
    """Theorem 5 at separation ``sep``: each scope is certified when every lemma it uses is, refuted (free space)
    by an exactly checked hexagram instance when ``sep`` < 4/√3, unknown otherwise.  ``known`` maps
    (lemma name, params text) to results already computed in this run (``prove all`` proves lemma 1 at
    (√5, 2, 1) anyway), so they are not proved twice."""
    from .engine import prove

    t0 = time.perf_counter()
    sep = sp.sympify(sep)
    parts, raw = [], []
    per_scope: dict[str, list] = {s: [] for s in scopes}
    for scope, role, lem, P in chain(sep):
        if scope not in scopes:
            continue
        key = (lem.name, tuple(sorted((k, value_text(sp.sympify(v))) for k, v in P.items())))
        explicit = key_counterexample(sep) if lem is T5_KEY else None
        # below 4/√3 the key lemma's counterexamples fill a sliver ~(4 − 3σ²/4) thin, where the float search is
        # slow: the tight configuration itself is the (exactly checked) counterexample
        if explicit is not None:  # a lemma refuted outright; nothing to prove
            r = {"lemma": lem.name, "status": "refuted", "method": "exact counterexample (tight configuration)",
                 "params": {k: value_text(sp.sympify(v)) for k, v in P.items()}, "seconds": 0.0,
                 "counterexample": explicit, "cases": []}
        else:
            r = (known or {}).get(key) or prove(lem, P, engines=engines, timeout=timeout, pool=pool, search=search,
                                                 bnb_time=bnb_time, race=race, **({"whole_timeout": whole_timeout}
                                                                                  if whole_timeout else {}))
        raw.append((lem, P, r))
        parts.append({"scope": scope, "role": role, "lemma": lem.name, "params": r["params"], "status": r["status"],
                      "method": r["method"], "trusted_base": r.get("trusted_base", []), "seconds": r["seconds"], "counterexample": r["counterexample"],
                      "cases": [{"case": c["case"], "proved_by": c["proved_by"]} for c in r["cases"]]})
        per_scope[scope].append(r["status"])
    scope_status = {}
    counterexample = None
    for s, sts in per_scope.items():
        scope_status[s] = "certified" if all(x == "certified" for x in sts) else "not proved"
    refuted_by = "exact counterexample instance (hexagram)"
    if "free_space" in scopes and scope_status["free_space"] != "certified" and bool(sep < SIGMA_FREE):
        inst = hexagram(sep)
        chk = check_instance(inst, sep)
        if chk["refutes"]:
            counterexample = {"instance": inst, "check": chk}
            scope_status["free_space"] = "refuted"
            if "obstacles" in scope_status:
                scope_status["obstacles"] = "refuted"  # an obstacle-free instance is an instance with obstacles
    if (search and scope_status.get("obstacles") == "not proved" and bool(sep >= SIGMA_FREE)
            and bool(sep <= SIGMA_FILLED_REFUTED)):
        state = filled_counterexample(sep)  # the two-disc 2-cycle: the obstacle form fails with filled goals
        if state is not None:
            counterexample = state
            scope_status["obstacles"] = "refuted"
            refuted_by = ("exact counterexample state: two filled goals, no standalone goal (valid at this separation; "
                          "reachability by the planner not shown)")
    sts = list(scope_status.values())
    status = ("refuted" if "refuted" in sts else "certified" if all(x == "certified" for x in sts) else "unknown")
    method = {"certified": "lemma chain " + "+".join(sorted({p["lemma"] for p in parts})),
              "refuted": refuted_by,
              "unknown": "a lemma of the argument fails at this separation; no counterexample known"}[status]
    if status == "certified":
        strongest = {}
        for lem, P, r in raw:
            tb = r.get("trusted_base") or []
            strongest[f"{lem.name} ({', '.join(f'{k}={v}' for k, v in r['params'].items())})"] = (
                tb[0]["engine"] if tb else r["method"])
        trusted = [{"engine": "lemma chain",
                    "trusts": ["the hand argument from the key inequality to the theorem (docs/proofs.md, "
                               "'Theorem 5 - The argument'; proofs/theorem5.py)",
                               "each lemma of the chain, by its strongest proof: "
                               + "; ".join(f"{k}: {v}" for k, v in strongest.items())]}]
    elif status == "refuted" and counterexample is not None and "filled_goals" in counterexample:
        trusted = [{"engine": "exact counterexample state",
                    "trusts": ["the exact Theorem 5 check of a state (amapf_verify/certify/theorem5.py)",
                               "the planner's tangent-graph geodesics as shortest paths (planner/, as for "
                               "check-theorem5 with obstacles)", "the exact validation of the separation"]}]
    elif status == "refuted":
        trusted = [{"engine": "exact counterexample instance",
                    "trusts": ["the exact free-space Theorem 5 check (amapf_verify/certify/theorem5.py)"]}]
    else:
        trusted = []
    return {"lemma": "theorem5", "status": status, "method": method, "params": {"sep": value_text(sep)},
            "seconds": round(time.perf_counter() - t0, 3), "counterexample": counterexample,
            "scopes": scope_status, "chain": parts, "_raw": raw, "trusted_base": trusted,
            "cases": [{"case": f"{p['scope']}: {p['lemma']} ({', '.join(f'{k}={v}' for k, v in p['params'].items())})",
                       "proved_by": sorted({e for c in p["cases"] for e in c["proved_by"]})
                       if p["status"] == "certified" else []} for p in parts]}


def key_counterexample(sep):
    """An exact counterexample to ``t5_key`` for sep < 4/√3: s = (0,0), t = (σ,0), t′ = (σ/2, y) with a rational
    y in [σ√3/2, 2) (so |st′| = |tt′| ≥ σ = |st| and the height y < 2), checked by exact substitution."""
    from .rational_interval import enclose

    sep = sp.nsimplify(sep)
    if not sep.is_Rational or not bool(sep < SIGMA_FREE):
        return None
    lo = enclose(sep * sp.sqrt(3) / 2)[1]
    y = (sp.Rational(int(lo.numerator), int(lo.denominator)) + 2) / 2
    pts = {"s": ("0", "0"), "t": (str(sep), "0"), "tp": (str(sep / 2), str(y))}
    ok, _ = T5_KEY.check_counterexample({"sep": sep, "block": sp.Integer(2)}, pts)
    return pts if ok else None


def sharp_theorem5(engines=("bnb", "z3", "cvc5"), timeout: float = 10.0, best_obstacle_counterexample=None,
                   bisect: bool = True) -> dict:
    """The ``--sharp sep`` answer for Theorem 5 (docs/proofs.md): free space settled exactly, obstacles bracketed.
    ``bisect=False`` skips the independent bisection of ``t5_key`` (the report's quick two-sided check)."""
    from .engine import sharpness

    t0 = time.perf_counter()
    key = (sharpness(T5_KEY, {"sep": parse_value(RELAXED_SEPARATION), "block": sp.Integer(2)}, "sep",
                     lo=sp.Rational(9, 4), hi=sp.Rational(5, 2), steps=10, timeout=timeout, engines=("bnb",))
           if bisect else {})
    jb = key.get("just_below")
    if jb and jb.get("status") != "refuted":  # the bisection's float search misses a 10⁻⁶-thin region: build it
        ce = key_counterexample(parse_value(jb["value"]))
        if ce is not None:
            jb.update({"status": "refuted", "counterexample": ce, "by": "explicit tight configuration, checked exactly"})
    at = prove_theorem5(SIGMA_FREE, engines=engines, timeout=timeout, scopes=("free_space",))
    below = sp.Rational(sp.floor(SIGMA_FREE * 10**6) - 1, 10**6)
    bel = prove_theorem5(below, engines=("bnb",), timeout=timeout, scopes=("free_space",))
    upper = prove_theorem5(SIGMA_OBSTACLES, engines=engines, timeout=timeout, scopes=("obstacles",))
    under_sep = SIGMA_OBSTACLES - sp.Rational(1, 10)  # the chain's lemmas are refuted there (exact points)
    under = (prove_theorem5(under_sep, engines=("bnb",), timeout=timeout, scopes=("obstacles",), search=True,
                            bnb_time=0.5) if bisect else {"status": "not run", "chain": []})
    failing = [p["lemma"] + " " + str(p["params"]) + " " + p["status"] for p in under["chain"]
               if p["status"] != "certified"]
    free = {"value": value_text(SIGMA_FREE), "value_float": float(SIGMA_FREE),
            "certified_at": value_text(SIGMA_FREE) if at["status"] == "certified" else None,
            "certified_status": at["status"],
            "refuted_at": value_text(below) if bel["status"] == "refuted" else None, "refuted_status": bel["status"],
            "counterexample": bel["counterexample"],
            "key_lemma_bracket": {k: key.get(k) for k in ("refuted_at", "certified_at", "interval", "closed_form",
                                                          "closed_form_status", "just_below")},
            "tight_configuration": "hexagram: goals an equilateral triangle of side 4/√3, each start the outer apex "
                                   "on one side; each goal at height exactly 2r over another path"}
    state = filled_counterexample(SIGMA_FILLED_REFUTED)
    lower = SIGMA_FILLED_REFUTED if state is not None else SIGMA_FREE
    obst = {"lower": value_text(lower),
            "lower_evidence": (("an exact state with two filled goals and two agents (a 2-cycle) without a standalone "
                                f"goal, valid at {value_text(SIGMA_FILLED_REFUTED)} and so at every smaller "
                                "separation; that the planner reaches such a state is not shown")
                               if state is not None else
                               "the free-space counterexamples (an obstacle-free instance meets clearance √5)"),
            "lower_kind": "state" if state is not None else "instance",
            "polygons_only": {"lower": value_text(SIGMA_FREE), "upper": value_text(SIGMA_OBSTACLES),
                              "note": "without filled goals (the initial state): the free-space hexagram is the best "
                                      "counterexample known; the chain's t5_entry is what fails below 2√2"},
            "key_inequality_one_disc": {"supremum": SIGMA_ONE_DISC_KEY_TEXT, "float": SIGMA_ONE_DISC_KEY_FLOAT,
                                        "note": "the radial one-disc family refutes the key inequality for every "
                                                "σ below this value (docs/proofs.md); a second disc pushes the "
                                                "failure of the theorem itself higher"},
            "filled_state": state,
            "upper": value_text(SIGMA_OBSTACLES) if upper["status"] == "certified" else None,
            "upper_status": upper["status"],
            "upper_evidence": "lemma chain certified at 2√2: " + ", ".join(p["lemma"] for p in upper["chain"]),
            "below_upper": {"sep": value_text(under_sep), "status": under["status"], "failing_lemmas": failing,
                            "counterexamples": {p["lemma"] + " " + str(p["params"]): p["counterexample"]
                                                for p in under["chain"] if p["counterexample"]}},
            "counterexample": best_obstacle_counterexample or state or bel["counterexample"],
            "counterexample_note": ("best counterexample known with obstacles: "
                                    + ("found by the cycle search" if best_obstacle_counterexample else
                                       "the two-disc 2-cycle state" if state is not None else
                                       "the free-space hexagram (no better one found)"))}
    from .families import prove_family

    free["below_all"] = prove_family("theorem5")  # the hexagram for every σ in [2, 4/√3), proven
    free["key_below_all"] = prove_family("t5_key")
    status = "certified" if (at["status"] == "certified" and bel["status"] == "refuted") else "unknown"
    free["sharp_status"] = ("proven for all below" if status == "certified" and free["below_all"]["status"] == "proven"
                            else "bracketed" if status == "certified" else "not settled")
    return {"lemma": "theorem5", "param": "sep", "status": status, "paper_value": RELAXED_SEPARATION,
            "paper_value_sharp": False, "sharp": {"free_space": free, "obstacles": obst},
            "seconds": round(time.perf_counter() - t0, 3)}


__all__ = ["T5_KEY", "T5_TANGENT", "T5_ENTRY", "SIGMA_FREE", "SIGMA_OBSTACLES", "SIGMA_FILLED_REFUTED", "chain",
           "hexagram", "check_instance", "two_disc_state", "check_state", "filled_counterexample", "prove_theorem5",
           "sharp_theorem5"]
