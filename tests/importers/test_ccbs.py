"""CCBS import: grid cells become the MovingAI importer's exact obstacles, agents stand at cell centres (roadmap
nodes at their exact coordinates), times are the exact running sums of the durations as printed, a section whose
start is its goal is a wait, agents are labeled; the radius comes from the config (else --radius) and says so;
logs that are no solution, malformed XML and broken section chains exit 2 naming agent and section.

Ground truth is computed here from the fixture text (hand-written, tests/importers/data/ccbs/README.md) with
Fractions, never by the importer."""

import json
import shutil
from fractions import Fraction as Fr
from pathlib import Path

import pytest

from amapf_verify.cli import main
from amapf_verify.errors import MalformedInput
from amapf_verify.importers import ccbs as C
from amapf_verify.model import load_instance

from .helpers import rasterise

DATA = Path(__file__).parent / "data" / "ccbs"
GRIDS = {"grid4": 2, "grid8": 3, "grid16": 4, "grid32": 5}


def files(name, log=None):
    task = "pass_task" if name.startswith("pass") else f"{name}_task"
    config = "pass_config" if name.startswith("pass") else f"{name}_config"
    return (DATA / f"{name}_map.xml", DATA / f"{task}.xml", DATA / f"{log or name + '_log'}.xml",
            DATA / f"{config}.xml")


def imported(name, **kw):
    m, t, log, cfg = files(name)
    return C.import_ccbs(m, t, log, kw.pop("config", cfg), **kw)


def sections_of(log_path):
    """[(agent, [(start_i, start_j, goal_i, goal_j, duration text)])] read from the fixture by plain parsing."""
    import xml.etree.ElementTree as ET

    root = ET.parse(log_path).getroot()
    out = []
    for agent in root.find("log").findall("agent"):
        secs = [tuple(s.get(k) for k in ("start_i", "start_j", "goal_i", "goal_j", "duration"))
                for s in agent.find("path").findall("section")]
        out.append(secs)
    return out


def grid_rows(map_path):
    import xml.etree.ElementTree as ET

    return [r.text.split() for r in ET.parse(map_path).getroot().find("map").find("grid").findall("row")]


def centre(i, j, height):
    return [Fr(2 * j + 1, 2), Fr(2 * (height - i) - 1, 2)]


def exact(pair):
    return [Fr(str(c)) for c in pair]


def plan_format_ok(plan):
    """The extended timed plan format (/work/notes/HELPERS.md), checked by hand."""
    assert plan["kind"] == "timed" and plan["agents"] == "labeled" and plan["at_goal"] == "stay"
    for m in plan["moves"]:
        assert set(m) == {"agent", "goal", "path", "times"} and m["agent"] == m["goal"]
        pieces = m["path"]["pieces"]
        assert len(m["times"]) == len(pieces) + 1
        times = [Fr(str(t)) for t in m["times"]]
        assert times[0] == 0 and all(a <= b for a, b in zip(times, times[1:]))
        cur = exact(m["path"]["start"])
        for p in pieces:
            (kind, to), = p.items()
            assert kind in ("line", "wait")
            assert (exact(to) == cur) == (kind == "wait")
            cur = exact(to)


# ----- grids -------------------------------------------------------------------------------------------------------
def test_moves_of_each_connectedness_are_ccbs_s_lists():
    # map.cpp's literal lists of (di, dj)
    two = {(0, 1), (1, 0), (-1, 0), (0, -1)}
    three = two | {(1, 1), (1, -1), (-1, -1), (-1, 1)}
    four = three | {(1, 2), (2, 1), (2, -1), (1, -2), (-1, -2), (-2, -1), (-2, 1), (-1, 2)}
    five = four | {(1, 3), (2, 3), (3, 2), (3, 1), (3, -1), (3, -2), (2, -3), (1, -3),
                   (-1, -3), (-2, -3), (-3, -2), (-3, -1), (-3, 1), (-3, 2), (-2, 3), (-1, 3)}
    assert [set(C.grid_moves(c)) for c in (2, 3, 4, 5)] == [two, three, four, five]
    assert [len(C.grid_moves(c)) for c in (2, 3, 4, 5)] == [4, 8, 16, 32]


@pytest.mark.parametrize("name", sorted(GRIDS))
def test_grid_cells_become_the_exact_obstacles_and_agents_their_centres(name):
    m, t, log, _ = files(name)
    rows = grid_rows(m)
    h, w = len(rows), len(rows[0])
    out = imported(name)
    inst = out.instance
    blocked = {(j, i) for i, row in enumerate(rows) for j, c in enumerate(row) if c == "1"}  # (x = column, y = row)
    assert rasterise(inst["obstacles"], w, h) == blocked
    assert inst["bounds"] == [[0, 0], [w, h]]
    assert inst["source"]["connectedness"] == GRIDS[name] and inst["source"]["kind"] == "grid"
    import xml.etree.ElementTree as ET

    agents = ET.parse(t).getroot().findall("agent")
    assert [exact(p) for p in inst["starts"]] == [centre(int(a.get("start_i")), int(a.get("start_j")), h)
                                                  for a in agents]
    assert [exact(p) for p in inst["goals"]] == [centre(int(a.get("goal_i")), int(a.get("goal_j")), h)
                                                 for a in agents]
    load_instance(inst)  # the instance reader takes it


@pytest.mark.parametrize("name", sorted(GRIDS) + ["roadmap", "pass_overlap", "pass_touch"])
def test_times_are_the_exact_running_sums_of_the_printed_durations(name):
    out = imported(name)
    plan_format_ok(out.plan)
    for move, secs in zip(out.plan["moves"], sections_of(files(name)[2])):
        sums, t = [Fr(0)], Fr(0)
        for *_, d in secs:
            t += Fr(d)  # Fraction reads the decimal text exactly
            sums.append(t)
        assert [Fr(str(x)) for x in move["times"]] == sums
    assert json.loads(json.dumps(out.plan)) == out.plan  # plain JSON: every non-integer number is exact text


@pytest.mark.parametrize("name", sorted(GRIDS))
def test_grid_sections_become_lines_to_cell_centres_and_waits(name):
    h = len(grid_rows(files(name)[0]))
    out = imported(name)
    for move, secs in zip(out.plan["moves"], sections_of(files(name)[2])):
        assert len(move["path"]["pieces"]) == len(secs)
        for piece, (si, sj, gi, gj, _) in zip(move["path"]["pieces"], secs):
            (kind, to), = piece.items()
            assert kind == ("wait" if (si, sj) == (gi, gj) else "line")
            assert exact(to) == centre(int(gi), int(gj), h)


def test_waits_and_an_agent_without_sections():
    plan = imported("grid4").plan
    kinds = [[next(iter(p)) for p in m["path"]["pieces"]] for m in plan["moves"]]
    assert kinds[1] == ["line", "wait", "line", "line"]   # a wait halfway
    assert kinds[2] == ["wait", "line", "line", "line"]   # a wait at the start
    assert kinds[3] == [] and plan["moves"][3]["times"] == [0]   # start = goal: no section, stands (and stays)


# ----- roadmaps ----------------------------------------------------------------------------------------------------
def test_roadmap_nodes_at_their_exact_coordinates_not_the_printed_doubles():
    out = imported("roadmap")
    inst = out.instance
    assert inst["obstacles"] == [] and "bounds" not in inst and inst["source"]["kind"] == "roadmap"
    assert inst["source"]["nodes"] == 5 and inst["source"]["edges"] == 16
    nodes = [[Fr("0.1"), Fr("0.1")], [Fr("4.1"), Fr("0.1")], [Fr("4.1"), Fr("3.1")], [Fr("0.1"), Fr("3.1")],
             [Fr("2.1"), Fr("1.6")]]
    assert [exact(p) for p in inst["starts"]] == [nodes[0], nodes[3], nodes[2]]
    assert [exact(p) for p in inst["goals"]] == [nodes[2], nodes[4], nodes[0]]
    a0, a1, a2 = out.plan["moves"]
    assert [exact(next(iter(p.values()))) for p in a0["path"]["pieces"]] == [nodes[1], nodes[2]]
    assert [next(iter(p)) for p in a2["path"]["pieces"]] == ["line", "wait", "line"]
    assert exact(a1["path"]["pieces"][0]["line"]) == nodes[4]


def test_a_roadmap_section_off_the_graph_exits_2(tmp_path):
    m, t, log, cfg = files("roadmap")
    # agent 1 jumps from node 3 straight to node 1: there is no edge n3 → n1
    text = log.read_text().replace('goal_i="2.1000000000000001" goal_j="1.6000000000000001"',
                                   'goal_i="4.0999999999999996" goal_j="0.10000000000000001"')
    bad = tmp_path / "log.xml"
    bad.write_text(text)
    with pytest.raises(MalformedInput, match="no neighbour of node 3") as exc:
        C.import_ccbs(m, t, bad, cfg)
    assert exc.value.where.endswith("agent 1, section 0")


def test_roadmap_node_ids_must_be_in_order(tmp_path):
    m = tmp_path / "map.xml"
    m.write_text(files("roadmap")[0].read_text().replace('id="n1"', 'id="n9"'))
    with pytest.raises(MalformedInput, match="must have id 'n1'"):
        C.read_map(m)


# ----- the radius --------------------------------------------------------------------------------------------------
def test_radius_from_the_config_and_it_says_so():
    out = imported("grid8")
    assert out.instance["radius"] == out.plan["radius"] == "0.3"
    assert out.radius_source == "agent_size 0.3 of grid8_config.xml" == out.instance["source"]["radius_from"]


def test_radius_from_the_flag_without_a_config():
    out = imported("grid4", config=None, radius=Fr(1, 4))
    assert out.radius_source == "--radius" and out.instance["radius"] == "0.25"
    assert out.instance["source"]["connectedness"] == 2  # CCBS's default without a config
    assert out.instance["source"]["timelimit"] == "30 (CCBS's default)"


def test_knight_moves_without_a_config_are_jumps():
    m, t, log, _ = files("grid16")
    with pytest.raises(MalformedInput, match="not adjacent in the 4-connected grid"):
        C.import_ccbs(m, t, log, None, radius=Fr(1, 4))


def test_radius_missing_or_contradicted_exits_2(tmp_path):
    m, t, log, cfg = files("grid4")
    with pytest.raises(MalformedInput, match="give the agent radius with --radius"):
        C.import_ccbs(m, t, log, None)
    with pytest.raises(MalformedInput, match="disagree"):
        C.import_ccbs(m, t, log, cfg, radius=Fr(1, 4))
    assert C.import_ccbs(m, t, log, cfg, radius=Fr(1, 2)).radius_source.startswith("agent_size 0.5")
    no_size = tmp_path / "config.xml"
    no_size.write_text(cfg.read_text().replace("<agent_size>0.5</agent_size>", ""))
    with pytest.raises(MalformedInput, match="the config has no <agent_size>"):
        C.import_ccbs(m, t, log, no_size)
    assert C.import_ccbs(m, t, log, no_size, radius=Fr(1, 2)).radius_source == "--radius"
    too_big = tmp_path / "big.xml"
    too_big.write_text(cfg.read_text().replace("<agent_size>0.5</agent_size>", "<agent_size>0.6</agent_size>"))
    with pytest.raises(MalformedInput, match=r"outside \(0, 0.5\]"):
        C.import_ccbs(m, t, log, too_big)
    with pytest.raises(MalformedInput, match=r"\(0, 1/2\]"):
        C.import_ccbs(m, t, log, None, radius=Fr(3, 4))


def test_the_radius_is_the_decimal_written_not_its_double(tmp_path):
    # √2/4 printed with 17 digits is 0.35355339059327379, which exceeds √2/4: the instance keeps that decimal
    m, t, log, cfg = files("grid8")
    c = tmp_path / "c.xml"
    c.write_text(cfg.read_text().replace("<agent_size>0.3</agent_size>",
                                         "<agent_size>0.35355339059327379</agent_size>"))
    out = C.import_ccbs(m, t, log, c)
    r = Fr(out.instance["radius"])
    assert r == Fr("0.35355339059327379") and r * r > Fr(1, 8)


# ----- not a solution, timeouts --------------------------------------------------------------------------------------
def _edited(tmp_path, name, old, new, which=2):
    paths = list(files(name))
    text = paths[which].read_text()
    assert old in text
    bad = tmp_path / paths[which].name
    bad.write_text(text.replace(old, new, 1))
    paths[which] = bad
    return paths


def test_a_log_without_log_section_is_no_solution():
    m, t, _, cfg = files("grid4")
    with pytest.raises(MalformedInput, match="no <log> section: this is not a CCBS solution"):
        C.import_ccbs(m, t, t, cfg)


def test_flowtime_minus_one_is_no_solution(tmp_path):
    paths = _edited(tmp_path, "grid4", 'flowtime="12.5"', 'flowtime="-1"')
    with pytest.raises(MalformedInput, match="flowtime −1: CCBS found no solution"):
        C.import_ccbs(*paths)


def test_a_time_at_or_over_the_limit_warns_and_imports(tmp_path):
    paths = _edited(tmp_path, "grid4", 'time="0.00012081"', 'time="30.000418"')
    out = C.import_ccbs(*paths)
    assert len(out.warnings) == 1 and "at or over its time limit 30 s" in out.warnings[0]
    assert out.instance["source"]["timed_out"] is True
    assert imported("grid4").warnings == [] and imported("grid4").instance["source"]["timed_out"] is False


def test_no_time_limit_never_warns(tmp_path):
    m, t, log, _ = _edited(tmp_path, "grid4", 'time="0.00012081"', 'time="3000"')
    cfg = _edited(tmp_path, "grid4", "<timelimit>30</timelimit>", "<timelimit>-1</timelimit>", which=3)[3]
    out = C.import_ccbs(m, t, log, cfg)
    assert out.warnings == [] and out.instance["source"]["timed_out"] is False


# ----- malformed ---------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("old, new, message, where", [
    ('<section number="2" start_i="2" start_j="1"', '<section number="2" start_i="2" start_j="0"',
     r"starts at cell \(2, 0\), but the agent is at \(2, 1\)", "agent 1, section 2"),
    ('start_i="3" start_j="3" goal_i="3" goal_j="4"', 'start_i="3" start_j="3" goal_i="2" goal_j="4"',
     r"jumps from cell \(3, 3\) to \(2, 4\), not adjacent in the 4-connected grid", "agent 0, section 3"),
    ('goal_i="0" goal_j="3" duration', 'goal_i="0" goal_j="5" duration',
     r"goal cell \(0, 5\) is off the 4×5 map", "agent 2, section 3"),
    ('start_i="0" start_j="1" goal_i="0" goal_j="2" duration="1"',
     'start_i="0" start_j="1" goal_i="0" goal_j="2" duration="x"', "duration", "agent 2, section 2"),
    ('<section number="1" start_i="2"', '<section number="4" start_i="2"', "expected 1", "agent 1, section 1"),
])
def test_broken_sections_exit_2_naming_agent_and_section(tmp_path, old, new, message, where):
    paths = _edited(tmp_path, "grid4", old, new)
    with pytest.raises(MalformedInput, match=message) as exc:
        C.import_ccbs(*paths)
    assert exc.value.where.endswith(where)


def test_malformed_xml_names_line_and_column(tmp_path):
    paths = _edited(tmp_path, "grid4", "</path>\n        </agent>", "</agent>")
    with pytest.raises(MalformedInput, match="malformed XML: mismatched tag") as exc:
        C.import_ccbs(*paths)
    assert ", line " in exc.value.where and ", column " in exc.value.where


def test_entity_declarations_are_refused(tmp_path):
    bomb = tmp_path / "map.xml"
    bomb.write_text('<?xml version="1.0"?>\n<!DOCTYPE root [<!ENTITY a "0 0 0 0 0">]>\n'
                    "<root><map><width>5</width><height>1</height><grid><row>&a;</row></grid></map></root>\n")
    with pytest.raises(MalformedInput, match="refused XML"):
        C.read_map(bomb)


def test_a_log_of_another_task_exits_2(tmp_path):
    m, t, log, cfg = files("grid4")
    other = tmp_path / "task.xml"
    other.write_text(t.read_text().replace('goal_i="0" goal_j="3"', 'goal_i="1" goal_j="3"'))
    with pytest.raises(MalformedInput, match="written for another task: its agent 2 differs"):
        C.import_ccbs(m, other, log, cfg)


@pytest.mark.parametrize("old, new, message", [
    ("<row>0 0 0 0 1</row>", "<row>0 0 0 1</row>", "4 cells, <width> says 5"),
    ("<row>0 0 0 0 1</row>", "<row>0 0 0 2 1</row>", "cell 3 is '2'"),
    ("<height>4</height>", "<height>3</height>", "the grid has 4 rows, <height> says 3"),
])
def test_malformed_grids_exit_2(tmp_path, old, new, message):
    paths = _edited(tmp_path, "grid4", old, new, which=0)
    with pytest.raises(MalformedInput, match=message):
        C.import_ccbs(*paths)


def test_a_start_on_a_blocked_cell_exits_2(tmp_path):
    m, t, log, cfg = files("grid4")
    bad = tmp_path / "map.xml"
    bad.write_text(m.read_text().replace("<row>0 0 0 0 0</row>\n            <row>0 1 1", "<row>1 0 0 0 0</row>\n"
                                         "            <row>0 1 1"))
    with pytest.raises(MalformedInput, match=r"start cell \(0, 0\) is blocked"):
        C.import_ccbs(bad, t, log, cfg)


# ----- the command -------------------------------------------------------------------------------------------------
def test_cli_writes_instance_and_plan_and_says_where_the_radius_came_from(tmp_path, capsys):
    m, t, log, cfg = files("grid16")
    inst, plan = tmp_path / "run.json", tmp_path / "run.plan.json"
    assert main(["import", "ccbs", str(m), str(t), str(log), "--config", str(cfg), "-o", str(inst),
                 "--plan", str(plan)]) == 0
    said = capsys.readouterr().out
    assert "16-connected" in said and "radius 0.25 from agent_size 0.25 of grid16_config.xml" in said
    assert "1 waits" in said
    assert json.loads(inst.read_text())["source"]["format"] == "ccbs"
    assert json.loads(plan.read_text())["agents"] == "labeled"


def test_cli_exit_2_writes_nothing(tmp_path, capsys):
    m, t, _, cfg = files("grid4")
    inst, plan = tmp_path / "run.json", tmp_path / "run.plan.json"
    assert main(["import", "ccbs", str(m), str(t), str(t), "--config", str(cfg), "-o", str(inst),
                 "--plan", str(plan)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no <log> section" in err
    assert not inst.exists() and not plan.exists()


def test_cli_timeout_warning_on_stderr(tmp_path, capsys):
    m, t, log, cfg = _edited(tmp_path, "grid4", 'time="0.00012081"', 'time="45.2"')
    assert main(["import", "ccbs", str(m), str(t), str(log), "--config", str(cfg), "-o", str(tmp_path / "i.json"),
                 "--plan", str(tmp_path / "p.json")]) == 0
    assert "warning:" in capsys.readouterr().err


def test_fixtures_are_self_consistent():
    # every fixture log repeats its task, as CCBS writes it (guards the hand-written files themselves)
    for name in list(GRIDS) + ["roadmap", "pass_overlap", "pass_touch"]:
        m, t, log, _ = files(name)
        assert shutil.os.path.exists(m) and shutil.os.path.exists(log)
        roadmap = name == "roadmap" or name.startswith("pass")
        assert C.read_log(log, roadmap).agents == C.read_task(t, roadmap)


@pytest.mark.parametrize("name", sorted(GRIDS) + ["roadmap", "pass_overlap"])
def test_plans_match_the_published_plan_schema(name):
    import jsonschema  # a test dependency (pyproject's [test] extra)

    schema = json.loads((Path(__file__).parents[2] / "docs" / "schema" / "plan.schema.json").read_text())
    jsonschema.validate(imported(name).plan, schema)


def test_cli_refuses_one_file_for_instance_and_plan(tmp_path, capsys):
    m, t, log, cfg = files("grid4")
    same = tmp_path / "run.json"
    assert main(["import", "ccbs", str(m), str(t), str(log), "--config", str(cfg), "-o", str(same),
                 "--plan", str(same)]) == 2
    assert "is also given as --output" in capsys.readouterr().err and not same.exists()  # the output gate
