"""Figures: geometry of what is drawn (arcs, the Lemma 4 cap) against exact ground truth, and readable PNGs."""

import math

import pytest

from amapf_verify.report import figures as F

from report_helpers import small_instance, small_plan

PNG = b"\x89PNG\r\n\x1a\n"


def test_arc_points_turn_the_right_way_and_end_right():
    # quarter turn ccw round the origin from (1, 0) to (0, 1): every point on the unit circle, angles increasing
    pts = F.arc_points((1.0, 0.0), (0.0, 0.0), (0.0, 1.0), True)
    assert pts[0] == pytest.approx((1.0, 0.0)) and pts[-1] == pytest.approx((0.0, 1.0), abs=1e-15)
    assert all(math.hypot(*p) == pytest.approx(1.0) for p in pts)
    angles = [math.atan2(p[1], p[0]) for p in pts]
    assert angles == sorted(angles)
    # the same end points clockwise: three quarters of a turn through (0, -1)
    cw = F.arc_points((1.0, 0.0), (0.0, 0.0), (0.0, 1.0), False)
    assert min(p[1] for p in cw) == pytest.approx(-1.0, abs=1e-3)
    assert len(cw) > len(pts)


def test_path_pieces_follow_the_plan():
    plan = small_plan()
    pieces = F.path_pieces_xy(plan.moves[1].path)
    assert len(pieces) == 3
    arc = pieces[1]
    # the arc round (10, 5) from (10, 3) to (10, 7) ccw passes through (12, 5) (the right side), radius 2
    assert max(p[0] for p in arc) == pytest.approx(12.0, abs=1e-2)
    assert all(math.hypot(p[0] - 10, p[1] - 5) == pytest.approx(2.0) for p in arc)
    assert F.branches_of(plan, None) == ["5", "6a"]
    assert F.branches_of(plan, {"iterations": [{"branch": "6b"}, {"branch": "5"}]}) == ["6b", "5"]


def test_lemma4_cap_and_its_corners(reference):
    """The cap {|x − B| ≤ 2, |x − A| ≥ 2√3} for A = (0,0), B = (2,0); corners (3, ±√3) from the exact circles."""
    import sympy

    x, y = sympy.symbols("x y", real=True)
    corners = sympy.solve([x**2 + y**2 - 12, (x - 2)**2 + y**2 - 4], [x, y])
    corners = sorted((float(a), float(b)) for a, b in corners)
    cap = F.lemma4_cap(40)
    for got, want in zip(sorted([cap[0], cap[40]]), corners):
        assert got == pytest.approx(want)
    for px, py in cap:
        assert math.hypot(px - 2, py) <= 2 + 1e-12
        assert math.hypot(px, py) >= 2 * math.sqrt(3) - 1e-12


def test_pngs_are_valid_and_deterministic():
    inst, plan = small_instance(), small_plan()
    for fig in (F.instance_figure(inst, "instance"), F.plan_figure(inst, plan, None, "plan"), F.lemma_figure(),
                F.cost_figure([("a", 1.0, 8.0), ("b", 0.0, 4.0)]),
                F.counterexample_figure("ce", points={"A": [0, 0], "B": [2, 0], "C": ["3", "sqrt(3)"]})):
        data = F.png_bytes(fig)
        assert data.startswith(PNG) and len(data) > 5000
    assert F.png_bytes(F.lemma_figure()) == F.png_bytes(F.lemma_figure())
