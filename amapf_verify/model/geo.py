"""Instances to and from shapely geometries, WKT and GeoJSON — with exact coordinates wherever the source has them.

* **WKT** is read exactly from the text: shapely checks the syntax and the ring structure, and the decimal
  literals of the text are re-read as exact rationals in the same order.  Z or M coordinates are rejected
  (``POLYGON Z``, ``POLYGON M``, or three numbers per point): this toolkit is planar, and dropping a coordinate
  would silently make a different obstacle.
* **GeoJSON** is read with exact numbers (JSON decimals as written, ``"p/q"`` strings accepted); a position with
  more than two numbers is rejected.  :func:`to_geojson` writes exact numbers (integers, else ``"p/q"`` text, as in
  the instance format); :func:`geo_interface` gives doubles, which is what the ``__geo_interface__`` protocol's
  consumers (shapely, GIS tools) expect.
* **shapely** geometries hold doubles; they are taken as the exact binary values they are.

The GeoJSON layout is one FeatureCollection: a feature per obstacle (``Polygon``, holes as interior rings, or
``MultiPolygon``) with ``"role": "obstacle"``, one ``MultiPoint`` (or ``Point``) feature with ``"role": "starts"``
and one with ``"role": "goals"`` (the points in order), optionally a ``Polygon`` with ``"role": "bounds"`` (an
axis-parallel rectangle); the collection's ``"properties"`` may hold ``radius`` and ``name``.
"""

from __future__ import annotations

import re

from ..errors import MalformedInput
from ..numbers import exact
from ..numbers.parse import NumberSyntaxError, decimal_to_rational

_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_DIMENSION_TAG = re.compile(r"[A-Za-z]\s*(ZM|Z|M)\s*(\(|EMPTY)", re.IGNORECASE)


def _no_z_or_m(geom, where):
    import shapely

    has_m = getattr(shapely, "has_m", None)  # shapely ≥ 2.1
    if shapely.has_z(geom) or (has_m is not None and has_m(geom)):
        raise MalformedInput("geometry has Z or M coordinates; only planar (x, y) coordinates are accepted", where)


# ----- shapely ---------------------------------------------------------------------------------------------
def _polygon_parts(geom, where):
    """The Polygons of a Polygon / MultiPolygon / GeometryCollection of polygons."""
    kind = geom.geom_type
    if kind == "Polygon":
        if geom.is_empty:
            raise MalformedInput("empty polygon", where)
        return [geom]
    if kind in ("MultiPolygon", "GeometryCollection"):
        out = []
        for i, g in enumerate(geom.geoms):
            out += _polygon_parts(g, f"{where}[{i}]")
        return out
    raise MalformedInput(f"expected polygons, got {kind}", where)


def shapes_from_shapely(obstacles, where="obstacles") -> list:
    """:class:`~.instance.Shape` list from shapely Polygons / MultiPolygons (doubles taken exactly)."""
    from .shapes import Shape

    shapes = []
    if hasattr(obstacles, "geom_type"):  # one geometry: a Polygon, or a Multi-/collection of them
        geoms = list(obstacles.geoms) if hasattr(obstacles, "geoms") else [obstacles]
    else:
        geoms = list(obstacles)
    for k, g in enumerate(geoms):
        _no_z_or_m(g, f"{where}[{k}]")
        for part in _polygon_parts(g, f"{where}[{k}]"):
            ring = lambda r: [[exact.rational(float(x)), exact.rational(float(y))] for x, y in list(r.coords)[:-1]]
            shapes.append(Shape(ring(part.exterior), [ring(h) for h in part.interiors]))
    return shapes


def points_from_any(value, where) -> list:
    """Exact (x, y) pairs from a list of pairs / shapely Points, a shapely (Multi)Point, or POINT / MULTIPOINT
    WKT text (read exactly)."""
    if isinstance(value, str):
        geom, numbers = _read_wkt(value, where)
        if geom.geom_type not in ("Point", "MultiPoint"):
            raise MalformedInput(f"expected POINT or MULTIPOINT, got {geom.geom_type}", where)
        n = len(geom.geoms) if geom.geom_type == "MultiPoint" else (0 if geom.is_empty else 1)
        return [[next(numbers), next(numbers)] for _ in range(n)]
    if hasattr(value, "geom_type"):
        _no_z_or_m(value, where)
        if value.geom_type == "Point":
            value = [value]
        elif value.geom_type == "MultiPoint":
            value = list(value.geoms)
        else:
            raise MalformedInput(f"expected points, got {value.geom_type}", where)
    out = []
    for i, p in enumerate(value):
        if hasattr(p, "geom_type"):
            _no_z_or_m(p, f"{where}[{i}]")
            out.append([exact.rational(float(p.x)), exact.rational(float(p.y))])
        else:
            out.append(list(p))
    return out


# ----- WKT -------------------------------------------------------------------------------------------------
def _read_wkt(text, where):
    """(geometry, iterator over the exact coordinates in text order).  Rejects Z/M and any text whose numbers
    are not exactly two per coordinate shapely read."""
    import shapely
    import shapely.wkt
    from shapely.errors import ShapelyError

    if not isinstance(text, str):
        raise MalformedInput(f"expected WKT text, got {type(text).__name__}", where)
    if _DIMENSION_TAG.search(text):
        raise MalformedInput("WKT with Z or M coordinates; only planar (x, y) coordinates are accepted", where)
    import warnings

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # GEOS warns on nan; the count check below rejects it
            geom = shapely.wkt.loads(text)
    except (ShapelyError, ValueError) as exc:
        raise MalformedInput(f"invalid WKT: {exc}", where) from None
    _no_z_or_m(geom, where)
    literals = _NUMBER.findall(text)
    n = int(shapely.get_num_coordinates(geom))
    if len(literals) != 2 * n:
        raise MalformedInput(f"WKT has {len(literals)} numbers for {n} points; only planar (x, y) coordinates are "
                             "accepted, each a finite decimal", where)
    try:
        values = [decimal_to_rational(t) for t in literals]
    except NumberSyntaxError as exc:
        raise MalformedInput(f"invalid WKT number: {exc}", where) from None
    return geom, iter(values)


def shapes_from_wkt(text, where="obstacles") -> list:
    """:class:`~.instance.Shape` list from POLYGON / MULTIPOLYGON / GEOMETRYCOLLECTION WKT, exactly."""
    from .shapes import Shape

    geom, values = _read_wkt(text, where)
    shapes = []
    for k, part in enumerate(_polygon_parts(geom, where)):
        def ring(r):
            return [[next(values), next(values)] for _ in r.coords]

        shell = ring(part.exterior)
        shapes.append(Shape(shell, [ring(h) for h in part.interiors]))
    return shapes


# ----- GeoJSON ---------------------------------------------------------------------------------------------
def _position(value, where):
    if not isinstance(value, list) or len(value) < 2:
        raise MalformedInput(f"expected a position [x, y], got {value!r:.60}", where)
    if len(value) > 2:
        raise MalformedInput(f"position with {len(value)} coordinates; only planar [x, y] positions are accepted "
                             "(Z or M would be dropped)", where)
    return list(value)


def _rings(coords, where):
    if not isinstance(coords, list) or not coords:
        raise MalformedInput("a Polygon needs at least one ring", where)
    return [[_position(p, f"{where}[{i}][{j}]") for j, p in enumerate(ring)] if isinstance(ring, list) else
            _position(ring, f"{where}[{i}]") for i, ring in enumerate(coords)]


def _geometry_shapes(geom, where):
    from .shapes import Shape

    kind = geom.get("type") if isinstance(geom, dict) else None
    coords = geom.get("coordinates") if isinstance(geom, dict) else None
    if kind == "Polygon":
        rings = _rings(coords, f"{where}: coordinates")
        return [Shape(rings[0], rings[1:])]
    if kind == "MultiPolygon":
        if not isinstance(coords, list):
            raise MalformedInput("MultiPolygon coordinates must be a list of polygons", where)
        out = []
        for i, poly in enumerate(coords):
            rings = _rings(poly, f"{where}: coordinates[{i}]")
            out.append(Shape(rings[0], rings[1:]))
        return out
    raise MalformedInput(f"an obstacle geometry must be a Polygon or MultiPolygon, got {kind!r}", where)


def _geometry_points(geom, where):
    kind = geom.get("type") if isinstance(geom, dict) else None
    coords = geom.get("coordinates") if isinstance(geom, dict) else None
    if kind == "Point":
        return [_position(coords, f"{where}: coordinates")]
    if kind == "MultiPoint":
        if not isinstance(coords, list):
            raise MalformedInput("MultiPoint coordinates must be a list of positions", where)
        return [_position(p, f"{where}: coordinates[{i}]") for i, p in enumerate(coords)]
    raise MalformedInput(f"starts/goals must be a Point or MultiPoint, got {kind!r}", where)


def instance_from_geojson(cls, obj, where="GeoJSON"):
    """An instance of ``cls`` (:class:`~.instance.Instance`, whose ``from_geojson`` calls this) from a GeoJSON
    FeatureCollection (see the module docstring)."""
    if isinstance(obj, str):
        from ..jsonio import loads_exact

        obj = loads_exact(obj, where)
    if not isinstance(obj, dict) or obj.get("type") != "FeatureCollection":
        raise MalformedInput("expected a GeoJSON FeatureCollection", where)
    features = obj.get("features")
    if not isinstance(features, list):
        raise MalformedInput("a FeatureCollection needs a 'features' list", where)
    props = obj.get("properties") or {}
    if not isinstance(props, dict):
        raise MalformedInput("properties must be an object", f"{where}: properties")
    shapes, starts, goals, bounds = [], None, None, None
    for i, feat in enumerate(features):
        fw = f"{where}: features[{i}]"
        if not isinstance(feat, dict) or feat.get("type") != "Feature":
            raise MalformedInput("expected a GeoJSON Feature", fw)
        role = (feat.get("properties") or {}).get("role", "obstacle")
        geom = feat.get("geometry")
        if role == "obstacle":
            shapes += _geometry_shapes(geom, fw)
        elif role in ("starts", "goals"):
            if (starts if role == "starts" else goals) is not None:
                raise MalformedInput(f"a second {role!r} feature", fw)
            pts = _geometry_points(geom, fw)
            starts, goals = (pts, goals) if role == "starts" else (starts, pts)
        elif role == "bounds":
            shape = _geometry_shapes(geom, fw)
            if len(shape) != 1 or shape[0].holes:
                raise MalformedInput("bounds must be one rectangle", fw)
            bounds = _rectangle(shape[0].shell, fw)
        else:
            raise MalformedInput(f"unknown feature role {role!r} (roles: obstacle, starts, goals, bounds)", fw)
    if starts is None or goals is None:
        raise MalformedInput("needs a feature with role 'starts' and one with role 'goals'", where)
    inst_obj = {"radius": props.get("radius", 1), "obstacles": [], "starts": starts, "goals": goals}
    if "name" in props:
        inst_obj["name"] = props["name"]
    if bounds is not None:
        inst_obj["bounds"] = bounds
    base = cls.from_json(inst_obj, where)
    return cls.from_shapes(_exact_shapes(shapes, where), base.starts, base.goals, where, radius=base.radius,
                                bounds=base.bounds, name=base.name)


def _exact_shapes(shapes, where):
    from .shapes import Shape, _ring

    out = []
    for k, s in enumerate(shapes):
        w = f"{where}: obstacles[{k}]"
        out.append(Shape(_ring(s.shell, f"{w}: shell"), [_ring(h, f"{w}: holes[{i}]") for i, h in enumerate(s.holes)]))
    return out


def _rectangle(ring, where):
    from .shapes import _ring

    pts = _ring(ring, where)
    xs, ys = sorted({p[0] for p in pts}), sorted({p[1] for p in pts})
    if len(pts) != 4 or len(xs) != 2 or len(ys) != 2 or {(x, y) for x in xs for y in ys} != set(map(tuple, pts)):
        raise MalformedInput("bounds must be an axis-parallel rectangle", where)
    return [[xs[0], ys[0]], [xs[1], ys[1]]]


def _closed(ring):
    return list(ring) + [ring[0]]


def to_geojson(instance, number=None) -> dict:
    """The instance as a GeoJSON FeatureCollection; ``number`` writes each coordinate (default: exact — integers
    as JSON integers, other rationals as ``"p/q"`` text)."""
    if number is None:
        def number(q):
            return int(q) if q.denominator == 1 else exact.to_str(q)

    def pts(ps):
        return [[number(x), number(y)] for x, y in ps]

    feats = []
    for s in instance.obstacle_shapes():
        feats.append({"type": "Feature", "properties": {"role": "obstacle"},
                      "geometry": {"type": "Polygon",
                                   "coordinates": [pts(_closed(s.shell))] + [pts(_closed(h)) for h in s.holes]}})
    for role, ps in (("starts", instance.starts), ("goals", instance.goals)):
        feats.append({"type": "Feature", "properties": {"role": role},
                      "geometry": {"type": "MultiPoint", "coordinates": pts(ps)}})
    if instance.bounds is not None:
        (x0, y0), (x1, y1) = instance.bounds
        feats.append({"type": "Feature", "properties": {"role": "bounds"},
                      "geometry": {"type": "Polygon",
                                   "coordinates": [pts([(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)])]}})
    props = {"radius": number(instance.radius)}
    if instance.name is not None:
        props["name"] = instance.name
    return {"type": "FeatureCollection", "properties": props, "features": feats}


def geo_interface(instance) -> dict:
    """``__geo_interface__``: the GeoJSON FeatureCollection with double coordinates (nearest doubles)."""
    return to_geojson(instance, number=float)


def to_shapely(instance):
    """``(obstacles, starts, goals)``: a shapely MultiPolygon of the obstacles as given (holes as interior rings,
    possibly overlapping — not a valid MultiPolygon then; take ``shapely.union_all(obstacles.geoms)`` for the
    region) and MultiPoints of the starts and goals, in doubles."""
    from shapely.geometry import MultiPoint, MultiPolygon, Polygon

    def f(ps):
        return [(float(x), float(y)) for x, y in ps]

    polys = [Polygon(f(s.shell), [f(h) for h in s.holes]) for s in instance.obstacle_shapes()]
    return MultiPolygon(polys), MultiPoint(f(instance.starts)), MultiPoint(f(instance.goals))
