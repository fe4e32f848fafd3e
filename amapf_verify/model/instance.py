"""The problem instance: disc radius, polygonal obstacles, starts, goals and an optional workspace box — exactly.

JSON format (README, "Instance format")::

    {"radius": 1,                                   // optional, default 1; all bounds scale with it
     "obstacles": [[[x, y], [x, y], ...],           // simple polygons, either orientation, or
                   {"shell": [[x, y], ...], "holes": [[[x, y], ...], ...]}, ...],   // polygons with holes
     "starts": [[x, y], ...], "goals": [[x, y], ...],
     "bounds": [[xmin, ymin], [xmax, ymax]],        // optional workspace box; outside it is obstacle
     "source": {...}}                               // optional provenance (importers), carried through unchanged

Obstacles may touch or overlap; the obstacle region is their union.  A polygon with holes is held, for every
consumer of :attr:`Instance.obstacles`, as the union of a few simple polygons cut from it exactly
(:mod:`amapf_verify.geometry.holes`); the shapes as given are kept in :attr:`Instance.shapes` for output.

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
from ..numbers.parse import decimal_to_rational
from .shapes import Point, Shape, _points, _ring, _shape, _short, exact_point, exact_rational  # noqa: F401  (re-exported)

@dataclass(frozen=True)
class Instance:
    """An AMAPF-LA instance with exact rational data.

    ``obstacles`` are simple polygons (vertex lists, either orientation) whose union is the obstacle region — what
    every consumer reads.  ``shapes`` (optional) are the obstacles as given, polygons with holes included;
    ``piece_origin[k]`` is the index in ``shapes`` of the shape that ``obstacles[k]`` was cut from.  Build
    instances with holes through :meth:`from_shapes` (or JSON / GeoJSON / WKT / shapely)."""

    starts: list
    goals: list
    obstacles: list = field(default_factory=list)
    radius: mpq = mpq(1)
    bounds: tuple | None = None
    name: str | None = None
    shapes: tuple | None = None
    piece_origin: tuple | None = None
    source: dict | None = None

    @property
    def m(self) -> int:
        return len(self.starts)

    def obstacle_shapes(self) -> list:
        """The obstacles as given (:class:`Shape` list): ``shapes``, or one hole-free shape per obstacle."""
        if self.shapes is not None:
            return list(self.shapes)
        return [Shape(list(p)) for p in self.obstacles]

    def shape_of(self, k: int) -> int:
        """The index of the given obstacle (shape) that simple piece ``obstacles[k]`` belongs to."""
        return k if self.piece_origin is None else self.piece_origin[k]

    @classmethod
    def from_shapes(cls, shapes, starts, goals, where: str = "instance", **kw) -> "Instance":
        """An instance from :class:`Shape` obstacles (exact coordinates): shapes with holes are checked
        (:func:`~amapf_verify.geometry.holes.rings_defect`, MalformedInput naming the obstacle) and cut into simple
        pieces."""
        from ..geometry.holes import decompose_polygon_with_holes, rings_defect
        from ..numbers import get_kernel

        K = get_kernel("exact")
        shapes = tuple(shapes)
        obstacles, origin = [], []
        for k, shape in enumerate(shapes):
            if not shape.holes:
                obstacles.append(list(shape.shell))
                origin.append(k)
                continue
            bad = rings_defect(K, shape.shell, shape.holes)
            if bad is not None:
                raise MalformedInput(f"{bad[0]}: {bad[1]}", f"{where}: obstacles[{k}]")
            for piece in decompose_polygon_with_holes(K, shape.shell, shape.holes):
                obstacles.append(piece)
                origin.append(k)
        has_holes = any(s.holes for s in shapes)
        return cls(starts=list(starts), goals=list(goals), obstacles=obstacles,
                   shapes=shapes if has_holes else None, piece_origin=tuple(origin) if has_holes else None, **kw)

    # ----- JSON -----------------------------------------------------------------------------------------------
    @classmethod
    def from_json(cls, obj, where: str = "instance") -> "Instance":
        if not isinstance(obj, dict):
            raise MalformedInput("an instance is a JSON object", where)
        known = {"radius", "obstacles", "starts", "goals", "bounds", "name", "source"}
        unknown = sorted(set(obj) - known)
        if "moves" in obj and "starts" not in obj:
            raise MalformedInput("this is a plan (it has 'moves'), not an instance (which has 'starts' and "
                                 "'goals')", where)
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
        shapes = [_shape(poly, f"{where}: obstacles[{k}]") for k, poly in enumerate(raw_obstacles)]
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
        source = obj.get("source")
        if source is not None and not isinstance(source, dict):
            raise MalformedInput("source must be a JSON object", f"{where}: source")
        return cls.from_shapes(shapes, starts, goals, where, radius=radius, bounds=bounds, name=name, source=source)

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
        out["obstacles"] = [{"shell": pts(s.shell), "holes": [pts(h) for h in s.holes]} if s.holes else pts(s.shell)
                            for s in self.obstacle_shapes()]
        out["starts"] = pts(self.starts)
        out["goals"] = pts(self.goals)
        if self.bounds is not None:
            out["bounds"] = pts(self.bounds)
        if self.source is not None:
            out["source"] = self.source
        return out

    # ----- other sources (:mod:`.geo`) -------------------------------------------------------------------------
    @classmethod
    def from_shapely(cls, obstacles, starts, goals, radius=1, bounds=None, name=None) -> "Instance":
        """Obstacles as shapely Polygons/MultiPolygons (holes kept; their double coordinates are taken exactly as
        the binary values they are); starts/goals as a shapely (Multi)Point, a list of Points or (x, y) pairs, or
        POINT/MULTIPOINT WKT text.  Z or M coordinates are rejected."""
        from .geo import points_from_any, shapes_from_shapely

        return cls._from_parts(shapes_from_shapely(obstacles), points_from_any(starts, "starts"),
                               points_from_any(goals, "goals"), radius, bounds, name, "shapely input")

    @classmethod
    def from_wkt(cls, obstacles_wkt: str, starts, goals, radius=1, bounds=None, name=None) -> "Instance":
        """Obstacles from WKT (POLYGON / MULTIPOLYGON / GEOMETRYCOLLECTION of polygons, holes kept), starts/goals
        as for :meth:`from_shapely` (MULTIPOINT WKT text included).  Coordinates are read exactly from the text;
        Z or M coordinates are rejected (MalformedInput)."""
        from .geo import points_from_any, shapes_from_wkt

        return cls._from_parts(shapes_from_wkt(obstacles_wkt), points_from_any(starts, "starts"),
                               points_from_any(goals, "goals"), radius, bounds, name, "WKT input")

    @classmethod
    def _from_parts(cls, shapes, starts, goals, radius, bounds, name, where) -> "Instance":
        obj = {"radius": radius, "obstacles": [], "starts": starts, "goals": goals}
        if bounds is not None:
            obj["bounds"] = [list(bounds[0]), list(bounds[1])]
        if name is not None:
            obj["name"] = name
        base = cls.from_json(obj, where)
        exact_shapes = [Shape(_ring(s.shell, f"{where}: obstacles[{k}]: shell"),
                              [_ring(h, f"{where}: obstacles[{k}]: holes[{i}]") for i, h in enumerate(s.holes)])
                        for k, s in enumerate(shapes)]
        return cls.from_shapes(exact_shapes, base.starts, base.goals, where, radius=base.radius, bounds=base.bounds,
                               name=base.name)

    @classmethod
    def from_geojson(cls, obj, where: str = "GeoJSON") -> "Instance":
        """From a GeoJSON FeatureCollection (dict or text, numbers exact) — layout in :mod:`.geo`."""
        from .geo import instance_from_geojson

        return instance_from_geojson(cls, obj, where)

    def to_geojson(self) -> dict:
        """GeoJSON FeatureCollection with exact numbers (integers, else ``"p/q"`` text)."""
        from .geo import to_geojson

        return to_geojson(self)

    @property
    def __geo_interface__(self) -> dict:
        """The GeoJSON FeatureCollection in doubles (the protocol shapely and GIS tools read)."""
        from .geo import geo_interface

        return geo_interface(self)

    def to_shapely(self):
        """``(obstacles MultiPolygon, starts MultiPoint, goals MultiPoint)`` in doubles, holes kept."""
        from .geo import to_shapely

        return to_shapely(self)


def obstacle_pieces(raw_obstacles, where: str = "instance") -> list:
    """The simple polygons (exact points) of a JSON ``obstacles`` list — vertex lists as they are, polygons with
    holes cut into pieces — for readers of a bare instance JSON object (the union of the pieces is the region)."""
    if not isinstance(raw_obstacles, list):
        raise MalformedInput("obstacles must be a list of polygons", f"{where}: obstacles")
    shapes = [_shape(entry, f"{where}: obstacles[{k}]") for k, entry in enumerate(raw_obstacles)]
    return Instance.from_shapes(shapes, [], [], where).obstacles


def load_instance(source: "str | os.PathLike | dict") -> Instance:
    """Read an instance from a JSON file path, JSON text or an already-parsed dict (exactly): the instance format
    or a GeoJSON FeatureCollection."""
    if isinstance(source, dict):
        return _from_object(source, "instance")
    text = str(source)
    if text.lstrip().startswith("{"):
        return _from_object(loads_exact(text, "<instance text>"), "instance")
    return _from_object(load_exact(source, "instance file"), str(source))


def _from_object(obj, where: str) -> Instance:
    """The instance format, or a GeoJSON FeatureCollection (:meth:`Instance.from_geojson`)."""
    if isinstance(obj, dict) and obj.get("type") == "FeatureCollection":
        return Instance.from_geojson(obj, where)
    return Instance.from_json(obj, where)
