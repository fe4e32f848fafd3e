"""DiscoPygal import and export: exact decimals as written, the fields DiscoPygal's reader needs, round trips
(scene → instance → scene → instance), bounds as walls, holes as exact triangles, a plan's assignment, and
one-line exit-2 errors for what this toolkit cannot take."""

import json
from fractions import Fraction as Fr
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

import planner
from amapf_verify.model import embedded
from amapf_verify.cli import main
from amapf_verify.errors import MalformedInput
from amapf_verify.importers import discopygal as D
from amapf_verify.importers import movingai as M
from amapf_verify.jsonio import load_exact, loads_exact
from amapf_verify.model import Instance, validate

from .helpers import POCKET, blocked_cells_of, rasterise

# the embedded DiscoPygal scene: walls, a triangle, an L given as a closed ring, three robots of radius 0.25
SCENE = Path(embedded.__file__).parent / "instances" / "discopygal_room.discopygal.json"


def exact_json(obj):
    """JSON text read back the way every reader of this toolkit reads it (decimals exact)."""
    return loads_exact(json.dumps(obj))


def fr(v):
    return Fr(str(v))


def test_import_reads_the_decimals_written():
    obj = D.import_discopygal(SCENE)
    assert obj["radius"] == "1/4"
    assert obj["starts"][0] == ["3/4", "3/4"] and obj["goals"][0] == ["71/10", "51/10"]  # 7.1 is 71/10, not a double
    assert obj["obstacles"][4] == [[3, "5/2"], ["41/10", "5/2"], ["71/20", "7/2"]]
    assert len(obj["obstacles"][5]) == 6  # the closing repeat dropped, as DiscoPygal's reader drops repeats
    assert obj["source"] == {"format": "discopygal", "scene": "discopygal_room.discopygal.json",
                             "metadata": {"version": "1.4.5", "details": "hand-made test scene of amapf-verify"}}
    inst = Instance.from_json(exact_json(obj))
    assert validate(inst, kernel="exact").valid


def test_scene_round_trips(tmp_path):
    inst_path, scene_path, again_path = tmp_path / "i.json", tmp_path / "s.json", tmp_path / "j.json"
    assert main(["import", "discopygal", str(SCENE), "-o", str(inst_path)]) == 0
    assert main(["export", "discopygal", str(inst_path), "-o", str(scene_path)]) == 0
    assert main(["import", "discopygal", str(scene_path), "-o", str(again_path)]) == 0
    first, again = load_exact(inst_path), load_exact(again_path)
    for key in ("radius", "obstacles", "starts", "goals"):
        assert again[key] == first[key]
    assert again["source"]["metadata"] == first["source"]["metadata"]
    # the written scene is the original up to the objects' data and the closing repeat of the L
    original, written = load_exact(SCENE), load_exact(scene_path)
    assert [r["start"] for r in written["robots"]] == [r["start"] for r in original["robots"]]
    assert [r["end"] for r in written["robots"]] == [r["end"] for r in original["robots"]]
    assert [o["poly"] for o in written["obstacles"]] == [o["poly"] for o in original["obstacles"][:5]] + \
        [original["obstacles"][5]["poly"][:-1]]
    for item in written["obstacles"] + written["robots"]:
        assert item["data"] == {}  # DiscoPygal's from_dict reads d['data'] of every object
    assert set(written) == {"__class__", "obstacles", "robots", "metadata"}


def test_export_writes_exact_decimals_on_one_line(tmp_path):
    inst = {"radius": "1/8", "obstacles": [[[0, 0], ["1/1024", 0], [0, "-3/5"]]],
            "starts": [["123456789.000000001", "1e-20"]], "goals": [[-2, "7/4"]]}
    text = D.dumps_scene(D.instance_to_scene(exact_json(inst)))
    assert text.count("\n") == 0
    assert '"radius": 0.125' in text and "0.0009765625" in text and "-0.6" in text
    assert "123456789.000000001" in text and "0.00000000000000000001" in text
    back = D.scene_to_instance(loads_exact(text))
    assert back["obstacles"] == [[[0, 0], ["1/1024", 0], [0, "-3/5"]]]
    assert back["starts"] == [["123456789000000001/1000000000", "1/100000000000000000000"]]


@given(st.integers(-10**12, 10**12), st.integers(0, 30), st.integers(0, 30))
def test_decimal_literal_is_exact(n, twos, fives):
    q = Fr(n, 2 ** twos * 5 ** fives)
    text = D.decimal_literal(q, "x")
    assert Fr(text) == q and "e" not in text and "." in text


@pytest.mark.parametrize("q", [Fr(1, 3), Fr(2, 7), Fr(-5, 6)])
def test_decimal_literal_refuses_repeating_decimals(q):
    with pytest.raises(MalformedInput, match="no finite decimal expansion"):
        D.decimal_literal(q, "starts[0][0]")


def test_bounds_become_four_walls():
    inst = exact_json({"radius": 1, "obstacles": [], "starts": [[3, 3]], "goals": [[7, 3]],
                       "bounds": [[0, 0], [10, 6]]})
    scene = loads_exact(D.dumps_scene(D.instance_to_scene(inst)))
    polys = [[tuple(p) for p in o["poly"]] for o in scene["obstacles"]]
    assert polys == [[(-1, -1), (11, -1), (11, 0), (-1, 0)], [(-1, 6), (11, 6), (11, 7), (-1, 7)],
                     [(-1, 0), (0, 0), (0, 6), (-1, 6)], [(10, 0), (11, 0), (11, 6), (10, 6)]]


def test_holes_are_exported_as_exact_triangles():
    obj = exact_json(M.import_movingai(POCKET, agents=2, seed=1))
    assert any(isinstance(o, dict) for o in obj["obstacles"])
    scene = loads_exact(D.dumps_scene(D.instance_to_scene(obj)))
    back = D.scene_to_instance(scene)
    polys = [[tuple(int(fr(c)) for c in p) for p in o] for o in back["obstacles"]]
    triangles = [t for t in polys if len(t) == 3]
    assert triangles
    rectilinear = [list(map(list, o)) for o in polys if len(o) > 3]
    covered = rasterise(rectilinear, 10, 8) | {
        (x, y) for y in range(8) for x in range(10)
        if any(in_closed_triangle(t, Fr(2 * x + 1, 2), Fr(2 * (8 - y) - 1, 2)) for t in triangles)}
    assert covered == blocked_cells_of(POCKET.read_text())


def in_closed_triangle(t, px, py):
    """Exact: the point is in the closed triangle (a centre may lie on a diagonal two triangles share)."""
    signs = [(bx - ax) * (py - ay) - (by - ay) * (px - ax) for (ax, ay), (bx, by) in zip(t, t[1:] + t[:1])]
    return all(s >= 0 for s in signs) or all(s <= 0 for s in signs)


def test_plan_assignment_orders_the_robots(tmp_path):
    inst_path = tmp_path / "i.json"
    assert main(["import", "discopygal", str(SCENE), "-o", str(inst_path)]) == 0
    inst = load_exact(inst_path)

    def move(agent, goal):
        return {"agent": agent, "goal": goal,
                "path": {"start": inst["starts"][agent], "pieces": [{"line": inst["goals"][goal]}]}}

    plan = {"radius": "1/4", "kind": "sequential", "moves": [move(2, 0), move(0, 1), move(1, 2)]}
    plan_path = tmp_path / "p.json"
    plan_path.write_text(json.dumps(plan))
    out = tmp_path / "s.json"
    assert main(["export", "discopygal", str(inst_path), str(plan_path), "-o", str(out)]) == 0
    back = D.scene_to_instance(load_exact(out))
    assert back["starts"] == [inst["starts"][2], inst["starts"][0], inst["starts"][1]]
    assert back["goals"] == [inst["goals"][0], inst["goals"][1], inst["goals"][2]]
    plan["moves"] = plan["moves"][:2]
    plan_path.write_text(json.dumps(plan))
    assert main(["export", "discopygal", str(inst_path), str(plan_path), "-o", str(out)]) == 2


# ----- malformed input: exit 2, one line, no output ------------------------------------------------------------------
def scene_with(**changes):
    scene = json.loads(SCENE.read_text())
    for key, value in changes.items():
        if key == "robot0":
            scene["robots"][0].update(value)
        elif key == "obstacle0":
            scene["obstacles"][0] = value
        else:
            scene[key] = value
    return json.dumps(scene)


@pytest.mark.parametrize("text, message", [
    ("{", "invalid JSON"),
    ("[1, 2]", "a DiscoPygal scene is a JSON object"),
    ('{"__class__": "Robot", "obstacles": [], "robots": []}', "expected a Scene"),
    ('{"__class__": "Scene", "obstacles": []}', "missing list 'robots'"),
    (scene_with(obstacle0={"__class__": "ObstacleDisc", "location": [0.0, 0.0], "radius": 1.0, "data": {}}),
     "obstacles[0]: ObstacleDisc obstacles are not supported"),
    (scene_with(obstacle0={"__class__": "ObstaclePolygon", "data": {}}), "obstacles[0]: missing field 'poly'"),
    (scene_with(obstacle0={"__class__": "ObstaclePolygon", "poly": [[0, 0], [1, 0], [0, 0]], "data": {}}),
     "obstacles[0].poly: a polygon needs at least 3 distinct vertices, got 2"),
    (scene_with(obstacle0={"__class__": "ObstaclePolygon", "poly": [[0, 0], [1, 0, 2], [0, 1]]}),
     "obstacles[0].poly[1]: expected a point [x, y]"),
    (scene_with(robot0={"__class__": "RobotRod", "length": 1.0}), "robots[0]: RobotRod robots are not supported"),
    (scene_with(robot0={"radius": 0.5}), "robots[1].radius: robots of unequal radius (1/2 and 1/4)"),
    (scene_with(robot0={"radius": 0}), "robots[0].radius: radius must be positive"),
    (scene_with(robot0={"start": ["0.75", 0.75]}), "robots[0].start[0]: expected a JSON number, got '0.75'"),
    (scene_with(robot0={"end": None}), "robots[0].end: expected a point [x, y], got null"),
    ('{"__class__": "Scene", "obstacles": [], "robots": [{"__class__": "RobotDisc", "radius": NaN, '
     '"start": [0, 0], "end": [1, 1]}]}', "NaN is not a number"),
])
def test_malformed_scene_exits_2_with_one_line(tmp_path, capsys, text, message):
    bad = tmp_path / "bad.json"
    bad.write_text(text)
    out = tmp_path / "out.json"
    assert main(["import", "discopygal", str(bad), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and str(bad) in err
    assert not out.exists()


def test_export_of_a_repeating_decimal_exits_2(tmp_path, capsys):
    inst = tmp_path / "third.json"
    inst.write_text(json.dumps({"obstacles": [], "starts": [["1/3", 0]], "goals": [[5, 0]]}))
    out = tmp_path / "s.json"
    assert main(["export", "discopygal", str(inst), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "starts[0][0]: 1/3 has no finite decimal expansion" in err and err.count("\n") == 1
    assert not out.exists()
