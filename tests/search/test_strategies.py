"""The public strategies produce what they promise — checked exactly, with ground truth from sympy (the
reference kernel) and the exact kernel, never from the strategies' own helpers."""

import itertools

import pytest
import sympy
from gmpy2 import mpq
from hypothesis import HealthCheck, find, given, settings
from hypothesis import strategies as st

from amapf_verify import strategies as S
from amapf_verify.model import load_instance
from amapf_verify.model.validation import validate
from amapf_verify.numbers import get_kernel

EX = get_kernel("exact")
FAST = settings(max_examples=25, deadline=None, suppress_health_check=list(HealthCheck))


def Q(x):
    return sympy.Rational(int(x.numerator), int(x.denominator))


def P(p):
    return sympy.Point(Q(p[0]), Q(p[1]))


def sq(p, q):
    """Squared distance, exactly (rationals)."""
    return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2


def sq_seg(p, a, b):
    """Squared distance from p to [a, b] by cases (before a, after b, beside), exactly — written independently
    of the strategies' helper."""
    ab, ap, bp = (b[0] - a[0], b[1] - a[1]), (p[0] - a[0], p[1] - a[1]), (p[0] - b[0], p[1] - b[1])
    if ab[0] * ap[0] + ab[1] * ap[1] <= 0:
        return sq(p, a)
    if ab[0] * bp[0] + ab[1] * bp[1] >= 0:
        return sq(p, b)
    cross = ab[0] * ap[1] - ab[1] * ap[0]
    return cross * cross / (ab[0] ** 2 + ab[1] ** 2)


def inside(p, poly):
    """Even-odd ray casting (points on the boundary count as inside), exactly."""
    n, hit = len(poly), False
    for k in range(n):
        a, b = poly[k], poly[(k + 1) % n]
        if sq_seg(p, a, b) == 0:
            return True
        if (a[1] > p[1]) != (b[1] > p[1]):
            x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            if x > p[0]:
                hit = not hit
    return hit


def sq_clearance(p, poly):
    """Squared distance from p to the polygon region (0 inside), exactly."""
    if inside(p, poly):
        return mpq(0)
    return min(sq_seg(p, poly[k], poly[(k + 1) % len(poly)]) for k in range(len(poly)))


def test_reference_helpers_against_sympy():
    poly = [(mpq(0), mpq(0)), (mpq(4), mpq(0)), (mpq(4), mpq(3)), (mpq(0), mpq(3))]
    for p in [(mpq(5), mpq(5)), (mpq(2), mpq(-7, 3)), (mpq(-1, 2), mpq(1)), (mpq(1), mpq(1))]:
        ref = sympy.Polygon(*[P(v) for v in poly])
        want = 0 if ref.encloses_point(P(p)) else min(
            sympy.Segment(P(poly[k]), P(poly[(k + 1) % 4])).distance(P(p)) ** 2 for k in range(4))
        assert Q(sq_clearance(p, poly)) == want


def min_pair_sq(inst):
    pts = inst.starts + inst.goals
    return min(sq(p, q) for p, q in itertools.combinations(pts, 2))


def min_clearance_sq(inst):
    pts = inst.starts + inst.goals
    return min((sq_clearance(p, o) for p in pts for o in inst.obstacles), default=None)


def assert_valid(inst, separation_sq=12):
    r2 = inst.radius ** 2
    assert min_pair_sq(inst) >= separation_sq * r2, inst.name
    c = min_clearance_sq(inst)
    assert c is None or c >= 5 * r2, inst.name
    assert len(inst.starts) == len(inst.goals) >= 1


def within(sq_value, bound_sq, radius, eps):
    """√sq ≤ √bound·r + eps, decided exactly by the exact kernel (the right side is irrational)."""
    d = EX.sqrt(EX.num(mpq(sq_value)))
    rhs = EX.sqrt(EX.num(mpq(bound_sq))) * EX.num(radius) + EX.num(eps)
    return EX.sign(d - rhs) <= 0


# ----- exact building blocks ------------------------------------------------------------------------------------
@given(st.integers(1, 10 ** 6), st.integers(1, 1000), st.integers(0, 30), st.integers(0, 9))
def test_sqrt_upper_and_lower_bracket_the_root(num, den, digits, extra):
    x = mpq(num, den)
    up, lo = S.sqrt_upper(x, digits, extra), S.sqrt_lower(x, digits, extra)
    assert up * up >= x and (lo < 0 or lo * lo < x)
    root = EX.sqrt(EX.num(x))
    tol = mpq(extra + 1, 10 ** digits)
    assert EX.sign(up - root - tol) <= 0 and EX.sign(root - lo - tol) <= 0


@given(S.directions())
def test_directions_are_exact_unit_vectors(d):
    assert d[0] ** 2 + d[1] ** 2 == 1


@given(st.integers(1, 18), S.radii(), st.data())
def test_tight_lengths_at_every_depth(digits, r, data):
    length = data.draw(S.tight_lengths(12, r, max_digits=digits, min_digits=digits))
    assert length * length >= 12 * r * r
    assert within(length * length, 12, r, mpq(1, 10 ** digits))


@FAST
@given(S.near_bound_pairs(max_digits=18, min_digits=18))
def test_near_bound_pairs_down_to_1e18(pair):
    p, q, r = pair
    d2 = sq(p, q)
    assert d2 >= 12 * r ** 2  # exact: rational vs rational
    assert within(d2, 12, r, mpq(1, 10 ** 18))


# ----- the instance families ------------------------------------------------------------------------------------
@FAST
@given(S.tight_point_sets(2, 30, max_digits=18, min_digits=18))
def test_tight_point_sets_are_separated_and_tight(points):
    assert len(points) >= 2
    d2 = min(sq(p, q) for p, q in itertools.combinations(points, 2))
    assert d2 >= 12 and within(d2, 12, 1, mpq(1, 10 ** 18))


@FAST
@given(S.hexagonal_packings(2, 40, max_digits=18, min_digits=18))
def test_hexagonal_packings_are_tight(inst):
    assert_valid(inst)
    assert within(min_pair_sq(inst), 12, inst.radius, mpq(1, 10 ** 18))
    if inst.obstacles:  # the corridor walls are at tight clearance from the outer rows
        assert within(min_clearance_sq(inst), 5, inst.radius, mpq(1, 10 ** 18))


@FAST
@given(S.swapped_blocks(4, 4, max_digits=12, min_digits=12))
def test_swapped_blocks_are_tight_and_swap(inst):
    assert_valid(inst)
    assert within(min_pair_sq(inst), 12, inst.radius, mpq(1, 10 ** 12))
    ys_s = sorted({s[1] for s in inst.starts})
    for y in ys_s:  # in every row the starts are all on one side of the goals
        xs = [s[0] for s in inst.starts if s[1] == y]
        xg = [g[0] for g in inst.goals if g[1] == y]
        assert max(xs) < min(xg) or max(xg) < min(xs)


@FAST
@given(S.clearance_instances(max_digits=18, min_digits=18))
def test_clearance_instances_are_tight(inst):
    assert_valid(inst)
    assert inst.obstacles
    c = min_clearance_sq(inst)
    if c < 10 * inst.radius ** 2:  # at least one tight point survived the separation filter
        assert within(c, 5, inst.radius, mpq(1, 10 ** 18))


@FAST
@given(S.corner_wrap_instances(max_digits=18, min_digits=18))
def test_corner_wrap_instances_have_goals_at_corners(inst):
    assert_valid(inst)
    r = inst.radius
    corner_pts = [p for p in inst.starts + inst.goals for o in inst.obstacles for v in o
                  if within(sq(p, v), 5, inst.radius, mpq(1, 10 ** 18)) and sq_clearance(p, o) == sq(p, v)]
    near = [p for p in inst.starts + inst.goals if any(sq_clearance(p, o) < 9 * r * r for o in inst.obstacles)]
    assert near, "some centres are placed beside the obstacles"
    assert corner_pts or len(near) < len(inst.starts + inst.goals)


def _straight_assignment_optimal(inst):
    """In an obstacle-free instance geodesics are segments: is the identity an optimal assignment?  Decided
    exactly (sums of square roots compared by the exact kernel)."""
    m = inst.m

    def cost(perm):
        total = EX.num(0)
        for i, g in enumerate(perm):
            total = total + EX.sqrt(EX.num(S._sq(inst.starts[i], inst.goals[g])))
        return total

    ident = cost(tuple(range(m)))
    return all(EX.sign(cost(p) - ident) >= 0 for p in itertools.permutations(range(m)))


def _seg_sq(p, a, b):
    return Q(sq_seg(p, a, b))


@pytest.mark.parametrize("branch", ["6a", "6b"])
@pytest.mark.parametrize("separation_sq", [12, mpq(1089, 100)])  # 2√3 and 3.3 (below the bound)
def test_fig5_configurations(branch, separation_sq):
    @FAST
    @given(S.fig5_instances(branch, separation_sq, extra_agents=2))
    def inner(inst):
        assert_valid(inst, separation_sq)
        r = Q(inst.radius)
        s0, s1, tau, g1 = inst.starts[0], inst.starts[1], inst.goals[0], inst.goals[1]
        assert _seg_sq(s1, s0, tau) < 4 * r * r, "s1 blocks the segment s0 → τ"
        e = ((Q(tau[0]) - Q(s0[0])), (Q(tau[1]) - Q(s0[1])))
        length = sympy.sqrt(e[0] ** 2 + e[1] ** 2)
        t_prime = sympy.Point(Q(tau[0]) - 2 * r * e[0] / length, Q(tau[1]) - 2 * r * e[1] / length)  # eq. 9
        in_fig5 = sympy.simplify(t_prime.distance(P(s1)) ** 2 - 4 * r * r) < 0
        assert in_fig5 == (branch == "6b")
        # the point where the segment leaves s1's 2r-disc for the last time, and its distance to τ
        foot = sympy.Segment(P(s0), P(tau)).projection(P(s1))
        half = sympy.sqrt(4 * r * r - foot.distance(P(s1)) ** 2)
        leave_dist = foot.distance(P(tau)) - half
        assert (sympy.simplify(leave_dist - 2 * r) >= 0) == (branch == "6a")
        assert _seg_sq(tau, s1, g1) >= 4 * r * r, "τ is standalone w.r.t. agent 1's segment"
        assert _straight_assignment_optimal(inst)
    inner()


def test_fig5_6b_refused_at_separation_4():
    with pytest.raises(ValueError, match="Fig. 5"):
        find(S.fig5_instances("6b", 16), lambda i: True)


@FAST
@given(S.invalid_by_a_hair(max_digits=18, min_digits=18))
def test_invalid_by_a_hair(hair):
    inst, twin = hair.instance, hair.twin
    r2 = inst.radius ** 2
    eps = mpq(1, 10 ** hair.digits)
    assert_valid(twin)
    if hair.kind == "separation":
        d2 = min_pair_sq(inst)
        assert d2 < 12 * r2
        # missed by at most eps: √d2 ≥ 2√3 r − eps
        assert EX.sign(EX.sqrt(EX.num(d2)) + EX.num(eps)
                       - EX.sqrt(EX.num(12)) * EX.num(inst.radius)) >= 0
        assert min_clearance_sq(inst) is None
    else:
        assert min_pair_sq(inst) >= 12 * r2
        c = min_clearance_sq(inst)
        assert c < 5 * r2
        assert EX.sign(EX.sqrt(EX.num(c)) + EX.num(eps)
                       - EX.sqrt(EX.num(5)) * EX.num(inst.radius)) >= 0


@settings(max_examples=10, deadline=None, suppress_health_check=list(HealthCheck))
@given(S.instances(max_agents=10))
def test_instances_round_trip_exactly_through_json(inst):
    assert_valid(inst)
    back = load_instance(inst.to_json())
    assert back.starts == inst.starts and back.goals == inst.goals and back.obstacles == inst.obstacles


@pytest.mark.slow
def test_hundreds_of_agents():
    inst = find(S.hexagonal_packings(200, 200, max_digits=18, min_digits=18), lambda i: True,
                settings=settings(database=None, max_examples=5, suppress_health_check=list(HealthCheck)))
    assert inst.m == 200
    assert min_pair_sq(inst) >= 12 * inst.radius ** 2


def test_shrinks_to_few_agents_and_simple_numbers():
    quiet = settings(database=None, max_examples=50, suppress_health_check=list(HealthCheck))
    inst = find(S.instances(max_agents=6), lambda i: True, settings=quiet)
    assert inst.m <= 2 and not inst.obstacles and inst.radius == 1
    assert max(max(c.denominator for c in p) for p in inst.starts + inst.goals) <= 100
    pts = find(S.tight_point_sets(2, 8), lambda p: True, settings=quiet)
    assert len(pts) == 2 and pts[1] == (mpq(347, 100), 0)  # √12 = 3.464… → 3.47 (margin ≤ 10⁻¹), direction (1, 0)


@FAST
@given(S.instances(max_agents=6))
def test_every_generated_instance_validates(inst):
    result = validate(inst)
    assert result.valid, [v.message() for v in result.violations]


@FAST
@given(S.fig5_instances("6b", mpq(1089, 100)))
def test_below_the_bound_instances_validate_only_at_their_separation(inst):
    assert validate(inst, separation="3.3").valid


@FAST
@given(S.invalid_by_a_hair(max_digits=18))
def test_validator_rejects_invalid_by_a_hair(hair):
    bad = validate(hair.instance)
    assert not bad.valid and {v.kind for v in bad.violations} == {hair.kind}
    assert validate(hair.twin).valid
