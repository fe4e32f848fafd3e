"""DiscoPygal scenes (the motion-planning framework of Tel Aviv University's CGL) to instances and back.

A DiscoPygal scene file is the JSON of its ``Scene.to_dict()``::

    {"__class__": "Scene",
     "obstacles": [{"__class__": "ObstaclePolygon", "poly": [[x, y], ...], "data": {...}}, ...],
     "robots": [{"__class__": "RobotDisc", "radius": r, "start": [x, y], "end": [x, y], "data": {...}}, ...],
     "metadata": {...}}

Reading: ``ObstaclePolygon`` obstacles become obstacles, ``RobotDisc`` robots become starts (``start``) and goals
(``end``, in robot order); ``data`` and ``metadata`` are ignored (the metadata is kept in ``source``, a
non-integer number in it as its exact decimal text).  As
DiscoPygal's own reader does, a polygon's repeated points are dropped (the first occurrence kept) and either
orientation is accepted.  ``ObstacleDisc`` obstacles, ``RobotPolygon`` / ``RobotRod`` robots and robots of unequal
radius are malformed here (exit 2): the instances of this toolkit are equal discs among polygons.

Numbers: a JSON number is read as the decimal written (``0.1`` is 1/10), as everywhere in this toolkit.
DiscoPygal itself turns each into the nearest double; the two differ by at most half an ulp, and the verdicts of
amapf-verify are about the scene as written.

Writing (:func:`export_discopygal`): the instance's numbers as exact decimal JSON numbers (a rational without a
finite decimal expansion, such as 1/3, cannot be written as a JSON number and is malformed for this export); a
``bounds`` box becomes four wall rectangles of width 1 framing it (DiscoPygal has no workspace box; outside the
box is obstacle either way); a polygon with holes is split into triangles by shapely's constrained Delaunay
triangulation, which adds no vertex, with each triangle mapped back to the exact vertices and the exact areas
checked to add up.  With a plan, robot k goes from the start to the goal of the plan's k-th move (DiscoPygal's
robots are labelled, so the scene then carries the plan's assignment); without one, start i goes to goal i.
The output has the fields DiscoPygal's ``Scene.from_dict`` requires (``data`` of every object, ``metadata``).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from gmpy2 import mpq

from ..errors import MalformedInput
from ..jsonio import load_exact
from . import finite_decimal, json_number

SUPPORTED_OBSTACLES = ("ObstaclePolygon",)
SUPPORTED_ROBOTS = ("RobotDisc",)
BOUNDS_WALL = 1  # width of the walls that stand for a bounds box


# ----- reading ------------------------------------------------------------------------------------------------
def _number(value, where: str) -> mpq:
    if isinstance(value, bool) or not isinstance(value, (int, type(mpq(0)))):
        raise MalformedInput(f"expected a JSON number, got {_short(value)}", where)
    return mpq(value)


def _point(value, where: str) -> tuple:
    if not isinstance(value, list) or len(value) != 2:
        raise MalformedInput(f"expected a point [x, y], got {_short(value)}", where)
    return _number(value[0], f"{where}[0]"), _number(value[1], f"{where}[1]")


def _short(value) -> str:
    text = json.dumps(value, default=str) if not isinstance(value, str) else repr(value)
    return text if len(text) <= 50 else text[:47] + "..."


def _object(value, where: str, key: str) -> dict:
    if not isinstance(value, dict):
        raise MalformedInput(f"expected a JSON object, got {_short(value)}", where)
    if key not in value:
        raise MalformedInput(f"missing field {key!r}", where)
    return value


def scene_to_instance(scene, where: str = "scene", name: str | None = None) -> dict:
    """Instance JSON for a parsed DiscoPygal scene (numbers already exact, as :func:`load_exact` reads them)."""
    if not isinstance(scene, dict):
        raise MalformedInput("a DiscoPygal scene is a JSON object", where)
    if scene.get("__class__", "Scene") != "Scene":
        raise MalformedInput(f"expected a Scene, got __class__ {_short(scene['__class__'])}", where)
    for key in ("obstacles", "robots"):
        if not isinstance(scene.get(key), list):
            raise MalformedInput(f"missing list {key!r}", where)
    obstacles = []
    for k, ob in enumerate(scene["obstacles"]):
        at = f"{where}: obstacles[{k}]"
        kind = _object(ob, at, "__class__")["__class__"]
        if kind not in SUPPORTED_OBSTACLES:
            raise MalformedInput(f"{kind} obstacles are not supported (only {', '.join(SUPPORTED_OBSTACLES)}: "
                                 f"this toolkit's obstacles are polygons)", at)
        poly = _object(ob, at, "poly")["poly"]
        if not isinstance(poly, list):
            raise MalformedInput("poly must be a list of points", f"{at}.poly")
        pts = []
        for i, p in enumerate(poly):
            q = _point(p, f"{at}.poly[{i}]")
            if q not in pts:  # DiscoPygal's reader drops every repeated point
                pts.append(q)
        if len(pts) < 3:
            raise MalformedInput(f"a polygon needs at least 3 distinct vertices, got {len(pts)}", f"{at}.poly")
        obstacles.append([[json_number(x), json_number(y)] for x, y in pts])
    starts, goals, radii = [], [], []
    for k, rob in enumerate(scene["robots"]):
        at = f"{where}: robots[{k}]"
        kind = _object(rob, at, "__class__")["__class__"]
        if kind not in SUPPORTED_ROBOTS:
            raise MalformedInput(f"{kind} robots are not supported (only {', '.join(SUPPORTED_ROBOTS)})", at)
        for key in ("radius", "start", "end"):
            _object(rob, at, key)
        r = _number(rob["radius"], f"{at}.radius")
        if r <= 0:
            raise MalformedInput(f"radius must be positive, got {json_number(r)}", f"{at}.radius")
        if radii and r != radii[0]:
            raise MalformedInput(f"robots of unequal radius ({json_number(radii[0])} and {json_number(r)}): "
                                 f"this toolkit plans for equal discs", f"{at}.radius")
        radii.append(r)
        starts.append([json_number(c) for c in _point(rob["start"], f"{at}.start")])
        goals.append([json_number(c) for c in _point(rob["end"], f"{at}.end")])
    source = {"format": "discopygal"}
    if name is not None:
        source["scene"] = name
    if isinstance(scene.get("metadata"), dict) and scene["metadata"]:
        source["metadata"] = _plain_metadata(scene["metadata"])
    out = {}
    if name is not None:
        out["name"] = Path(name).stem
    out.update({"radius": json_number(radii[0]) if radii else 1, "obstacles": obstacles, "starts": starts,
                "goals": goals, "source": source})
    return out


def _plain_metadata(value):
    """Metadata with every non-integer number as its exact decimal text: instance JSON is written and re-read by
    every consumer (traces embed the instance), and a decimal there is only carried exactly as text."""
    if isinstance(value, dict):
        return {k: _plain_metadata(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain_metadata(v) for v in value]
    if isinstance(value, type(mpq(0))):
        return int(value) if value.denominator == 1 else str(decimal_literal(value, "metadata"))
    return value


def import_discopygal(path: "str | os.PathLike") -> dict:
    """Instance JSON for a DiscoPygal scene file (see the module docstring)."""
    return scene_to_instance(load_exact(path, "scene file"), str(path), Path(path).name)


# ----- writing ------------------------------------------------------------------------------------------------
class _Literal(str):
    """JSON number text written as it is (the json module can only write binary floats)."""


def decimal_literal(q, where: str) -> _Literal:
    """The exact decimal of a rational with a finite decimal expansion (``3/8`` → ``0.375``, ``2`` → ``2.0``)."""
    text = finite_decimal(q)
    if text is None:
        raise MalformedInput(f"{json_number(mpq(q))} has no finite decimal expansion, and a DiscoPygal scene holds "
                             f"JSON numbers", where)
    return _Literal(text)


def dumps_scene(obj) -> str:
    """One line of JSON, as DiscoPygal's own ``json.dump`` writes it, with exact decimal literals."""
    if isinstance(obj, _Literal):
        return str(obj)
    if isinstance(obj, dict):
        return "{" + ", ".join(f"{json.dumps(k)}: {dumps_scene(v)}" for k, v in obj.items()) + "}"
    if isinstance(obj, (list, tuple)):
        return "[" + ", ".join(dumps_scene(v) for v in obj) + "]"
    return json.dumps(obj, ensure_ascii=False, allow_nan=False, default=str)


def _bounds_walls(bounds) -> list:
    (x0, y0), (x1, y1) = bounds
    w = BOUNDS_WALL
    return [[(x0 - w, y0 - w), (x1 + w, y0 - w), (x1 + w, y0), (x0 - w, y0)],   # below
            [(x0 - w, y1), (x1 + w, y1), (x1 + w, y1 + w), (x0 - w, y1 + w)],   # above
            [(x0 - w, y0), (x0, y0), (x0, y1), (x0 - w, y1)],                   # left
            [(x1, y0), (x1 + w, y0), (x1 + w, y1), (x1, y1)]]                   # right


def _area2(ring) -> mpq:
    return abs(sum(ax * by - bx * ay for (ax, ay), (bx, by) in zip(ring, ring[1:] + ring[:1])))


def split_holes(shell: list, holes: list, where: str) -> list:
    """Triangles (exact vertices of the polygon) whose union is the polygon with holes: shapely's constrained
    Delaunay triangulation adds no vertex, so each float corner maps back to one exact vertex; the exact areas of
    the triangles must add up to the polygon's (a triangulation's triangles do not overlap)."""
    import shapely
    from shapely.geometry import Polygon

    exact_of = {}
    for ring in [shell, *holes]:
        for p in ring:
            key = (float(p[0]), float(p[1]))
            if exact_of.setdefault(key, p) != p:
                raise MalformedInput("two vertices round to the same double; cannot split the holes exactly", where)
    poly = Polygon([tuple(map(float, p)) for p in shell], [[tuple(map(float, p)) for p in h] for h in holes])
    triangles = []
    for tri in shapely.constrained_delaunay_triangles(poly).geoms:
        corners = [exact_of.get(c) for c in list(tri.exterior.coords)[:-1]]
        if any(c is None for c in corners):
            raise MalformedInput("the triangulation of a polygon with holes added a vertex", where)
        if _area2(corners) != 0:
            triangles.append(corners)
    if sum(_area2(t) for t in triangles) != _area2(shell) - sum(_area2(h) for h in holes):
        raise MalformedInput("the triangles of a polygon with holes do not add up to it", where)
    return triangles


def _obstacle_rings(entry, at: str) -> list:
    """An instance obstacle entry (vertex list or ``{"shell", "holes"}``) as simple polygons of exact points."""
    from ..model.instance import exact_point

    if isinstance(entry, dict):
        shell = [exact_point(p, f"{at}.shell[{i}]") for i, p in enumerate(entry.get("shell", []))]
        holes = [[exact_point(p, f"{at}.holes[{j}][{i}]") for i, p in enumerate(h)]
                 for j, h in enumerate(entry.get("holes", []))]
        return split_holes(shell, holes, at) if holes else [shell]
    return [[exact_point(p, f"{at}[{i}]") for i, p in enumerate(entry)]]


def instance_to_scene(instance_json: dict, assignment=None, where: str = "instance") -> dict:
    """A DiscoPygal scene dict (numbers as exact decimal literals) for instance JSON; ``assignment`` a list of
    (start index, goal index) pairs giving the robots in order (default: start i to goal i)."""
    from ..model import Instance

    if not isinstance(instance_json, dict) or not isinstance(instance_json.get("obstacles", []), list):
        raise MalformedInput("an instance is a JSON object with a list of obstacles", where)
    # everything but the obstacles is read by the instance reader; the obstacle entries (polygons with holes
    # included) by _obstacle_rings
    inst = Instance.from_json({**instance_json, "obstacles": []}, where)
    m = len(inst.starts)
    if assignment is None:
        assignment = [(i, i) for i in range(m)]

    def pt(p, at):
        return [decimal_literal(p[0], f"{at}[0]"), decimal_literal(p[1], f"{at}[1]")]

    obstacles = []
    rings = []
    for k, entry in enumerate(instance_json.get("obstacles", [])):
        at = f"{where}: obstacles[{k}]"
        rings += [(ring, at) for ring in _obstacle_rings(entry, at)]
    if inst.bounds is not None:
        rings += [(ring, f"{where}: bounds") for ring in _bounds_walls(inst.bounds)]
    for ring, at in rings:
        obstacles.append({"__class__": "ObstaclePolygon", "poly": [pt(p, at) for p in ring], "data": {}})
    radius = decimal_literal(inst.radius, f"{where}: radius")
    robots = [{"__class__": "RobotDisc", "radius": radius, "start": pt(inst.starts[a], f"{where}: starts[{a}]"),
               "end": pt(inst.goals[g], f"{where}: goals[{g}]"), "data": {}} for a, g in assignment]
    source = inst.source or {}
    metadata = source.get("metadata") if source.get("format") == "discopygal" else None
    if not isinstance(metadata, dict):
        metadata = {"details": f"exported by amapf-verify from {inst.name or 'an instance'}"}
    return {"__class__": "Scene", "obstacles": obstacles, "robots": robots, "metadata": metadata}


def plan_assignment(plan, m: int, where: str) -> list:
    """(agent, goal) of each move of a plan, checked to be a bijection of the instance's m starts and goals."""
    pairs = [(mv.agent, mv.goal) for mv in plan.moves]
    agents, goals = sorted(a for a, _ in pairs), sorted(g for _, g in pairs)
    if agents != list(range(m)) or goals != list(range(m)):
        raise MalformedInput(f"the plan's moves do not take each of the instance's {m} starts to a different goal",
                             where)
    return pairs


def export_discopygal(instance_path, plan_path=None) -> str:
    """The DiscoPygal scene text for an instance file (and a plan file's assignment)."""
    from ..model import load_plan
    from ..numbers import get_kernel

    obj = load_exact(instance_path, "instance file")
    where = str(instance_path)
    assignment = None
    if plan_path is not None:
        from ..model import Instance

        inst = Instance.from_json({**obj, "obstacles": []} if isinstance(obj, dict) else obj, where)
        plan = load_plan(plan_path)
        E = get_kernel("exact")
        if E.cmp(E.num(plan.radius), E.num(inst.radius)) != 0:
            raise MalformedInput(f"the plan is for radius {E.to_str(plan.radius)}, the instance has "
                                 f"{E.to_str(inst.radius)}", str(plan_path))
        assignment = plan_assignment(plan, len(inst.starts), str(plan_path))
    return dumps_scene(instance_to_scene(obj, assignment, where)) + "\n"
