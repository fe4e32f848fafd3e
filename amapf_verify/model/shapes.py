"""Exact points, polygon rings and obstacle shapes as read from any input (instance JSON, GeoJSON, WKT, shapely):
below :mod:`.instance` and :mod:`.geo`, which both build on them."""

from __future__ import annotations

from dataclasses import dataclass, field

from gmpy2 import mpq

from ..errors import MalformedInput
from ..numbers.reading import shown
from ..numbers.reading import read_exact_rational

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
    return shown(value)  # as the user wrote it: 5.5, not mpq(11,2)


def _points(value, where: str) -> list[Point]:
    if not isinstance(value, list):
        raise MalformedInput(f"expected a list of points, got {_short(value)}", where)
    return [exact_point(p, f"{where}[{i}]") for i, p in enumerate(value)]


def _ring(value, where: str) -> list[Point]:
    """A polygon ring: ≥ 3 points, a closing repeat of the first point dropped (WKT/GeoJSON habit)."""
    pts = _points(value, where)
    if len(pts) >= 2 and pts[0] == pts[-1]:
        pts = pts[:-1]
    if len(pts) < 3:
        raise MalformedInput(f"a polygon needs at least 3 vertices, got {len(pts)}", where)
    return pts


def _shape(value, where: str) -> "Shape":
    """An obstacle entry: a vertex list, or ``{"shell": ring, "holes": [ring, ...]}``."""
    if isinstance(value, dict):
        unknown = sorted(set(value) - {"shell", "holes"})
        if unknown:
            raise MalformedInput(f"unknown field {unknown[0]!r} in a polygon with holes (fields: holes, shell)",
                                 where)
        if "shell" not in value:
            raise MalformedInput("a polygon with holes needs a 'shell'", where)
        holes = value.get("holes", [])
        if not isinstance(holes, list):
            raise MalformedInput(f"holes must be a list of rings, got {_short(holes)}", f"{where}: holes")
        return Shape(_ring(value["shell"], f"{where}: shell"),
                     [_ring(h, f"{where}: holes[{i}]") for i, h in enumerate(holes)])
    return Shape(_ring(value, where))


@dataclass(frozen=True)
class Shape:
    """One obstacle as given: a shell and its holes (vertex lists, no closing repeat)."""

    shell: list
    holes: list = field(default_factory=list)
