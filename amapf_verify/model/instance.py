"""The problem instance: disc radius, polygonal obstacles, starts, goals and an optional workspace box — exactly.

JSON format (README, "Instance format")::

    {"radius": 1,                                   // optional, default 1; all bounds scale with it
     "obstacles": [[[x, y], [x, y], ...], ...],     // simple polygons, either orientation
     "starts": [[x, y], ...], "goals": [[x, y], ...],
     "bounds": [[xmin, ymin], [xmax, ymax]]}        // optional workspace box; outside it is obstacle

Every coordinate is held as an exact rational (``gmpy2.mpq``): JSON numbers are read as the decimal written,
strings may hold a decimal or ``p/q``.  Structural problems raise :class:`MalformedInput` naming the place;
geometric well-formedness (simple polygons) and the separation/clearance constraints are checked by
:mod:`amapf_verify.model.validation`.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

from gmpy2 import mpq

from ..errors import MalformedInput
from ..jsonio import load_exact, loads_exact
from ..numbers import exact
from ..numbers.parse import decimal_to_rational, read_exact_rational

Point = tuple  # (mpq, mpq)


def exact_rational(value, where: str) -> mpq:
    """An input coordinate as an exact rational, read by the one number reader of every input (JSON integer,
    exact JSON decimal, or text of the strict number grammar: ``"7/2"``, ``"1e-3"``; ``"4/1/2"`` is refused)."""
    return read_exact_rational(value, where)


def exact_point(value, where: str) -> Point:
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise MalformedInput(f"expected a 2-D point [x, y], got {_short(value)}", where)
    return (exact_rational(value[0], f"{where}[0]"), exact_rational(value[1], f"{where}[1]"))


def _short(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _points(value, where: str) -> list[Point]:
    if not isinstance(value, list):
        raise MalformedInput(f"expected a list of points, got {_short(value)}", where)
    return [exact_point(p, f"{where}[{i}]") for i, p in enumerate(value)]


@dataclass(frozen=True)
class Instance:
    """An AMAPF-LA instance with exact rational data.  ``obstacles`` are vertex lists (either orientation)."""

    starts: list
    goals: list
    obstacles: list = field(default_factory=list)
    radius: mpq = mpq(1)
    bounds: tuple | None = None
    name: str | None = None

    @property
    def m(self) -> int:
        return len(self.starts)

    # ----- JSON -----------------------------------------------------------------------------------------------
    @classmethod
    def from_json(cls, obj, where: str = "instance") -> "Instance":
        if not isinstance(obj, dict):
            raise MalformedInput("an instance is a JSON object", where)
        known = {"radius", "obstacles", "starts", "goals", "bounds", "name"}
        unknown = sorted(set(obj) - known)
        if unknown:
            raise MalformedInput(f"unknown field {unknown[0]!r} (fields: {', '.join(sorted(known))})", where)
        for key in ("starts", "goals"):
            if key not in obj:
                raise MalformedInput(f"missing field {key!r}", where)
        radius = exact_rational(obj.get("radius", 1), f"{where}: radius")
        if radius <= 0:
            raise MalformedInput(f"radius must be positive, got {exact.to_str(radius)}", f"{where}: radius")
        starts = _points(obj["starts"], f"{where}: starts")
        goals = _points(obj["goals"], f"{where}: goals")
        if len(starts) != len(goals):
            raise MalformedInput(f"{len(starts)} starts but {len(goals)} goals (they must be equal)", where)
        raw_obstacles = obj.get("obstacles", [])
        if not isinstance(raw_obstacles, list):
            raise MalformedInput("obstacles must be a list of polygons", f"{where}: obstacles")
        obstacles = []
        for k, poly in enumerate(raw_obstacles):
            pts = _points(poly, f"{where}: obstacles[{k}]")
            if len(pts) >= 2 and pts[0] == pts[-1]:
                pts = pts[:-1]  # accept closed rings (WKT/GeoJSON habit)
            if len(pts) < 3:
                raise MalformedInput(f"a polygon needs at least 3 vertices, got {len(pts)}", f"{where}: obstacles[{k}]")
            obstacles.append(pts)
        bounds = None
        if obj.get("bounds") is not None:
            b = obj["bounds"]
            if not isinstance(b, list) or len(b) != 2:
                raise MalformedInput("bounds must be [[xmin, ymin], [xmax, ymax]]", f"{where}: bounds")
            lo, hi = exact_point(b[0], f"{where}: bounds[0]"), exact_point(b[1], f"{where}: bounds[1]")
            if not (lo[0] < hi[0] and lo[1] < hi[1]):
                raise MalformedInput("bounds must satisfy xmin < xmax and ymin < ymax", f"{where}: bounds")
            bounds = (lo, hi)
        name = obj.get("name")
        if name is not None and not isinstance(name, str):
            raise MalformedInput("name must be a string", f"{where}: name")
        return cls(starts=starts, goals=goals, obstacles=obstacles, radius=radius, bounds=bounds, name=name)

    def to_json(self) -> dict:
        """Exact JSON: integers as JSON integers, other rationals as ``"p/q"`` strings."""

        def num(q):
            return int(q) if q.denominator == 1 else exact.to_str(q)

        def pts(ps):
            return [[num(x), num(y)] for x, y in ps]

        out: dict = {}
        if self.name is not None:
            out["name"] = self.name
        out["radius"] = num(self.radius)
        out["obstacles"] = [pts(p) for p in self.obstacles]
        out["starts"] = pts(self.starts)
        out["goals"] = pts(self.goals)
        if self.bounds is not None:
            out["bounds"] = pts(self.bounds)
        return out

    # ----- other sources --------------------------------------------------------------------------------------
    @classmethod
    def from_shapely(cls, obstacles, starts, goals, radius=1, bounds=None, name=None) -> "Instance":
        """Obstacles as shapely Polygons/MultiPolygons (their float coordinates are taken exactly as the doubles
        they are); starts/goals as points or (x, y) pairs."""
        from shapely.geometry import MultiPolygon, Polygon

        polys = []
        for k, g in enumerate(obstacles):
            parts = list(g.geoms) if isinstance(g, MultiPolygon) else [g]
            for part in parts:
                if not isinstance(part, Polygon):
                    raise MalformedInput(f"expected a Polygon, got {part.geom_type}", f"obstacles[{k}]")
                if len(part.interiors):
                    raise MalformedInput("polygons with holes are not supported: give the hole's complement as "
                                         "separate polygons", f"obstacles[{k}]")
                polys.append([[x, y] for x, y in list(part.exterior.coords)[:-1]])

        def xy(p):
            return [p.x, p.y] if hasattr(p, "x") else list(p)

        obj = {"radius": radius, "obstacles": polys, "starts": [xy(p) for p in starts],
               "goals": [xy(p) for p in goals]}
        if bounds is not None:
            obj["bounds"] = [list(bounds[0]), list(bounds[1])]
        if name is not None:
            obj["name"] = name
        return cls.from_json(obj, "shapely input")

    @classmethod
    def from_wkt(cls, obstacles_wkt: str, starts, goals, radius=1, bounds=None, name=None) -> "Instance":
        """Obstacles from WKT (POLYGON / MULTIPOLYGON / GEOMETRYCOLLECTION of polygons).  The coordinates are read
        exactly from the WKT text: shapely checks the syntax and the ring structure, and the decimal literals of
        the text are re-read as exact rationals in the same order."""
        import re

        import shapely.wkt
        from shapely.errors import ShapelyError

        try:
            geom = shapely.wkt.loads(obstacles_wkt)
        except (ShapelyError, ValueError) as exc:
            raise MalformedInput(f"invalid WKT: {exc}", "obstacles") from None
        literals = re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?", obstacles_wkt)
        values = iter(decimal_to_rational(t) for t in literals)
        polys = []
        geoms = list(getattr(geom, "geoms", [geom]))
        for k, g in enumerate(geoms):
            if g.geom_type != "Polygon":
                raise MalformedInput(f"expected polygons, got {g.geom_type}", f"obstacles[{k}]")
            if len(g.interiors):
                raise MalformedInput("polygons with holes are not supported", f"obstacles[{k}]")
            ring = [[next(values), next(values)] for _ in g.exterior.coords]
            polys.append(ring)
        obj = {"radius": radius, "obstacles": polys, "starts": [list(p) for p in starts],
               "goals": [list(p) for p in goals]}
        if bounds is not None:
            obj["bounds"] = [list(bounds[0]), list(bounds[1])]
        if name is not None:
            obj["name"] = name
        return cls.from_json(obj, "WKT input")


def load_instance(source: "str | os.PathLike | dict") -> Instance:
    """Read an instance from a JSON file path, JSON text or an already-parsed dict (exactly)."""
    if isinstance(source, dict):
        return Instance.from_json(source)
    text = str(source)
    if text.lstrip().startswith("{"):
        return Instance.from_json(loads_exact(text, "<instance text>"))
    return Instance.from_json(load_exact(source, "instance file"), str(source))
