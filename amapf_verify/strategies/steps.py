"""Configurations aimed at the paper's steps 6(a) and 6(b) (Fig. 5), and the standalone test of eq. 6 on a
knife's edge."""

from __future__ import annotations

from gmpy2 import mpq, mpz
from hypothesis import strategies as st

from ..geometry.distances import sq_dist_point_segment
from ..model import Instance
from .exact import (directions, _margins, MAX_MARGIN_DIGITS, radii, RELAXED_SEPARATION_SQ, _sq,
                    sqrt_upper)


@st.composite
def fig5_instances(draw, branch: str = "6b", separation_sq=RELAXED_SEPARATION_SQ, radius=None,
                   max_digits: int = MAX_MARGIN_DIGITS, extra_agents: int = 2) -> Instance:
    """Configurations aimed at step 6(a) or 6(b) of the relaxed algorithm (paper, section 4.2).

    Agent 0 starts at s₀ = τ − D·e (e a drawn rational unit vector) and the goal τ = goals[0] is reached straight
    along e.  Start 1 is a *blocker* of that segment: it lies within 2r of it (lateral offset y ∈ [r, 1.7r]), at
    distance ≥ √(separation_sq)·r from τ, and its disc is the last one the segment leaves —

    * ``"6b"``: s₁ inside the region of the paper's Fig. 5 — within 2r of γ₀(t′) = τ − 2r·e (eq. 9) — so the
      segment leaves the 2r-disc of s₁ at less than 2r from τ;
    * ``"6a"``: s₁ further back, so the segment leaves its 2r-disc at distance ≥ 2r from τ.

    Agent 1's goal g₁ lies ahead of τ on the side of s₁, chosen (exactly) so that the segment [s₁, g₁] passes τ at
    ≥ 2.1r (τ is standalone for it, eq. 6) and exchanging the two goals does not shorten the sum of the two
    segments — so with straight geodesics 0 → τ, 1 → g₁ is an optimal assignment, and if a planner picks τ as
    its standalone goal it must take step 6(b) (resp. 6(a)) with blocker 1.  Up to ``extra_agents`` further agents
    stand far away, each beside its own goal.  Coordinates are rational and pairwise separated.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(fig5_instances("6b", extra_agents=0))
        ... def check(instance):
        ...     assert instance.m == 2
        >>> check()
    """
    from hypothesis import reject

    from ..numbers import get_kernel

    if branch not in ("6a", "6b"):
        raise ValueError(f"branch must be '6a' or '6b', got {branch!r}")
    if branch == "6b" and mpq(separation_sq) >= 16:  # (x−2)² + y² < 4 and x² + y² ≥ 16 exclude each other
        raise ValueError("at separation ≥ 4r the Fig. 5 region is empty: step 6(b) cannot occur")
    EX = get_kernel("exact")
    r = mpq(radius) if radius is not None else draw(radii())
    bound_sq = mpq(separation_sq) * r * r
    e = draw(st.one_of(st.just((mpq(1), mpq(0))), directions()))
    nrm = (-e[1], e[0])
    tau = (mpq(draw(st.integers(-10, 10))) * r, mpq(draw(st.integers(-10, 10))) * r)

    def at(along, side):  # τ + along·e + side·n
        return (tau[0] + along * e[0] + side * nrm[0], tau[1] + along * e[1] + side * nrm[1])

    def length(p, q):
        return EX.sqrt(EX.num(_sq(p, q)))

    def x_least(yy):  # least x with |(x, yy)| ≥ √(sep)·r
        return sqrt_upper(bound_sq - yy * yy, 8, 0) if bound_sq > yy * yy else mpq(0)

    sep = sqrt_upper(bound_sq, 6, 0)  # ≥ √(sep)·r, as a short decimal
    y = mpq(draw(st.integers(10, 17)), 10) * r
    delta = mpq(draw(st.integers(0, 30)), 100) * r
    if branch == "6b":
        # s₁ = τ − x·e + y·n with x ≥ x_least(y) and |s₁ − (τ − 2r·e)| < 2r (inside Fig. 5's region)
        while y > r / 10 and (x_least(y) - 2 * r) ** 2 + y * y >= 4 * r * r:
            y -= r / 10
        x_min = x_least(y)
        x = x_min + delta
        while x > x_min and (x - 2 * r) ** 2 + y * y >= 4 * r * r:
            x = (x + x_min) / 2 if x - x_min > r / 1000 else x_min
    else:
        # the segment leaves the disc of s₁ at τ − (x − √(4r² − y²))·e: at ≥ 2r from τ iff x ≥ 2r + √(4r² − y²)
        x = max(2 * r + sqrt_upper(4 * r * r - y * y, 8, 0), x_least(y)) + delta
    s1 = at(-x, y)
    s0 = at(-(max(4 * sep, x + 2 * sep) + mpq(draw(st.integers(0, 4))) * r), 0)
    g1 = None
    for ahead in range(draw(st.integers(2, 6)), 41):
        lift = y + r / 2
        cand = at(ahead * r, lift)
        while sq_dist_point_segment(EX, tau, s1, cand) < (21 * r / 10) ** 2:  # keep τ standalone for agent 1
            lift += r / 4
            cand = at(ahead * r, lift)
        if _sq(cand, tau) < bound_sq or _sq(cand, s1) < bound_sq:
            continue
        # exchanging the goals must not be shorter (exactly: |s₁τ| + |s₀g₁| ≥ |s₁g₁| + |s₀τ|)
        if EX.sign(length(s1, tau) + length(s0, cand) - length(s1, cand) - length(s0, tau)) >= 0:
            g1 = cand
            break
    if g1 is None:
        reject()  # no admissible goal for agent 1 at this separation (does not happen at 2√3 or 3.3)
    starts, goals = [s0, s1], [tau, g1]
    far = (max(p[0] for p in starts + goals) + 10 * sep, max(p[1] for p in starts + goals) + 10 * sep)
    for k in range(draw(st.integers(0, extra_agents))):
        starts.append((far[0] + 2 * k * sep, far[1]))
        goals.append((far[0] + (2 * k + 1) * sep, far[1]))
    return Instance(starts=starts, goals=goals, obstacles=[], radius=r, name=f"step {branch} (Fig. 5)")


@st.composite
def grazing_instances(draw, separation_sq=RELAXED_SEPARATION_SQ, radius=None, max_digits: int = MAX_MARGIN_DIGITS,
                      min_digits: int = 1, extra_agents: int = 2, base: int = 10) -> Instance:
    """The standalone test (eq. 6) on a knife's edge: goal 0 (τ) at distance h from the straight path of agent 1,
    with h ∈ [2r − 10⁻ᵈ, 2r + 10⁻ᵈ] — exactly 2r (touching, still standalone), a hair above, or a hair below (not
    standalone).  2r is rational, so h is exact.

    Agent 1 goes straight from s₁ = c − L·e to g₁ = c + L·e (goal 1); τ = c + h·n lies beside the middle c of its
    path; agent 0 starts at s₀ = τ + D·n, beyond τ.  L and D are chosen (exactly) so that exchanging the goals is
    not shorter, so 0 → τ, 1 → g₁ is an optimal assignment with straight geodesics.  A planner must take τ first
    only when h ≥ 2r; if it takes τ with h < 2r, agent 1 later passes within 2r of the filled goal.
    ``base=2``: h = 2r ± k·2⁻ᵈ and the path along (1, 0) (dyadic coordinates, doubles for d ≤ 48).

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(grazing_instances(extra_agents=0))
        ... def check(instance):
        ...     assert instance.m == 2
        >>> check()
    """
    from hypothesis import reject

    from ..numbers import get_kernel

    EX = get_kernel("exact")
    r = mpq(radius) if radius is not None else draw(radii() if base == 10 else st.sampled_from(
        [mpq(1), mpq(1, 2), mpq(2), mpq(3, 4)]))
    bound_sq = mpq(separation_sq) * r * r
    sep = sqrt_upper(bound_sq, 6, 0) if base == 10 else sqrt_upper(bound_sq, 20, 0, 2)
    e = draw(st.one_of(st.just((mpq(1), mpq(0))), directions())) if base == 10 else (mpq(1), mpq(0))
    nrm = (-e[1], e[0])
    c = (mpq(draw(st.integers(-10, 10))) * r, mpq(draw(st.integers(-10, 10))) * r)
    digits, extra = draw(_margins(max_digits, min_digits))
    side = draw(st.sampled_from([0, 1, -1]))  # exactly 2r, above, below
    h = 2 * r + side * mpq(extra + 1, mpz(base) ** digits) * r

    def at(along, lateral):
        return (c[0] + along * e[0] + lateral * nrm[0], c[1] + along * e[1] + lateral * nrm[1])

    def length(p, q):
        return EX.sqrt(EX.num(_sq(p, q)))

    tau = at(0, h)
    chosen = None
    # half-length of agent 1's path: from the least keeping |s₁ − τ| ≥ √(sep)·r upwards (short paths keep the
    # exchange of goals unprofitable, which at separation 4r needs the least one)
    if bound_sq > h * h:
        least = sqrt_upper(bound_sq - h * h, 6, 0) if base == 10 else sqrt_upper(bound_sq - h * h, 20, 0, 2)
        least = max(least, sep / 2)
    else:  # a coarse margin (h far above 2r): any half-length ≥ sep/2 keeps the points apart
        least = sep / 2
    for half in (least + mpq(k, 4) * r for k in range(draw(st.integers(0, 4)), 16)):
        s1, g1 = at(-half, 0), at(half, 0)
        for d_extra in range(0, 8):
            s0 = at(0, h + sep + d_extra * r)
            if EX.sign(length(s0, g1) + length(s1, tau) - length(s0, tau) - length(s1, g1)) >= 0:
                chosen = (s0, s1, g1)
                break
        if chosen:
            break
    if chosen is None:
        reject()
    s0, s1, g1 = chosen
    starts, goals = [s0, s1], [tau, g1]
    far = (max(p[0] for p in starts + goals) + 10 * sep, max(p[1] for p in starts + goals) + 10 * sep)
    for k in range(draw(st.integers(0, extra_agents))):
        starts.append((far[0] + 2 * k * sep, far[1]))
        goals.append((far[0] + (2 * k + 1) * sep, far[1]))
    label = {0: "exactly 2r", 1: "a hair above 2r", -1: "a hair below 2r"}[side]
    return Instance(starts=starts, goals=goals, obstacles=[], radius=r, name=f"grazing goal ({label})")
