"""Instance and plan JSON: exact reading, exact round trips, one-line errors naming the place."""

import json

import pytest
from gmpy2 import mpq

from amapf_verify.errors import MalformedInput
from amapf_verify.jsonio import loads_exact, write_json
from amapf_verify.model import Arc, Instance, Line, Move, Path, Plan, load_instance, load_plan
from amapf_verify.numbers import get_kernel

BASE = {"radius": 1, "obstacles": [[[0, 0], [2, 0], [2, 1]]], "starts": [[5, 5], [10, 5]],
        "goals": [[5, 12], [10, 12]]}


def test_json_numbers_are_the_decimals_written():
    inst = load_instance(json.dumps({**BASE, "starts": [[3.4641016151377545871, 0], [10, 5]]})
                         .replace("3.4641016151377544", "3.4641016151377545871"))
    assert inst.starts[0][0] == mpq(34641016151377545871, 10**19)


def test_strings_hold_decimals_and_fractions():
    inst = load_instance({**BASE, "starts": [["7/3", "-0.125"], [10, 5]]})
    assert inst.starts[0] == (mpq(7, 3), mpq(-1, 8))


def test_instance_round_trip_is_exact(tmp_path):
    inst = load_instance({**BASE, "starts": [["7/3", "1e-30"], [10, 5]], "bounds": [[-20, -20], [40, 40]]})
    write_json(tmp_path / "i.json", inst.to_json())
    again = load_instance(tmp_path / "i.json")
    assert again == inst


@pytest.mark.parametrize("mutate,fragment", [
    (lambda o: o.update(starts=[[1, 2, 3], [10, 5]]), "starts[0]"),
    (lambda o: o.update(goals=[[5, 12]]), "2 starts but 1 goals"),
    (lambda o: o.update(starts=[["abc", 1], [10, 5]]), "starts[0][0]"),
    (lambda o: o.update(radius=0), "radius"),
    (lambda o: o.update(obstacles=[[[0, 0], [1, 1]]]), "obstacles[0]"),
    (lambda o: o.update(bounds=[[5, 5], [1, 1]]), "bounds"),
    (lambda o: o.update(colour="red"), "unknown field"),
    (lambda o: o.pop("goals"), "missing field"),
])
def test_malformed_instances_name_the_place(mutate, fragment):
    obj = json.loads(json.dumps(BASE))
    mutate(obj)
    with pytest.raises(MalformedInput) as info:
        load_instance(obj)
    assert fragment in str(info.value)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize("text", ['{"starts": [[NaN, 0]], "goals": [[0, 0]]}',
                                  '{"starts": [[Infinity, 0]], "goals": [[0, 0]]}', '{"starts": [[1, 0]'])
def test_nan_infinity_and_bad_json_are_malformed(text):
    with pytest.raises(MalformedInput):
        load_instance(text)


def test_missing_file_is_malformed(tmp_path):
    with pytest.raises(MalformedInput) as info:
        load_instance(tmp_path / "nope.json")
    assert "not found" in str(info.value)


def test_wkt_coordinates_are_read_exactly():
    inst = Instance.from_wkt("MULTIPOLYGON (((0 0, 2.1 0, 2.1 1e-3, 0 0)), ((5 5, 6 5, 6 6, 5 5)))",
                             starts=[[10, 10]], goals=[[20, 20]])
    assert inst.obstacles[0][1] == (mpq(21, 10), mpq(0))
    assert inst.obstacles[0][2] == (mpq(21, 10), mpq(1, 1000))
    assert len(inst.obstacles) == 2


def test_shapely_polygons_are_accepted():
    from shapely.geometry import Polygon

    inst = Instance.from_shapely([Polygon([(0, 0), (1, 0), (0, 1)])], starts=[(5, 5)], goals=[(9, 9)])
    assert inst.obstacles == [[(0, 0), (1, 0), (0, 1)]]


def _plan(kernel):
    K = get_kernel(kernel)
    c = (K.num(0), K.num(0))
    p = (K.num(2), K.num(0))
    q = (K.sqrt(K.num(2)), K.sqrt(K.num(2)))  # on the circle of radius 2 about c
    mv = Move(0, 1, Path((K.num(5), K.num("1/3")), [Line(p), Arc(c, q, True), Line((K.num("3/2") + K.sqrt(K.num(3)) / 4, K.num(1)))]))
    return Plan(moves=[mv], radius=K.num(1), algorithm="relaxed", kernel=kernel)


def test_plan_round_trip_is_exact(exact_kernel):
    K = exact_kernel
    plan = _plan(K.name)
    text = json.dumps(plan.to_json(K.name))
    back = load_plan(text)
    E = get_kernel("exact")
    for a, b in zip(plan.moves[0].path.points(), back.moves[0].path.points()):
        assert E.cmp(E.num(K.to_str(a[0])), b[0]) == 0 and E.cmp(E.num(K.to_str(a[1])), b[1]) == 0
    assert back.moves[0].path.pieces[1].ccw is True


def test_float_plan_reads_back_to_the_same_doubles():
    plan = _plan("float")
    back = load_plan(json.dumps(plan.to_json("float")))
    for a, b in zip(plan.moves[0].path.points(), back.moves[0].path.points()):
        assert (float(b[0]), float(b[1])) == a


@pytest.mark.parametrize("obj,fragment", [
    ({"moves": [{"agent": -1, "goal": 0, "path": {"start": [0, 0], "pieces": []}}]}, "agent"),
    ({"moves": [{"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"spline": [1, 1]}]}}]}, "pieces[0]"),
    ({"moves": [{"agent": 0, "goal": 0, "path": {"start": ["sqrt(-2)", 0], "pieces": []}}]}, "start[0]"),
    ({"kind": "timed", "moves": [{"agent": 0, "goal": 0, "path": {"start": [0, 0], "pieces": [{"line": [1, 1]}]}}]},
     "times"),
    ({"moves": {}}, "moves"),
])
def test_malformed_plans_name_the_place(obj, fragment):
    with pytest.raises(MalformedInput) as info:
        load_plan(obj)
    assert fragment in str(info.value)


def test_exact_loader_reads_floats_as_rationals():
    assert loads_exact('{"x": 0.1}')["x"] == mpq(1, 10)


def test_snapping_puts_float_arc_ends_exactly_on_their_circles(reference):
    """A float plan's arc ends are off their circles by rounding; snapped, they are exactly on (checked in sympy)."""
    import math

    from amapf_verify.model import snap_to_exact

    a = 0.7
    start = (3 * math.cos(a), 3 * math.sin(a))
    to = (3 * math.cos(a + 1.1), 3 * math.sin(a + 1.1))
    plan = Plan(moves=[Move(0, 0, Path(start, [Arc((0.0, 0.0), to, True), Line((0.0, 9.0))]))], kernel="float")
    E = get_kernel("exact")
    raw = load_plan(json.dumps(plan.to_json("float")))
    arc = raw.moves[0].path.pieces[0]
    s = raw.moves[0].path.start
    off = E.sign(arc.to[0] ** 2 + arc.to[1] ** 2 - (s[0] ** 2 + s[1] ** 2))
    snapped = load_plan(json.dumps(snap_to_exact(raw).to_json("exact")))
    t = snapped.moves[0].path.pieces[0].to
    S = reference
    rho_sq = S.num(E.to_str(s[0])) ** 2 + S.num(E.to_str(s[1])) ** 2
    assert S.sign(S.num(E.to_str(t[0])) ** 2 + S.num(E.to_str(t[1])) ** 2 - rho_sq) == 0
    assert abs(float(t[0]) - to[0]) < 1e-12 and abs(float(t[1]) - to[1]) < 1e-12
    assert off != 0 or t == arc.to  # either it was off (and is now on) or already on


def test_snapping_restores_exact_starts_and_goals():
    from amapf_verify.model import snap_to_exact

    inst = load_instance({"starts": [["1/3", "2/3"]], "goals": [["10/3", "7.1"]]})
    plan = Plan(moves=[Move(0, 0, Path((1 / 3, 2 / 3), [Line((2.0, 2.0)), Line((10 / 3, 7.1))]))], kernel="float")
    snapped = snap_to_exact(plan, inst)
    assert snapped.moves[0].path.start == inst.starts[0]
    assert snapped.moves[0].path.end == inst.goals[0]
    assert snapped.moves[0].path.pieces[0].to == (2, 2)
    far = Plan(moves=[Move(0, 0, Path((0.5, 2 / 3), [Line((10 / 3, 7.1))]))], kernel="float")
    assert snap_to_exact(far, inst).moves[0].path.start != inst.starts[0]  # not the double nearest: kept as written
