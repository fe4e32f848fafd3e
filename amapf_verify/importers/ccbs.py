"""CCBS (Continuous-time Conflict-Based Search; Andreychuk et al., IJCAI 2019; the reference C++ solver
PathPlanning/Continuous-CBS) maps, tasks and logs as an exact instance and an exact timed plan.

The formats, as CCBS's own ``Examples/`` and sources (``map.cpp``, ``task.cpp``, ``config.cpp``,
``xml_logger.cpp``) define them:

* **Grid map**: ``<root><map><width>W</width><height>H</height><grid><row>0 1 0 …</row> … </grid></map></root>``,
  ``1`` blocked, ``0`` free.  Cell (i, j) is row i from the top, column j.  Here it is the unit square of the
  MovingAI importer's convention (column x = j, row y = i): [j, j+1] × [H−1−i, H−i], and CCBS's agent at (i, j)
  stands at the cell centre (j + 1/2, H − i − 1/2).  CCBS measures distances in cells with the centre at (i, j) and
  the cell the unit square round it; the map here is its mirror image translated, an isometry, so every distance
  is the same.  The blocked cells merge into exact polygons by :func:`.movingai.merged_obstacles`.
* **Roadmap**: GraphML, ``<node id="nK"><data key="…">I,J</data></node>`` and ``<edge source="nA" target="nB">``
  (directed: CCBS adds only A → B).  CCBS numbers nodes in file order and reads an edge's end by dropping the
  first character of its id, so node K must have id ``nK``.  A node is the point (I, J), its text read exactly;
  a roadmap has no obstacles (CCBS checks only agent against agent there).
* **Task**: ``<root><agent start_i= start_j= goal_i= goal_j=/> …</root>`` on grids, ``start_id= goal_id=`` on
  roadmaps.  Agent k is labeled: it must end at goal k.
* **Config** (optional): ``<root><algorithm><agent_size>``, ``<connectedness>`` (2: 4 neighbours, 3: 8, 4: 16,
  5: 32), ``<timelimit>`` (seconds; ≤ 0 is none) …; CCBS's defaults (``const.h``) stand in for a missing tag:
  connectedness 2, timelimit 30, agent size √2/4 — which no decimal states exactly, so without an
  ``agent_size`` the radius must come from ``--radius``.
* **Log**: the task file with a ``<log>`` appended: ``<summary time= flowtime= makespan=/>``, then per agent
  ``<agent number="k"><path duration=…><section number="s" start_i= start_j= goal_i= goal_j= duration=/>…``.
  On grids the section ends are cells (integers); on roadmaps they are the nodes' coordinates as doubles printed
  with 17 significant digits, which name the double exactly: a section end is the neighbour of the current node
  whose coordinates parse to the same doubles (CCBS itself parsed the node text to the nearest double, as Python's
  ``float`` does), and the plan uses that node's exact coordinates.  This float comparison only *identifies* a
  node of the graph; no safety decision is made with it.

The plan: one move per agent, one piece per section — a ``line`` to the section's goal, or a ``wait`` at the
point when its start equals its goal — and times rebuilt exactly: section s starts at the exact sum of the
durations of the sections before it, as the log prints them (``numbers.parse.decimal_to_rational``: the decimal
text, never a double).  Agents start at time 0, stay at their goal after their last section (``"at_goal":
"stay"``, CCBS's assumption) and move at most at speed 1 (CCBS's unit speed).

Not a solution, exit 2: a log without ``<log>``, or with flowtime −1 (CCBS found none).  CCBS writes a
complete-looking log also when it stops at its time limit — the paths of the last search node, conflicts
included — so a summary time at or over the limit is a warning.  Malformed XML, a section that does not start
where the previous one ended, a section between non-adjacent cells (not a move of the connectedness) or to a
non-neighbour node, a cell off the map: exit 2 naming the agent and section.

XML is read with ``defusedxml`` (entity declarations and external references refused: a log is untrusted input).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from gmpy2 import mpq

from ..errors import MalformedInput
from ..numbers.parse import NumberSyntaxError, decimal_to_rational
from . import decimal_number, json_number
from .movingai import Grid, merged_obstacles, obstacle_json

#: CCBS's defaults (const.h) for a missing config tag
DEFAULT_CONNECTEDNESS = 2
DEFAULT_TIMELIMIT = mpq(30)
#: CCBS accepts agent sizes in (0, 1/2] (config.cpp); a disc must fit a one-cell corridor
MAX_RADIUS = mpq(1, 2)


def grid_moves(connectedness: int) -> frozenset:
    """The cell offsets (di, dj) CCBS moves along (map.cpp): 2 — the 4 edge neighbours; 3, 4, 5 — the offsets with
    max(|di|, |dj|) ≤ 1, 2, 3 whose coordinates are coprime (8, 16, 32 moves)."""
    if connectedness == 2:
        return frozenset({(0, 1), (1, 0), (0, -1), (-1, 0)})
    if connectedness not in (3, 4, 5):
        raise ValueError(f"connectedness {connectedness} is not 2..5")
    k = connectedness - 2
    return frozenset((di, dj) for di in range(-k, k + 1) for dj in range(-k, k + 1)
                     if (di, dj) != (0, 0) and math.gcd(di, dj) == 1)


# ----- XML -------------------------------------------------------------------------------------------------------
def read_xml(path, what: str):
    """The root element of an XML file, parsed safely; malformed or refused XML is :class:`MalformedInput`
    naming the file (and the line and column)."""
    from xml.etree.ElementTree import ParseError

    from defusedxml import DefusedXmlException
    from defusedxml.ElementTree import fromstring

    p = Path(path)
    try:
        data = p.read_bytes()
    except FileNotFoundError:
        raise MalformedInput(f"{what} not found", str(p)) from None
    except OSError as exc:
        raise MalformedInput(f"cannot read {what}: {exc.strerror or exc}", str(p)) from None
    try:
        return fromstring(data, forbid_dtd=False, forbid_entities=True, forbid_external=True)
    except ParseError as exc:
        line, column = exc.position
        reason = str(exc).split(":")[0]
        raise MalformedInput(f"malformed XML: {reason}", f"{p}, line {line}, column {column + 1}") from None
    except DefusedXmlException as exc:
        raise MalformedInput(f"refused XML ({type(exc).__name__}): entity declarations and external references are "
                             f"not read", str(p)) from None


def _local(tag) -> str:
    """An element's tag without its namespace (GraphML elements are namespaced)."""
    return tag.rsplit("}", 1)[-1] if isinstance(tag, str) else ""


def _children(element, name: str) -> list:
    return [c for c in element if _local(c.tag).lower() == name]


def _child(element, name: str, where: str, required: bool = True):
    found = _children(element, name)
    if len(found) > 1:
        raise MalformedInput(f"more than one <{name}>", where)
    if not found:
        if required:
            raise MalformedInput(f"no <{name}>", where)
        return None
    return found[0]


def _text(element, where: str) -> str:
    text = (element.text or "").strip()
    if not text:
        raise MalformedInput(f"<{_local(element.tag)}> is empty", where)
    return text


def _decimal(text: str, what: str, where: str) -> mpq:
    try:
        return decimal_to_rational(text)
    except NumberSyntaxError as exc:
        raise MalformedInput(f"{what}: {exc}", where) from None


def _integer(text: str, what: str, where: str) -> int:
    q = _decimal(text, what, where)
    if q.denominator != 1:
        raise MalformedInput(f"{what} must be an integer, got {text!r}", where)
    return int(q)


def _attribute(element, name: str, where: str) -> str:
    value = element.get(name)
    if value is None:
        raise MalformedInput(f"missing attribute {name}", where)
    return value


# ----- maps ------------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Roadmap:
    """A CCBS roadmap: exact node points, the doubles CCBS read them as, and the directed neighbours."""

    name: str
    points: list
    doubles: list
    neighbours: list


def parse_grid(root, where: str, name: str) -> Grid:
    """A CCBS grid map (``<root><map>…``) as a :class:`.movingai.Grid` (``blocked[i, j]``, row i from the top)."""
    m = _child(root, "map", where)
    width = _integer(_text(_child(m, "width", where), where), "width", f"{where}: <width>")
    height = _integer(_text(_child(m, "height", where), where), "height", f"{where}: <height>")
    for key, value in (("width", width), ("height", height)):
        if value < 1:
            raise MalformedInput(f"{key} must be a positive integer, got {value}", f"{where}: <{key}>")
    rows = _children(_child(m, "grid", where), "row")
    if len(rows) != height:
        raise MalformedInput(f"the grid has {len(rows)} rows, <height> says {height}", f"{where}: <grid>")
    blocked = np.zeros((height, width), dtype=bool)
    for i, row in enumerate(rows):
        cells = (row.text or "").split()
        at = f"{where}: <grid> row {i}"
        if len(cells) != width:
            raise MalformedInput(f"{len(cells)} cells, <width> says {width}", at)
        for j, c in enumerate(cells):
            if c not in ("0", "1"):
                raise MalformedInput(f"cell {j} is {c[:10]!r} (0 free, 1 blocked)", at)
            blocked[i, j] = c == "1"
    return Grid(name=name, width=width, height=height, blocked=blocked)


def parse_roadmap(root, where: str, name: str) -> Roadmap:
    """A CCBS GraphML roadmap (nodes in file order, ids ``n0, n1, …``; directed edges)."""
    graph = _child(root, "graph", where)
    points, doubles = [], []
    for k, node in enumerate(_children(graph, "node")):
        at = f"{where}: node {k}"
        if node.get("id") != f"n{k}":
            raise MalformedInput(f"id {node.get('id')!r}: CCBS numbers nodes by their order, so node {k} must have "
                                 f"id 'n{k}'", at)
        data = [c for c in node if _local(c.tag) == "data"]
        if not data:
            raise MalformedInput("no <data> with its coordinates 'I,J'", at)
        parts = (data[0].text or "").strip().split(",")
        if len(parts) != 2:
            raise MalformedInput(f"coordinates must be 'I,J', got {(data[0].text or '').strip()[:40]!r}", at)
        point = tuple(_decimal(t.strip(), "coordinate", at) for t in parts)
        points.append(point)
        doubles.append(tuple(float(t.strip()) for t in parts))
    if not points:
        raise MalformedInput("a roadmap needs nodes", where)
    neighbours = [[] for _ in points]
    for k, edge in enumerate(_children(graph, "edge")):
        at = f"{where}: edge {k}"
        ends = []
        for key in ("source", "target"):
            text = _attribute(edge, key, at)
            if not (text[:1] == "n" and text[1:].isdigit() and int(text[1:]) < len(points)):
                raise MalformedInput(f"{key} {text[:20]!r} is not a node id n0..n{len(points) - 1}", at)
            ends.append(int(text[1:]))
        if ends[1] not in neighbours[ends[0]]:
            neighbours[ends[0]].append(ends[1])
    return Roadmap(name=name, points=points, doubles=doubles, neighbours=neighbours)


def read_map(path):
    """A CCBS map file: a :class:`.movingai.Grid` (root ``<root>``) or a :class:`Roadmap` (GraphML), as CCBS
    tells them apart."""
    root = read_xml(path, "map file")
    if _local(root.tag) == "root":
        return parse_grid(root, str(path), Path(path).name)
    if _local(root.tag) == "graphml":
        return parse_roadmap(root, str(path), Path(path).name)
    raise MalformedInput(f"a CCBS map is <root> (a grid) or <graphml> (a roadmap), got <{_local(root.tag)}>",
                         str(path))


# ----- config and task --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Config:
    """What the importer needs of a CCBS config: each value with its text as written (None: CCBS's default)."""

    agent_size: "mpq | None" = None
    agent_size_text: "str | None" = None
    connectedness: int = DEFAULT_CONNECTEDNESS
    timelimit: "mpq | None" = DEFAULT_TIMELIMIT   # None: no limit (CCBS reads ≤ 0 so)
    timelimit_text: str = "30"


def read_config(path) -> Config:
    where = str(path)
    root = read_xml(path, "config file")
    if _local(root.tag) != "root":
        raise MalformedInput(f"a CCBS config is <root><algorithm>…, got <{_local(root.tag)}>", where)
    alg = _child(root, "algorithm", where)
    values = {}
    size = _child(alg, "agent_size", where, required=False)
    if size is not None:
        text = _text(size, where)
        r = _decimal(text, "agent_size", f"{where}: <agent_size>")
        if not 0 < r <= MAX_RADIUS:
            raise MalformedInput(f"agent_size {text} is outside (0, 0.5] (CCBS would replace it by its default "
                                 f"√2/4)", f"{where}: <agent_size>")
        values.update(agent_size=r, agent_size_text=text)
    conn = _child(alg, "connectedness", where, required=False)
    if conn is not None:
        c = _integer(_text(conn, where), "connectedness", f"{where}: <connectedness>")
        if c not in (2, 3, 4, 5):
            raise MalformedInput(f"connectedness {c} is not 2..5 (CCBS would replace it by its default 2)",
                                 f"{where}: <connectedness>")
        values["connectedness"] = c
    limit = _child(alg, "timelimit", where, required=False)
    if limit is not None:
        text = _text(limit, where)
        t = _decimal(text, "timelimit", f"{where}: <timelimit>")
        values.update(timelimit=t if t > 0 else None, timelimit_text=text)
    return Config(**values)


def _task_agents(root, where: str, roadmap: bool) -> list:
    """The agents of a task (or of a log, which repeats its task): [(start, goal)], cells (i, j) or node ids."""
    keys = ("start_id", "goal_id") if roadmap else ("start_i", "start_j", "goal_i", "goal_j")
    agents = []
    for k, agent in enumerate(_children(root, "agent")):
        at = f"{where}: agent {k}"
        v = [_integer(_attribute(agent, key, at), key, at) for key in keys]
        agents.append((v[0], v[1]) if roadmap else ((v[0], v[1]), (v[2], v[3])))
    return agents


def read_task(path, roadmap: bool) -> list:
    where = str(path)
    root = read_xml(path, "task file")
    if _local(root.tag) != "root":
        raise MalformedInput(f"a CCBS task is <root><agent …/>…, got <{_local(root.tag)}>", where)
    agents = _task_agents(root, where, roadmap)
    if not agents:
        raise MalformedInput("the task has no <agent>", where)
    return agents


# ----- the log ----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Section:
    """One section as written: ends as text pairs (i, j), the exact duration."""

    number: int
    start: tuple
    goal: tuple
    duration: mpq


@dataclass(frozen=True)
class Log:
    agents: list          # as the log repeats its task
    summary: dict         # attribute texts as written: time, flowtime, makespan
    paths: list           # per agent, its sections in order


def read_log(path, roadmap: bool) -> Log:
    where = str(path)
    root = read_xml(path, "log file")
    if _local(root.tag) != "root":
        raise MalformedInput(f"a CCBS log is the task's <root> with a <log> appended, got <{_local(root.tag)}>",
                             where)
    log = _child(root, "log", where, required=False)
    if log is None:
        raise MalformedInput("no <log> section: this is not a CCBS solution (a task file, or CCBS stopped before "
                             "writing one)", where)
    summary_el = _child(log, "summary", f"{where}: <log>")
    summary = {}
    for key in ("time", "flowtime", "makespan"):
        text = _attribute(summary_el, key, f"{where}: <summary>")
        _decimal(text, key, f"{where}: <summary>")
        summary[key] = text
    if _decimal(summary["flowtime"], "flowtime", where) == -1:
        raise MalformedInput("flowtime −1: CCBS found no solution", f"{where}: <summary>")
    paths = []
    for k, agent in enumerate(_children(log, "agent")):
        at = f"{where}: <log> agent {k}"
        if agent.get("number") != str(k):
            raise MalformedInput(f"agent number {agent.get('number')!r}, expected {k} (agents in order)", at)
        path = _child(agent, "path", at)
        sections = []
        for s, sec in enumerate(_children(path, "section")):
            sat = f"{where}: agent {k}, section {s}"
            if sec.get("number") != str(s):
                raise MalformedInput(f"section number {sec.get('number')!r}, expected {s} (sections in order)", sat)
            ends = [_attribute(sec, key, sat) for key in ("start_i", "start_j", "goal_i", "goal_j")]
            for key, text in zip(("start_i", "start_j", "goal_i", "goal_j"), ends):
                _decimal(text, key, sat)
            duration = _decimal(_attribute(sec, "duration", sat), "duration", sat)
            sections.append(Section(s, (ends[0], ends[1]), (ends[2], ends[3]), duration))
        paths.append(sections)
    return Log(agents=_task_agents(root, where, roadmap), summary=summary, paths=paths)


# ----- log → plan -------------------------------------------------------------------------------------------------
def _grid_cell(pair: tuple, grid: Grid, what: str, where: str) -> tuple:
    i, j = (_integer(t, what, where) for t in pair)
    if not (0 <= i < grid.height and 0 <= j < grid.width):
        raise MalformedInput(f"{what} cell ({i}, {j}) is off the {grid.height}×{grid.width} map", where)
    return (i, j)


def _cell_point(cell: tuple, grid: Grid) -> tuple:
    i, j = cell
    return grid.centre(j, i)


def _grid_track(sections, start: tuple, grid: Grid, moves: frozenset, where: str) -> list:
    """[(point, duration)] per section on a grid; the section chain checked (joins, adjacency, on the map)."""
    out, cur = [], start
    for sec in sections:
        at = f"{where}, section {sec.number}"
        a = _grid_cell(sec.start, grid, "start", at)
        b = _grid_cell(sec.goal, grid, "goal", at)
        if a != cur:
            raise MalformedInput(f"starts at cell {a}, but the agent is at {cur} (the sections do not join up)", at)
        step = (b[0] - a[0], b[1] - a[1])
        if step != (0, 0) and step not in moves:
            raise MalformedInput(f"jumps from cell {a} to {b}, not adjacent in the {len(moves)}-connected grid", at)
        out.append((b, sec.duration))
        cur = b
    return out


def _roadmap_track(sections, start: int, roadmap: Roadmap, where: str) -> list:
    """[(node, duration)] per section on a roadmap: each end identified by the doubles it prints (module
    docstring), the start as the current node, the goal among its neighbours (or itself: a wait)."""
    out, cur = [], start
    for sec in sections:
        at = f"{where}, section {sec.number}"
        a = tuple(float(t) for t in sec.start)
        b = tuple(float(t) for t in sec.goal)
        if a != roadmap.doubles[cur]:
            raise MalformedInput(f"starts at ({sec.start[0]}, {sec.start[1]}), but the agent is at node {cur} "
                                 f"{_node_text(roadmap, cur)} (the sections do not join up)", at)
        if b == a:
            nxt = cur
        else:
            found = [n for n in roadmap.neighbours[cur] if roadmap.doubles[n] == b]
            if not found:
                raise MalformedInput(f"goes from node {cur} to ({sec.goal[0]}, {sec.goal[1]}), which is no "
                                     f"neighbour of node {cur} in the roadmap", at)
            nxt = found[0]
        out.append((nxt, sec.duration))
        cur = nxt
    return out


def _node_text(roadmap: Roadmap, n: int) -> str:
    x, y = roadmap.points[n]
    return f"({decimal_number(x)}, {decimal_number(y)})"


def _move_json(agent: int, start_point: tuple, track: list, point_of) -> dict:
    """One agent's move: a line per section that moves, a wait per section that stays; times the exact running
    sums of the durations, from 0."""
    def pt(p):
        return [decimal_number(p[0]), decimal_number(p[1])]

    pieces, times, t, cur = [], [0], mpq(0), start_point
    for where_to, duration in track:
        p = point_of(where_to)
        pieces.append({"wait": pt(p)} if p == cur else {"line": pt(p)})
        t += duration
        times.append(decimal_number(t))
        cur = p
    return {"agent": agent, "goal": agent, "path": {"start": pt(start_point), "pieces": pieces}, "times": times}


@dataclass
class CcbsImport:
    """The result of :func:`import_ccbs`: instance and plan JSON, where the radius came from, and warnings."""

    instance: dict
    plan: dict
    radius_source: str
    warnings: list = field(default_factory=list)


def _radius(config: "Config | None", radius, roadmap: bool, config_path) -> tuple:
    if config is not None and config.agent_size is not None:
        if radius is not None and mpq(radius) != config.agent_size:
            raise MalformedInput(f"the config's agent_size {config.agent_size_text} and --radius "
                                 f"{json_number(mpq(radius))} disagree: give one", "--radius")
        return config.agent_size, f"agent_size {config.agent_size_text} of {Path(config_path).name}"
    if radius is None:
        why = "the config has no <agent_size>" if config is not None else "no --config"
        raise MalformedInput(f"{why}: give the agent radius with --radius (CCBS's built-in default √2/4 is not a "
                             f"decimal, so it cannot be taken as written)", "--radius")
    r = mpq(radius)
    if not r > 0 or (not roadmap and r > MAX_RADIUS):
        raise MalformedInput(f"the radius must be in (0, 1/2] on a grid (CCBS's range), got {json_number(r)}"
                             if not roadmap else f"the radius must be positive, got {json_number(r)}", "--radius")
    return r, "--radius"


def import_ccbs(map_path, task_path, log_path, config_path=None, radius=None) -> CcbsImport:
    """Instance and labeled timed plan JSON for a CCBS run (module docstring); ``radius`` (an exact rational) is
    used when the config gives no ``agent_size``."""
    cmap = read_map(map_path)
    roadmap = isinstance(cmap, Roadmap)
    config = read_config(config_path) if config_path is not None else None
    r, radius_source = _radius(config, radius, roadmap, config_path)
    connectedness = config.connectedness if config is not None else DEFAULT_CONNECTEDNESS
    agents = read_task(task_path, roadmap)
    log = read_log(log_path, roadmap)
    if log.agents and log.agents != agents:
        k = next((k for k, (a, b) in enumerate(zip(log.agents, agents)) if a != b), min(len(agents), len(log.agents)))
        raise MalformedInput(f"the log was written for another task: its agent {k} differs from {task_path}'s",
                             str(log_path))
    if len(log.paths) != len(agents):
        raise MalformedInput(f"the log has paths for {len(log.paths)} agents, the task has {len(agents)}",
                             f"{log_path}: <log>")
    warnings = []
    limit = config.timelimit if config is not None else DEFAULT_TIMELIMIT
    limit_text = config.timelimit_text if config is not None else "30 (CCBS's default)"
    spent = decimal_to_rational(log.summary["time"])
    timed_out = limit is not None and spent >= limit
    if timed_out:
        warnings.append(f"{log_path}: CCBS ran {log.summary['time']} s, at or over its time limit {limit_text} s: it "
                        f"writes the paths of its last search node then, which need not be a solution")

    where = str(log_path)
    moves = []
    if roadmap:
        for k, (s, g) in enumerate(agents):
            for label, n in (("start_id", s), ("goal_id", g)):
                if not 0 <= n < len(cmap.points):
                    raise MalformedInput(f"{label} {n} is not a node 0..{len(cmap.points) - 1}",
                                         f"{task_path}: agent {k}")
            track = _roadmap_track(log.paths[k], s, cmap, f"{where}: agent {k}")
            moves.append(_move_json(k, cmap.points[s], track, lambda n: cmap.points[n]))
        starts = [cmap.points[s] for s, _ in agents]
        goals = [cmap.points[g] for _, g in agents]
        obstacles, bounds = [], None
        source_map = {"kind": "roadmap", "map": cmap.name, "nodes": len(cmap.points),
                      "edges": sum(len(n) for n in cmap.neighbours)}
    else:
        grid, steps = cmap, grid_moves(connectedness)
        for k, (s, g) in enumerate(agents):
            for label, cell in (("start", s), ("goal", g)):
                at = f"{task_path}: agent {k}"
                if not (0 <= cell[0] < grid.height and 0 <= cell[1] < grid.width):
                    raise MalformedInput(f"{label} cell {cell} is off the {grid.height}×{grid.width} map", at)
                if grid.blocked[cell]:
                    raise MalformedInput(f"{label} cell {cell} is blocked", at)
            track = _grid_track(log.paths[k], s, grid, steps, f"{where}: agent {k}")
            moves.append(_move_json(k, _cell_point(s, grid), track, lambda c: _cell_point(c, grid)))
        starts = [_cell_point(s, grid) for s, _ in agents]
        goals = [_cell_point(g, grid) for _, g in agents]
        obstacles = [obstacle_json(shell, holes) for shell, holes in merged_obstacles(grid)]
        bounds = [[0, 0], [grid.width, grid.height]]
        source_map = {"kind": "grid", "map": grid.name, "width": grid.width, "height": grid.height,
                      "connectedness": connectedness}

    def pt(p):
        return [decimal_number(p[0]), decimal_number(p[1])]

    source = {"format": "ccbs", **source_map, "task": Path(task_path).name, "log": Path(log_path).name,
              "config": Path(config_path).name if config_path is not None else None,
              "radius_from": radius_source, "summary": dict(log.summary), "timelimit": limit_text,
              "timed_out": timed_out}
    instance = {"name": f"{Path(cmap.name).stem} ({Path(log_path).stem})", "radius": decimal_number(r),
                "obstacles": obstacles, "starts": [pt(p) for p in starts], "goals": [pt(p) for p in goals]}
    if bounds is not None:
        instance["bounds"] = bounds
    instance["source"] = source
    plan = {"radius": decimal_number(r), "kind": "timed", "algorithm": "ccbs", "agents": "labeled", "at_goal": "stay",
            "moves": moves}
    return CcbsImport(instance=instance, plan=plan, radius_source=radius_source, warnings=warnings)

