"""The interval filter kernel (amapf_verify/numbers/interval_filter.py): it decides a sign only where its enclosure
does, and then as the exact kernel does (ground truth: the exact kernel)."""

import random

import pytest

from amapf_verify.numbers import get_kernel
from amapf_verify.numbers.interval_filter import IK, IntervalNumber, Undecided

E = get_kernel("exact")


def test_the_filter_kernel_decides_only_what_its_enclosure_decides():
    two = IK.sqrt(E.num(2))
    assert isinstance(two, IntervalNumber)
    assert IK.sign(two * two - 2 + E.num("1/1000000")) == 1  # clearly positive
    with pytest.raises(Undecided):
        IK.sign(two * two - 2)  # exactly 0, but no enclosure of √2·√2 − 2 is [0, 0]
    assert IK.sqrt(E.num("9/4")) == E.num("3/2")  # roots of squares stay rational (exact)
    assert IK.sign(E.num("1/3") - E.num("1/3")) == 0  # rationals are exact: equal coordinates compare equal


def test_the_filter_kernel_agrees_with_the_exact_kernel_where_it_decides():
    rng = random.Random(7)
    decided = 0
    for _ in range(400):
        a, b, c = (E.num(f"{rng.randint(-50, 50)}/{rng.randint(1, 9)}") for _ in range(3))
        q = E.num(rng.randint(1, 30))
        ex = E.sqrt(q) * a + b * c - E.sqrt(q + 1)
        fl = IK.sqrt(q) * a + b * c - IK.sqrt(q + 1)
        try:
            s = IK.sign(fl)
        except Undecided:
            continue
        decided += 1
        assert s == E.sign(ex)
    assert decided > 350


def test_geometry_run_on_the_filter_kernel_agrees_with_the_exact_kernel():
    """The geometry's exact code on intervals: segment–segment distances between tangent segments (irrational
    ends) against r², decided or Undecided, never different from the exact kernel."""
    from amapf_verify import geometry as G
    from amapf_verify.numbers.interval_filter import of_kernel_number

    rng = random.Random(11)
    one = E.num(1)
    outcomes = set()
    for _ in range(60):
        p = (E.num(f"{rng.randint(-60, 60)}/7"), E.num(f"{rng.randint(-60, 60)}/7"))
        c = (E.num(rng.randint(-3, 3)), E.num(rng.randint(-3, 3)))
        if E.cmp(G.squared_distance(E, p, c), 1) <= 0:
            continue
        t = G.tangents_point_circle(E, p, c, one)[rng.randint(0, 1)]
        a = (E.num(rng.randint(-4, 4)), E.num(rng.randint(-4, 4)))
        b = (a[0] + rng.randint(1, 3), a[1] + rng.randint(-2, 2))
        exact = G.compare_sq(E, G.sq_dist_segment_segment(E, p, t, a, b), one)
        ti = (of_kernel_number(E, t[0]), of_kernel_number(E, t[1]))
        try:
            filtered = G.compare_sq(IK, G.sq_dist_segment_segment(IK, p, ti, a, b), one)
        except Undecided:
            outcomes.add("undecided")
            continue
        outcomes.add(filtered)
        assert filtered == exact
    assert {-1, 1} <= outcomes
