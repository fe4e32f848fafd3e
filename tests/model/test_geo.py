"""Instances to and from shapely, WKT and GeoJSON; polygons with holes in the instance format; Z/M rejected."""

import json

import pytest
import shapely
from gmpy2 import mpq

from amapf_verify.cli import main
from amapf_verify.errors import MalformedInput
from amapf_verify.model import Instance, load_instance

RING = {"shell": [[0, 0], [14, 0], [14, 14], [0, 14]], "holes": [[[2, 2], [12, 2], [12, 12], [2, 12]]]}
BASE = {"radius": 1, "obstacles": [RING, [[20, 0], [23, 0], [21.5, 2.5]]],
        "starts": [[5, 5], [-4, -4]], "goals": [[9, "28/3"], [18, 18]], "name": "ring",
        "source": {"format": "test", "rows": [1, 2]}}


def test_json_round_trip_keeps_holes_and_source():
    inst = load_instance(BASE)
    assert inst.to_json()["obstacles"][0] == RING
    assert inst.to_json()["source"] == BASE["source"]
    assert load_instance(inst.to_json()) == inst
    # every consumer sees simple pieces whose shapes are the ring (twice: one cut up, one down) and the triangle
    assert [inst.shape_of(k) for k in range(len(inst.obstacles))] == [0, 0, 1]


def test_geojson_both_ways_exact():
    inst = load_instance(BASE)
    gj = inst.to_geojson()
    assert gj["features"][2]["geometry"] == {"type": "MultiPoint", "coordinates": [[5, 5], [-4, -4]]}
    back = Instance.from_geojson(json.dumps(gj))
    assert back.goals == inst.goals and back.goals[0][1] == mpq(28, 3)
    assert back.to_json()["obstacles"] == inst.to_json()["obstacles"]


def test_geo_interface_is_read_by_shapely():
    inst = load_instance(BASE)
    ring = shapely.geometry.shape(inst.__geo_interface__["features"][0]["geometry"])
    assert ring.area == 14 * 14 - 10 * 10
    obstacles, starts, goals = inst.to_shapely()
    assert shapely.union_all(obstacles.geoms).area == 96 + 3 * 2.5 / 2
    assert [(p.x, p.y) for p in starts.geoms] == [(5, 5), (-4, -4)]
    again = Instance.from_shapely(list(obstacles.geoms), starts, list(goals.geoms))
    assert again.obstacles == inst.obstacles  # integer and dyadic coordinates survive the doubles
    assert Instance.from_shapely(obstacles, starts, goals).obstacles == inst.obstacles  # a MultiPolygon
    assert Instance.from_shapely(obstacles.geoms[1], starts, goals).obstacles == inst.obstacles[2:]  # a Polygon


def test_wkt_exact_and_points_from_multipoint():
    inst = Instance.from_wkt("POLYGON ((0 0, 14 0, 14 14, 0 14, 0 0), (2 2, 12 2, 12 12, 2 12, 2 2))",
                             "MULTIPOINT ((5 5), (-4 -4))", "MULTIPOINT (9 9.1, 18 18)")
    assert inst.goals[0] == (mpq(9), mpq(91, 10))  # from the text, not the double 9.1
    assert inst.to_json()["obstacles"] == [RING]
    one = Instance.from_wkt("POLYGON ((0 0, 0.1 0, 0 0.3, 0 0))", "POINT (5 5)", [(9, 9)])
    assert one.obstacles[0][1] == (mpq(1, 10), mpq(0)) and one.starts == [(mpq(5), mpq(5))]


@pytest.mark.parametrize("wkt", ["POLYGON Z ((0 0 1, 1 0 1, 1 1 1, 0 0 1))",
                                 "POLYGON M ((0 0 1, 1 0 1, 1 1 1, 0 0 1))",
                                 "POLYGON ZM ((0 0 1 2, 1 0 1 2, 1 1 1 2, 0 0 1 2))",
                                 "POLYGON ((0 0 1, 1 0 1, 1 1 1, 0 0 1))",
                                 "MULTIPOLYGON Z (((0 0 1, 1 0 1, 1 1 1, 0 0 1)))",
                                 "POLYGON ((0 0, 1 0, 1 nan, 0 0))",
                                 "POLYGON ((0 0, 1 0, 1 1))",
                                 "LINESTRING (0 0, 1 1)"])
def test_wkt_rejected(wkt):
    with pytest.raises(MalformedInput):
        Instance.from_wkt(wkt, [], [])


def test_z_points_and_shapely_z_rejected():
    with pytest.raises(MalformedInput, match="Z or M"):
        Instance.from_wkt("POLYGON ((0 0, 1 0, 1 1, 0 0))", "POINT Z (5 5 5)", [])
    with pytest.raises(MalformedInput, match="Z or M"):
        Instance.from_shapely([shapely.Polygon([(0, 0, 1), (1, 0, 1), (1, 1, 1)])], [], [])


def test_geojson_with_z_exits_2(tmp_path, capsys):
    gj = load_instance(BASE).to_geojson()
    gj["features"][0]["geometry"]["coordinates"][0][1] = [14, 0, 7]
    path = tmp_path / "scene.geojson"
    path.write_text(json.dumps(gj))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert "features[0]" in err and "planar" in err and "Traceback" not in err


def test_geojson_file_is_an_instance_for_every_command(tmp_path, capsys):
    path = tmp_path / "scene.geojson"
    path.write_text(json.dumps(load_instance(BASE).to_geojson()))
    assert main(["validate", str(path)]) == 0


@pytest.mark.parametrize("entry,what", [
    ({"shell": [[0, 0], [4, 0], [4, 4]], "holes": [[[1, 1], [5, 1], [2, 2]]]}, "holes[0]"),
    ({"shell": [[0, 0], [4, 0], [4, 4]], "hole": []}, "unknown field 'hole'"),
    ({"holes": []}, "needs a 'shell'"),
    ({"shell": [[0, 0], [4, 0]]}, "at least 3 vertices"),
])
def test_bad_polygon_with_holes_exit_2(tmp_path, capsys, entry, what):
    path = tmp_path / "inst.json"
    path.write_text(json.dumps({"obstacles": [entry], "starts": [], "goals": []}))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert "obstacles[0]" in err and what in err and "Traceback" not in err
