"""Tracks import: agent,t,x,y rows become one labeled timed move per agent — a line per later waypoint, a wait at a
repeated point, the times and points exactly as written — and malformed files exit 2 naming the line."""

import json
from fractions import Fraction as Fr

import pytest

from amapf_verify.cli import main
from amapf_verify.errors import MalformedInput
from amapf_verify.importers.tracks import read_tracks, tracks_plan

INSTANCE = {"radius": "1/4", "obstacles": [], "starts": [[0, 0], [3, 0], [0, 3]], "goals": [[1, 0], [3, 1], [0, 3]]}


def exact(pair):
    return [Fr(str(c)) for c in pair]


def test_rows_become_lines_and_waits_with_exact_numbers():
    text = "agent,t,x,y\n0,0,0,0\n1,0,3,0\n0,0.5,0.1,0\n1,1,3,1\n0,1.5,0.1,0\n0,2.5,1,0\n"
    plan = tracks_plan(read_tracks(text, 3), Fr(1, 4))
    assert plan["kind"] == "timed" and plan["agents"] == "labeled" and plan["at_goal"] == "stay"
    assert plan["radius"] == "0.25"
    a0, a1 = plan["moves"]
    assert (a0["agent"], a0["goal"], a1["agent"], a1["goal"]) == (0, 0, 1, 1)
    assert [next(iter(p)) for p in a0["path"]["pieces"]] == ["line", "wait", "line"]
    assert [exact(next(iter(p.values()))) for p in a0["path"]["pieces"]] == [[Fr(1, 10), 0], [Fr(1, 10), 0], [1, 0]]
    assert [Fr(str(t)) for t in a0["times"]] == [0, Fr(1, 2), Fr(3, 2), Fr(5, 2)]
    assert exact(a1["path"]["start"]) == [3, 0] and [Fr(str(t)) for t in a1["times"]] == [0, 1]


def test_columns_in_any_order_and_blank_lines():
    plan = tracks_plan(read_tracks("y, x, t, agent\n\n0,0,0,2\n3,0,4,2\n", 3), 1)
    (m,) = plan["moves"]
    assert m["agent"] == 2 and exact(m["path"]["pieces"][0]["line"]) == [0, 3] and m["times"] == [0, 4]


def test_one_waypoint_is_a_move_without_pieces():
    plan = tracks_plan(read_tracks("agent,t,x,y\n2,0,0,3\n", 3), 1)
    assert plan["moves"] == [{"agent": 2, "goal": 2, "path": {"start": [0, 3], "pieces": []}, "times": [0]}]


@pytest.mark.parametrize("text, message, line", [
    ("agent,time,x,y\n0,0,0,0\n", "header row names the columns", 1),
    ("agent,t,x,y\n0,0,0\n", "3 fields, expected 4", 2),
    ("agent,t,x,y\n3,0,0,0\n", r"agent '3' is not an index 0..2", 2),
    ("agent,t,x,y\n-1,0,0,0\n", r"agent '-1'", 2),
    ("agent,t,x,y\n0,1,0,0\n0,0.5,1,0\n", "agent 0's time 0.5 is before its previous waypoint's 1", 3),
    ("agent,t,x,y\n0,0,nan,0\n", "expected a decimal or p/q", 2),
])
def test_malformed_rows_exit_2_naming_the_line(text, message, line):
    with pytest.raises(MalformedInput, match=message) as exc:
        read_tracks(text, 3, "t.csv")
    assert exc.value.where.startswith(f"t.csv, line {line}")


def test_empty_files_exit_2():
    with pytest.raises(MalformedInput, match="no header row"):
        read_tracks("\n\n", 3)
    with pytest.raises(MalformedInput, match="no waypoints"):
        read_tracks("agent,t,x,y\n", 3)


def test_cli(tmp_path, capsys):
    inst = tmp_path / "i.json"
    inst.write_text(json.dumps(INSTANCE))
    csv = tmp_path / "t.csv"
    csv.write_text("agent,t,x,y\n0,0,0,0\n0,1,1,0\n1,0,3,0\n1,1,3,0\n1,2,3,1\n")
    out = tmp_path / "p.json"
    assert main(["import", "tracks", str(csv), "--instance", str(inst), "-o", str(out)]) == 0
    assert "2 labeled agents, 3 pieces (1 waits), radius 0.25" in capsys.readouterr().out
    assert json.loads(out.read_text())["moves"][1]["path"]["pieces"][0] == {"wait": [3, 0]}
    csv.write_text("agent,t,x,y\n0,0,0,0\n0,-1,1,0\n")
    assert main(["import", "tracks", str(csv), "--instance", str(inst), "-o", str(tmp_path / "q.json")]) == 2
    assert not (tmp_path / "q.json").exists()


def test_tracks_check_end_to_end_labeled(tmp_path, capsys):
    # agent 0 runs (0,0) → (1,0), agent 1 (3,0) → (3,1), agent 2 stands at its goal: ≥ 2 apart, speed ≤ 1
    inst = tmp_path / "i.json"
    inst.write_text(json.dumps(INSTANCE))
    good = "agent,t,x,y\n0,0,0,0\n0,1,1,0\n1,0,3,0\n1,1,3,0\n1,2,3,1\n2,0,0,3\n"
    # 0 and 1 trade goals: squared distance (1.15t − 3)² + (0.25t)² ≥ 0.40 > (2r)² on [0, 4], speeds √10/4 and 2/5
    swapped = "agent,t,x,y\n0,0,0,0\n0,4,3,1\n1,0,3,0\n1,5,1,0\n2,0,0,3\n"
    for text, code in ((good, 0), (swapped, 1)):
        csv, plan = tmp_path / "t.csv", tmp_path / "p.json"
        csv.write_text(text)
        assert main(["import", "tracks", str(csv), "--instance", str(inst), "-o", str(plan)]) == 0
        capsys.readouterr()
        assert main(["check", str(inst), str(plan), "--json"]) == code
        cert = json.loads(capsys.readouterr().out)
        if code:
            assert {"agent_gap", "speed"}.isdisjoint(v["check"] for v in cert["violations"])
            assert cert["violations"]  # each ends on the other's goal: a labeled plan's goal violation
