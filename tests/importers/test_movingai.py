"""MovingAI import: cells become unit squares with y up, blocked cells merge exactly (holes included), agents from
.scen rows in order with skips counted, reproducible draws, the default radius valid everywhere (ground truth: the
exact validator), and one-line exit-2 errors for malformed maps and scenarios."""

import json
from collections import deque
from fractions import Fraction as Fr

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from amapf_verify.cli import main
from amapf_verify.errors import MalformedInput
from amapf_verify.importers import movingai as M
from amapf_verify.model import Instance, validate

from .helpers import CORNERS, POCKET, blocked_cells_of, rasterise, ring_contains


def rings(obstacles):
    for o in obstacles:
        if isinstance(o, list):
            yield o, +1
        else:
            yield o["shell"], +1
            for h in o["holes"]:
                yield h, -1


def signed_area2(ring) -> int:
    return sum(ax * by - bx * ay for (ax, ay), (bx, by) in zip(ring, ring[1:] + ring[:1]))


def four_components(free: set) -> dict:
    label, comp = {}, 0
    for cell in sorted(free):
        if cell in label:
            continue
        comp += 1
        todo = deque([cell])
        label[cell] = comp
        while todo:
            x, y = todo.popleft()
            for n in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if n in free and n not in label:
                    label[n] = comp
                    todo.append(n)
    return label


def centre_cell(point, height):
    x, y = (Fr(str(c)) for c in point)
    return int(x - Fr(1, 2)), int(height - y - Fr(1, 2))


def write_scen(path, map_name, width, height, rows):
    lines = ["version 1"] + [f"0\t{map_name}\t{width}\t{height}\t{sx}\t{sy}\t{gx}\t{gy}\t1.5"
                             for sx, sy, gx, gy in rows]
    path.write_text("\n".join(lines) + "\n")
    return path


def free_centres_instance(path, radius):
    """Every free-cell centre of the map as a start or a goal (an even number of them)."""
    grid = M.read_map(path)
    obj = M.import_movingai(path, agents=1, radius=radius)
    free = [(x, y) for y in range(grid.height) for x in range(grid.width) if grid.is_free(x, y)]
    free = free[: len(free) // 2 * 2]
    pts = [[str(c) for c in grid.centre(x, y)] for x, y in free]
    obj.update(starts=pts[0::2], goals=pts[1::2])
    return grid, free, obj


# ----- geometry -------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("path", [POCKET, CORNERS])
def test_blocked_cells_become_exactly_the_obstacles_with_y_up(path):
    text = path.read_text()
    grid = M.read_map(path)
    obj = M.import_movingai(path, agents=2, seed=1)
    assert obj["bounds"] == [[0, 0], [grid.width, grid.height]]
    assert rasterise(obj["obstacles"], grid.width, grid.height) == blocked_cells_of(text)
    for ring, _ in rings(obj["obstacles"]):
        assert all(isinstance(c, int) for p in ring for c in p)


def test_windows_line_ends_read_the_same():
    text = POCKET.read_text()
    a, b = M.parse_map(text), M.parse_map(text.replace("\n", "\r\n"))
    assert (a.width, a.height) == (b.width, b.height) and (a.blocked == b.blocked).all()


def test_the_cell_square_of_a_named_cell():
    # pocket.map row 1 has a tree at column 6: cell (6, 1) is the square [6, 7] × [8−1−1, 8−1] = [6, 7] × [6, 7]
    obj = M.import_movingai(POCKET, agents=1)
    assert (6, 1) in rasterise(obj["obstacles"], 10, 8)
    ring_with_tree = [o["shell"] for o in obj["obstacles"] if isinstance(o, dict)][0]
    assert [6, 7] in ring_with_tree and [7, 7] in ring_with_tree


def test_enclosed_free_cells_become_a_hole():
    obj = M.import_movingai(POCKET, agents=1)
    with_holes = [o for o in obj["obstacles"] if isinstance(o, dict)]
    assert len(with_holes) == 1 and len(with_holes[0]["holes"]) == 1
    hole = with_holes[0]["holes"][0]
    for x in (3, 4, 5):  # the pocket: row 3, columns 3..5, i.e. [3, 6] × [4, 5]
        assert ring_contains(hole, Fr(2 * x + 1, 2), Fr(9, 2))
    assert sorted(map(tuple, hole)) == [(3, 4), (3, 5), (6, 4), (6, 5)]


@settings(max_examples=40)
@given(st.integers(1, 7).flatmap(lambda w: st.lists(st.text(".@", min_size=w, max_size=w), min_size=1, max_size=7)))
def test_merge_is_exact_on_random_grids(rows):
    text = f"type octile\nheight {len(rows)}\nwidth {len(rows[0])}\nmap\n" + "\n".join(rows) + "\n"
    grid = M.parse_map(text)
    obstacles = [M.obstacle_json(s, h) for s, h in M.merged_obstacles(grid)]
    assert rasterise(obstacles, grid.width, grid.height) == blocked_cells_of(text)
    area = sum(sign * abs(signed_area2(ring)) for ring, sign in rings(obstacles))
    assert area == 2 * len(blocked_cells_of(text))
    for ring, sign in rings(obstacles):
        assert (signed_area2(ring) > 0) == (sign > 0)  # shells counter-clockwise, holes clockwise
        n = len(ring)
        for i in range(n):  # no collinear (or repeated) vertex
            (ax, ay), (bx, by), (cx, cy) = ring[i - 1], ring[i], ring[(i + 1) % n]
            assert (bx - ax) * (cy - by) - (by - ay) * (cx - bx) != 0
    # the instance reader (polygons with holes: rings must not touch) takes every obstacle as written
    inst = Instance.from_json({"obstacles": obstacles, "starts": [], "goals": [],
                               "bounds": [[0, 0], [grid.width, grid.height]]})
    assert len(inst.obstacle_shapes()) == len(obstacles)


def test_a_hole_touching_its_shell_is_cut_open():
    # the free cells (1, 1) and (2, 2) meet only at a corner: as one polygon, the hole would touch the shell there
    text = "type octile\nheight 4\nwidth 4\nmap\n@@@@\n@.@@\n@@.@\n@@@@\n"
    grid = M.parse_map(text)
    obstacles = [M.obstacle_json(s, h) for s, h in M.merged_obstacles(grid)]
    assert rasterise(obstacles, 4, 4) == blocked_cells_of(text)
    assert len(obstacles) >= 2 and all(isinstance(o, list) for o in obstacles)
    Instance.from_json({"obstacles": obstacles, "starts": [], "goals": []})


# ----- agents ---------------------------------------------------------------------------------------------------
def test_scen_rows_in_order_with_skips_counted(tmp_path):
    scen = write_scen(tmp_path / "pocket.scen", "pocket.map", 10, 8, [
        (1, 1, 9, 7),    # row 1: fine
        (1, 1, 7, 1),    # row 2: reuses the start cell of row 1
        (7, 0, 7, 0),    # row 3: start = goal
        (3, 3, 9, 0),    # row 4: from inside the pocket to outside it
        (3, 3, 5, 3),    # row 5: within the pocket
        (0, 7, 9, 6),    # row 6: fine
    ])
    obj = M.import_movingai(POCKET, scen)
    src = obj["source"]
    assert src["rows"] == [1, 5, 6]
    assert src["skipped"] == 3 and src["skipped_by_reason"] == {"reused cell": 2, "unreachable": 1}
    assert src["map"] == "pocket.map" and src["scen"] == "pocket.scen"
    cells = [(centre_cell(s, 8), centre_cell(g, 8)) for s, g in zip(obj["starts"], obj["goals"])]
    assert cells == [((1, 1), (9, 7)), ((3, 3), (5, 3)), ((0, 7), (9, 6))]
    assert obj["starts"][0] == ["3/2", "13/2"]  # cell (1, 1) of a height-8 map: centre (1.5, 8 − 1 − 0.5)
    limited = M.import_movingai(POCKET, scen, agents=2)
    assert limited["source"]["rows"] == [1, 5] and limited["source"]["skipped"] == 3
    with pytest.raises(MalformedInput, match="only 3 of the 6 rows"):
        M.import_movingai(POCKET, scen, agents=4)


def test_random_draws_are_reproducible_separate_and_connected():
    a = M.import_movingai(POCKET, agents=12, seed=5)
    assert a == M.import_movingai(POCKET, agents=12, seed=5)
    assert a["starts"] != M.import_movingai(POCKET, agents=12, seed=6)["starts"]
    grid = M.read_map(POCKET)
    free = {(x, y) for y in range(grid.height) for x in range(grid.width) if grid.is_free(x, y)}
    comp = four_components(free)
    cells = [centre_cell(p, 8) for p in a["starts"] + a["goals"]]
    assert len(set(cells)) == 24 and set(cells) <= free
    for s, g in zip(a["starts"], a["goals"]):
        assert comp[centre_cell(s, 8)] == comp[centre_cell(g, 8)]
    assert a["source"] == {"format": "movingai", "map": "pocket.map", "width": 10, "height": 8, "seed": 5,
                           "agents": 12}


def test_imported_instance_reads_back_and_validates_exactly():
    obj = M.import_movingai(CORNERS, agents=8, seed=2)
    inst = Instance.from_json(json.loads(json.dumps(obj)))
    assert inst.source == obj["source"] and inst.to_json()["source"] == obj["source"]
    assert validate(inst, kernel="exact").valid


# ----- the default radius, and the exact per-cell tests for others (ground truth: the exact validator) ----------
@pytest.mark.parametrize("path", [CORNERS, POCKET])  # diagonal-only blocked neighbours; a hole; the box sides
def test_default_radius_makes_every_free_centre_valid(path):
    _, _, obj = free_centres_instance(path, M.DEFAULT_RADIUS)
    result = validate(obj, kernel="exact")
    assert result.valid, [v.message() for v in result.violations][:3]


@pytest.mark.parametrize("radius", ["1/5", "0.2236", "0.2237", "0.2886", "0.2887", "3/10", "1/2"])
def test_clearance_and_separation_tests_agree_with_the_validator(radius):
    r = Fr(radius)
    grid, free, obj = free_centres_instance(CORNERS, r)
    obj["radius"] = radius
    result = validate(obj, kernel="exact")
    points = free[0::2] + free[1::2]  # validator order: starts, then goals
    n = len(free) // 2

    def cell(label):
        kind, i = label
        return points[i if kind == "start" else n + i]

    unclear = {cell(v.points[0]) for v in result.violations if v.kind in ("clearance", "bounds")}
    clear = M.clear_cells(grid, r)
    assert unclear == {c for c in free if not clear[c[1], c[0]]}
    too_close = {frozenset(map(cell, v.points)) for v in result.violations if v.kind == "separation"}
    offsets = set(M.conflict_offsets(r))
    assert too_close == {frozenset((a, b)) for a in free for b in free
                         if (a[0] - b[0], a[1] - b[1]) in offsets}
    # the thresholds themselves: a wall-adjacent centre is 1/2 from the wall (fails iff 5r² > 1/4), two adjacent
    # centres are 1 apart (fail iff 12r² > 1); the map has both
    assert bool(unclear) == (20 * r * r > 1)
    assert bool(too_close) == (12 * r * r > 1)


# ----- malformed input: exit 2, one line, no output ----------------------------------------------------------------
MAP_HEAD = "type octile\nheight 2\nwidth 3\nmap\n"


@pytest.mark.parametrize("text, message", [
    ("", "starts with"),
    ("type grid\nheight 2\nwidth 3\nmap\n...\n...\n", "line 1: map type must be 'octile'"),
    ("type octile\nheight two\nwidth 3\nmap\n...\n...\n", "line 2: height must be a positive integer"),
    ("type octile\nheight 2\nheight 3\nmap\n...\n...\n", "line 3: expected 'height H' and 'width W'"),
    ("type octile\nheight 2\nwidth 3\nmaps\n...\n...\n", "line 4: expected 'map'"),
    (MAP_HEAD + "...\n", "the map has 1 rows, its header says height 2"),
    (MAP_HEAD + "...\n....\n", "line 6: row 1 has 4 cells"),
    (MAP_HEAD + "...\n.x.\n", "line 6, column 2: unknown map symbol 'x'"),
])
def test_malformed_map_exits_2_with_one_line(tmp_path, capsys, text, message):
    bad = tmp_path / "bad.map"
    bad.write_text(text)
    out = tmp_path / "out.json"
    assert main(["import", "movingai", str(bad), "--agents", "1", "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and str(bad) in err
    assert not out.exists()


@pytest.mark.parametrize("text, message", [
    ("0\tsmall.map\t3\t2\t0\t0\t1\t1\t1.4\n", "line 1: a MovingAI scenario starts with a 'version 1' line"),
    ("version 2\n", "unsupported scenario version '2'"),
    ("version 1\n0\tsmall.map\t3\t2\t0\t0\t1\n", "line 2: a scenario row has 9 fields"),
    ("version 1\n0\tsmall.map\t3\t2\t0\t-1\t1\t1\t1.4\n", "line 2: start_y must be a non-negative integer"),
    ("version 1\n0\tsmall.map\t3\t2\t0\t0\t1\t1\tlong\n", "optimal_length must be a number"),
    ("version 1\n0\tsmall.map\t3\t2\t0\t0\t1\t1\t1\n0\tsmall.map\t4\t2\t0\t0\t1\t1\t1\n",
     "line 3: the row is for a 4×2 map"),
    ("version 1\n0\tsmall.map\t3\t2\t0\t0\t3\t1\t1\n", "goal (3, 1) is outside the 3×2 map"),
    ("version 1\n0\tsmall.map\t3\t2\t0\t0\t1\t0\t1\n", "line 2: goal (1, 0) is a blocked cell"),
])
def test_malformed_scen_exits_2_with_one_line(tmp_path, capsys, text, message):
    small = tmp_path / "small.map"
    small.write_text(MAP_HEAD + ".@.\n...\n")
    bad = tmp_path / "bad.scen"
    bad.write_text(text)
    out = tmp_path / "out.json"
    assert main(["import", "movingai", str(small), str(bad), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and str(bad) in err
    assert not out.exists()


@pytest.mark.parametrize("args, message", [
    (["missing.map", "--agents", "1"], "missing.map: map file not found"),
    ([str(CORNERS)], "give a .scen file or --agents N"),
    ([str(CORNERS), "--agents", "0"], "--agents: must be at least 1"),
    ([str(CORNERS), "--agents", "1", "--radius", "0"], "--radius: the radius must be in (0, 1/2]"),
    ([str(CORNERS), "--agents", "1", "--radius", "0.51"], "the radius must be in (0, 1/2]"),
    ([str(CORNERS), "--agents", "1", "--radius", "one"], "--radius: expected a decimal or p/q"),
])
def test_bad_arguments_exit_2(tmp_path, capsys, args, message):
    out = tmp_path / "out.json"
    assert main(["import", "movingai", *args, "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
    assert not out.exists()


def test_draw_of_too_many_agents_says_how_many_fit(tmp_path, capsys):
    grid = M.read_map(CORNERS)
    comp = four_components({(x, y) for y in range(grid.height) for x in range(grid.width) if grid.is_free(x, y)})
    sizes = [list(comp.values()).count(c) for c in set(comp.values())]
    fit = sum(n // 2 for n in sizes)  # every cell clear at r = 1/5: pairs fill each component but for one cell
    assert main(["import", "movingai", str(CORNERS), "--agents", str(fit + 1), "-o", str(tmp_path / "o.json")]) == 2
    assert f"only {fit} start/goal pairs fit" in capsys.readouterr().err
    assert len(M.import_movingai(CORNERS, agents=fit)["starts"]) == fit


def test_cli_writes_the_instance(tmp_path, capsys):
    out = tmp_path / "corners.json"
    assert main(["import", "movingai", str(CORNERS), "--agents", "3", "--seed", "4", "-o", str(out)]) == 0
    assert "3 agents drawn with seed 4" in capsys.readouterr().out
    assert json.loads(out.read_text()) == json.loads(json.dumps(M.import_movingai(CORNERS, agents=3, seed=4)))
