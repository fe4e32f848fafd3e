"""MovingAI grid benchmarks (Sturtevant 2012, the ``.map`` / ``.scen`` formats of movingai.com) as exact instances.

The ``.map`` format::

    type octile
    height H
    width W
    map
    <H rows of W symbols>

``.`` and ``G`` are free; ``@ O T S W`` (out of bounds, trees, swamp, water) are blocked — this importer gives the
free space to the discs only where the grid is plain ground.  Any other symbol is malformed.  Cell (x, y) — x the
column, y the row counted from the top — of a map of height h is the unit square [x, x+1] × [h−1−y, h−y], so y
points up and the picture is not mirrored; the map's outer edge is the workspace ``bounds`` [0, W] × [0, H].

The blocked cells are merged into rectilinear polygons with holes (where they enclose free cells) by shapely's
union of the integer squares.  That union is exact here: every vertex GEOS computes is an existing integer corner or
the crossing of a horizontal and a vertical integer line, all exactly representable doubles; we do not rely on it
but check it — every output coordinate must be an integer, and the merged polygons, rasterised back at the cell
centres (an exact point-in-polygon test for half-integer points against integer axis-parallel edges, and exact for
the whole cell because every edge lies on a grid line), must give the blocked cells and nothing else.

The ``.scen`` format: a ``version 1`` line, then one row per agent of nine tab-separated fields
``bucket  map  width  height  start_x  start_y  goal_x  goal_y  optimal_length`` (x column, y row from the top).

Agents stand at free-cell centres (x + 1/2, h − y − 1/2).  The default radius 1/5 makes every free-cell centre a
valid start or goal of the relaxed algorithm, exactly: two different cell centres are ≥ 1 apart and
(2√3·r)² = 12/25 < 1; a free-cell centre is ≥ 1/2 from every blocked cell — 1/2 from an edge neighbour, √2/2 from
a diagonal one, ≥ 1/2 from the box sides — and (√5·r)² = 1/5 < 1/4.  For other radii (0 < r ≤ 1/2) the same
tests are made cell by cell with exact rationals (:func:`clear_cells`, :func:`conflict_offsets`).

Which centres a disc of radius 0 < r ≤ 1/2 can travel between is the 4-connectivity of the free cells: the segment
between two edge-adjacent free centres stays ≥ 1/2 ≥ r from every blocked cell, and a disc centre cannot leave a
cell except through an edge shared with a free cell or a corner whose four cells are all free (every other boundary
point touches a blocked cell, at distance 0 < r).  Scenario rows whose start and goal are not connected are skipped
as ``unreachable``, so every component holds as many starts as goals.
"""

from __future__ import annotations

import os
import random
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import numpy as np
from gmpy2 import mpq

from ..errors import MalformedInput
from . import json_number

FREE_SYMBOLS = frozenset(".G")
BLOCKED_SYMBOLS = frozenset("@OTSW")
DEFAULT_RADIUS = mpq(1, 5)
MAX_RADIUS = mpq(1, 2)

#: reasons a scenario row is skipped, in the order they are tested
SKIP_REASONS = ("reused cell", "clearance", "separation", "unreachable")


# ----- reading ------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Grid:
    """A MovingAI map: ``blocked[y, x]`` with y the row from the top."""

    name: str
    width: int
    height: int
    blocked: np.ndarray

    def is_free(self, x: int, y: int) -> bool:
        return not self.blocked[y, x]

    def centre(self, x: int, y: int) -> tuple:
        """The exact centre of cell (x, y) in workspace coordinates (y up)."""
        return (mpq(2 * x + 1, 2), mpq(2 * (self.height - y) - 1, 2))


@dataclass(frozen=True)
class ScenRow:
    """One agent of a ``.scen`` file; ``index`` counts the data rows from 1, ``line`` is the file's line number."""

    index: int
    line: int
    bucket: int
    map: str
    width: int
    height: int
    start: tuple
    goal: tuple


def _read_text(path, what: str) -> str:
    p = Path(path)
    try:
        return p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise MalformedInput(f"{what} not found", str(p)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise MalformedInput(f"cannot read {what}: {exc}", str(p)) from None


def _header_value(line: str, key: str, where: str) -> str:
    parts = line.split()
    if len(parts) != 2 or parts[0].lower() != key:
        raise MalformedInput(f"expected '{key} VALUE', got {line.strip()[:40]!r}", where)
    return parts[1]


def _positive_int(text: str, what: str, where: str) -> int:
    if not text.isdigit() or int(text) < 1:
        raise MalformedInput(f"{what} must be a positive integer, got {text!r}", where)
    return int(text)


def parse_map(text: str, where: str = "map", name: str = "map") -> Grid:
    """A ``.map`` file's text as a :class:`Grid`; malformed text raises :class:`MalformedInput` naming the line."""
    lines = text.splitlines()
    if len(lines) < 4:
        raise MalformedInput("a MovingAI map starts with 'type octile', 'height H', 'width W' and 'map' lines",
                             where)
    kind = _header_value(lines[0], "type", f"{where}, line 1")
    if kind != "octile":
        raise MalformedInput(f"map type must be 'octile', got {kind!r}", f"{where}, line 1")
    dims = {}
    for n in (2, 3):  # the format puts height first; accept either order, each keyword once
        key = lines[n - 1].split()[0].lower() if lines[n - 1].split() else ""
        if key not in ("height", "width") or key in dims:
            raise MalformedInput(f"expected 'height H' and 'width W', got {lines[n - 1].strip()[:40]!r}",
                                 f"{where}, line {n}")
        dims[key] = _positive_int(_header_value(lines[n - 1], key, f"{where}, line {n}"), key, f"{where}, line {n}")
    if lines[3].strip() != "map":
        raise MalformedInput(f"expected 'map', got {lines[3].strip()[:40]!r}", f"{where}, line 4")
    width, height = dims["width"], dims["height"]
    rows = lines[4:]
    while rows and not rows[-1].strip():
        rows.pop()
    if len(rows) != height:
        raise MalformedInput(f"the map has {len(rows)} rows, its header says height {height}", where)
    blocked = np.zeros((height, width), dtype=bool)
    for y, row in enumerate(rows):
        line_no = y + 5
        if len(row) != width:
            raise MalformedInput(f"row {y} has {len(row)} cells, the header says width {width}",
                                 f"{where}, line {line_no}")
        for x, symbol in enumerate(row):
            if symbol in BLOCKED_SYMBOLS:
                blocked[y, x] = True
            elif symbol not in FREE_SYMBOLS:
                raise MalformedInput(f"unknown map symbol {symbol!r} (free: . G; blocked: @ O T S W)",
                                     f"{where}, line {line_no}, column {x + 1}")
    return Grid(name=name, width=width, height=height, blocked=blocked)


def read_map(path: "str | os.PathLike") -> Grid:
    return parse_map(_read_text(path, "map file"), str(path), Path(path).name)


def parse_scen(text: str, where: str = "scen") -> list[ScenRow]:
    """A ``.scen`` file's rows; malformed text raises :class:`MalformedInput` naming the line."""
    lines = text.splitlines()
    if not lines or lines[0].split()[:1] != ["version"] or len(lines[0].split()) != 2:
        raise MalformedInput("a MovingAI scenario starts with a 'version 1' line", f"{where}, line 1")
    version = lines[0].split()[1]
    if version not in ("1", "1.0"):
        raise MalformedInput(f"unsupported scenario version {version!r} (this reads version 1)", f"{where}, line 1")
    rows = []
    for line_no, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        fields = line.split("\t") if "\t" in line else line.split()
        fields = [f.strip() for f in fields]
        at = f"{where}, line {line_no}"
        if len(fields) != 9:
            raise MalformedInput(f"a scenario row has 9 fields (bucket map width height start_x start_y goal_x "
                                 f"goal_y optimal_length), got {len(fields)}", at)
        ints = []
        for k, label in ((0, "bucket"), (2, "width"), (3, "height"), (4, "start_x"), (5, "start_y"),
                         (6, "goal_x"), (7, "goal_y")):
            if not fields[k].isdigit():
                raise MalformedInput(f"{label} must be a non-negative integer, got {fields[k][:20]!r}", at)
            ints.append(int(fields[k]))
        try:
            Fraction(fields[8])
        except (ValueError, ZeroDivisionError):
            raise MalformedInput(f"optimal_length must be a number, got {fields[8][:20]!r}", at) from None
        bucket, width, height, sx, sy, gx, gy = ints
        rows.append(ScenRow(index=len(rows) + 1, line=line_no, bucket=bucket, map=fields[1], width=width,
                            height=height, start=(sx, sy), goal=(gx, gy)))
    return rows


def read_scen(path: "str | os.PathLike") -> list[ScenRow]:
    return parse_scen(_read_text(path, "scenario file"), str(path))


def check_rows_fit(grid: Grid, rows: list[ScenRow], where: str) -> None:
    """Every row is for a map of this size, inside it, on free cells (else :class:`MalformedInput`)."""
    for row in rows:
        at = f"{where}, line {row.line}"
        if (row.width, row.height) != (grid.width, grid.height):
            raise MalformedInput(f"the row is for a {row.width}×{row.height} map, {grid.name} is "
                                 f"{grid.width}×{grid.height}", at)
        for label, (x, y) in (("start", row.start), ("goal", row.goal)):
            if not (x < grid.width and y < grid.height):
                raise MalformedInput(f"{label} ({x}, {y}) is outside the {grid.width}×{grid.height} map", at)
            if not grid.is_free(x, y):
                raise MalformedInput(f"{label} ({x}, {y}) is a blocked cell", at)


# ----- obstacles ----------------------------------------------------------------------------------------------
def _row_runs(grid: Grid):
    """Maximal horizontal runs of blocked cells: (y, x0, x1) with cells x0 .. x1−1 of row y blocked."""
    padded = np.zeros((grid.height, grid.width + 2), dtype=np.int8)
    padded[:, 1:-1] = grid.blocked
    steps = np.diff(padded, axis=1)
    ys, x0s = np.nonzero(steps == 1)
    _, x1s = np.nonzero(steps == -1)  # row-major order pairs each run's start with its end
    return ys, x0s, x1s


def _clean_ring(coords) -> list:
    """Integer vertices of a closed shapely ring, without the closing repeat and without collinear vertices."""
    pts = []
    for x, y in coords[:-1]:
        if not (float(x).is_integer() and float(y).is_integer()):
            raise RuntimeError(f"merged obstacle vertex ({x}, {y}) is not an integer point")
        p = (int(x), int(y))
        if not pts or pts[-1] != p:
            pts.append(p)
    changed = True
    while changed and len(pts) > 3:
        changed = False
        for i in range(len(pts)):
            (ax, ay), (bx, by), (cx, cy) = pts[i - 1], pts[i], pts[(i + 1) % len(pts)]
            if (bx - ax) * (cy - by) - (by - ay) * (cx - bx) == 0:
                del pts[i]
                changed = True
                break
    return pts


def _oriented(ring: list, ccw: bool) -> list:
    """``ring`` turned counter-clockwise (or clockwise) and started at its least vertex: a canonical form, so the
    output does not depend on the GEOS version's choice of start vertex or orientation."""
    area2 = sum(ax * by - bx * ay for (ax, ay), (bx, by) in zip(ring, ring[1:] + ring[:1]))
    if (area2 > 0) != ccw:
        ring = ring[::-1]
    k = ring.index(min(ring))
    return ring[k:] + ring[:k]


def merged_obstacles(grid: Grid) -> list:
    """The blocked cells merged into rectilinear polygons: a list of ``(shell, holes)``, integer vertices, shells
    counter-clockwise, holes clockwise, sorted — checked against the grid cell by cell (module docstring).

    A hole that touches its shell or another hole at a corner (free cells meeting only diagonally) is not a
    polygon with holes the instance format takes (its rings must not touch), so such a polygon is cut by the
    vertical grid line along the hole's left side: the hole opens into a notch of the piece on the right, the
    pieces touch along the cut (obstacles may touch), and the cut repeats until no ring touches another."""
    import shapely
    from shapely.geometry import MultiPolygon, Polygon

    ys, x0s, x1s = _row_runs(grid)
    if len(ys) == 0:
        return []
    h = grid.height
    boxes = shapely.box(x0s, h - 1 - ys, x1s, h - ys)
    union = shapely.union_all(boxes)
    pending = list(union.geoms) if isinstance(union, MultiPolygon) else [union]
    polygons = []
    while pending:
        part = pending.pop()
        if not isinstance(part, Polygon):
            raise RuntimeError(f"merging the blocked cells gave a {part.geom_type}")
        touching = _touching_hole(part)
        if touching is not None:
            pending.extend(_cut_at(part, int(min(x for x, _ in touching.coords))))
            continue
        shell = _oriented(_clean_ring(list(part.exterior.coords)), ccw=True)
        holes = sorted(_oriented(_clean_ring(list(r.coords)), ccw=False) for r in part.interiors)
        polygons.append((shell, holes))
    polygons.sort()
    _check_against_grid(grid, polygons)
    return polygons


def _touching_hole(part):
    """A hole ring of ``part`` that meets the shell or another hole (exact: integer coordinates), or None."""
    from shapely.geometry import LinearRing

    rings = [LinearRing(part.exterior.coords)] + [LinearRing(r.coords) for r in part.interiors]
    for i in range(1, len(rings)):
        if any(rings[i].intersects(rings[j]) for j in range(len(rings)) if j != i):
            return part.interiors[i - 1]
    return None


def _cut_at(part, x: int) -> list:
    """The polygon pieces of ``part`` left and right of the vertical line at integer ``x`` (new vertices are
    crossings of that line with horizontal integer edges: integers, checked by the caller's ring cleaning)."""
    import shapely

    x0, y0, x1, y1 = part.bounds
    pieces = []
    for lo, hi in ((x0 - 1, x), (x, x1 + 1)):
        cut = part.intersection(shapely.box(lo, y0 - 1, hi, y1 + 1))
        pieces += [g for g in getattr(cut, "geoms", [cut]) if g.geom_type == "Polygon" and not g.is_empty]
    return pieces


def _check_against_grid(grid: Grid, polygons: list) -> None:
    import shapely
    from shapely.geometry import Polygon

    yy, xx = np.mgrid[0:grid.height, 0:grid.width]
    cx, cy = xx + 0.5, grid.height - yy - 0.5
    inside = np.zeros(grid.blocked.shape, dtype=bool)
    for shell, holes in polygons:
        geom = Polygon(shell, holes)
        if not geom.is_valid:
            raise RuntimeError(f"a merged obstacle is not a valid polygon: {shapely.is_valid_reason(geom)}")
        inside |= shapely.contains_xy(geom, cx, cy)
    if not np.array_equal(inside, grid.blocked):
        y, x = np.argwhere(inside != grid.blocked)[0]
        raise RuntimeError(f"merged obstacles disagree with the map at cell ({x}, {y})")


def obstacle_json(shell: list, holes: list):
    """An obstacle entry of the instance format: a vertex list, or ``{"shell", "holes"}`` when it has holes."""
    ring = [[x, y] for x, y in shell]
    if not holes:
        return ring
    return {"shell": ring, "holes": [[[x, y] for x, y in hole] for hole in holes]}


# ----- where agents may stand ---------------------------------------------------------------------------------
def _check_radius(radius) -> mpq:
    r = mpq(radius)
    if not 0 < r <= MAX_RADIUS:
        raise MalformedInput(f"the radius must be in (0, 1/2] (a disc must fit a one-cell corridor), got "
                             f"{json_number(r)}", "--radius")
    return r


def clearance_offsets(radius) -> list:
    """Cell offsets (dx, dy) ≠ (0, 0) whose cell, if blocked, lies closer than √5·r to this cell's centre: the
    distance from a centre to the square offset by (dx, dy) has squared value Σ max(0, |d| − 1/2)², exactly."""
    r = _check_radius(radius)
    bound = 5 * r * r
    out = []
    for dy in range(-2, 3):  # r ≤ 1/2: √5·r + 1/2 < 2
        for dx in range(-2, 3):
            gap_sq = sum(max(mpq(0), abs(d) - mpq(1, 2)) ** 2 for d in (dx, dy))
            if (dx, dy) != (0, 0) and gap_sq < bound:
                out.append((dx, dy))
    return out


def conflict_offsets(radius) -> list:
    """Cell offsets (dx, dy) ≠ (0, 0) whose centre lies closer than 2√3·r: dx² + dy² < 12 r², exactly."""
    r = _check_radius(radius)
    bound = 12 * r * r
    return [(dx, dy) for dy in range(-2, 3) for dx in range(-2, 3)  # r ≤ 1/2: 2√3·r < 2
            if (dx, dy) != (0, 0) and dx * dx + dy * dy < bound]


def clear_cells(grid: Grid, radius) -> np.ndarray:
    """``clear[y, x]``: the cell is free and its centre is ≥ √5·r from every blocked cell and the box sides
    (outside the map counts as blocked: the distance to the virtual cell beyond a side is the distance to it)."""
    k = 2
    padded = np.ones((grid.height + 2 * k, grid.width + 2 * k), dtype=bool)
    padded[k:-k, k:-k] = grid.blocked
    clear = ~grid.blocked
    for dx, dy in clearance_offsets(radius):
        clear &= ~padded[k + dy:k + dy + grid.height, k + dx:k + dx + grid.width]
    return clear


def components(grid: Grid) -> np.ndarray:
    """4-connected components of the free cells (label 0 = blocked): which centres a disc can travel between."""
    from scipy import ndimage

    labels, _ = ndimage.label(~grid.blocked)  # the default structuring element is the 4-neighbourhood
    return labels


class _Placement:
    """Accepted agent cells, with the exact tests for one more."""

    def __init__(self, grid: Grid, radius):
        self.clear = clear_cells(grid, radius)
        self.offsets = conflict_offsets(radius)
        self.labels = components(grid)
        self.used: set = set()

    def problem(self, start: tuple, goal: tuple) -> "str | None":
        """Why the pair cannot be added (one of :data:`SKIP_REASONS`), or None."""
        if start == goal or start in self.used or goal in self.used:
            return "reused cell"
        if not (self.clear[start[1], start[0]] and self.clear[goal[1], goal[0]]):
            return "clearance"
        if any(self._crowded(c) for c in (start, goal)) or (start[0] - goal[0], start[1] - goal[1]) in self.offsets:
            return "separation"
        if self.labels[start[1], start[0]] != self.labels[goal[1], goal[0]]:
            return "unreachable"
        return None

    def _crowded(self, cell: tuple) -> bool:
        return any((cell[0] + dx, cell[1] + dy) in self.used for dx, dy in self.offsets)

    def add(self, *cells) -> None:
        self.used.update(cells)


def agents_from_scen(grid: Grid, rows: list[ScenRow], radius=DEFAULT_RADIUS, limit: "int | None" = None):
    """The rows' start/goal cells in order, skipping those that reuse a cell, break clearance or separation, or join
    two components; at most ``limit`` agents.  Returns ``(pairs, used_row_indices, skipped_by_reason)``."""
    place = _Placement(grid, radius)
    pairs, used, skipped = [], [], {reason: 0 for reason in SKIP_REASONS}
    for row in rows:
        if limit is not None and len(pairs) == limit:
            break
        reason = place.problem(row.start, row.goal)
        if reason is not None:
            skipped[reason] += 1
            continue
        place.add(row.start, row.goal)
        pairs.append((row.start, row.goal))
        used.append(row.index)
    return pairs, used, skipped


def random_agents(grid: Grid, count: int, seed: int, radius=DEFAULT_RADIUS) -> list:
    """``count`` start/goal cell pairs drawn reproducibly (``random.Random(seed)``, stable across Python versions):
    the valid cells in a shuffled order, each one separated from those taken, becomes a start, or the goal of an
    unpaired start in its component."""
    place = _Placement(grid, radius)
    cells = [(int(x), int(y)) for y, x in np.argwhere(place.clear)]
    random.Random(seed).shuffle(cells)
    waiting: dict = {}  # component label -> a start still without a goal
    pairs = []
    for cell in cells:
        if len(pairs) == count:
            break
        if cell in place.used or place._crowded(cell):
            continue
        label = int(place.labels[cell[1], cell[0]])
        place.add(cell)
        if label in waiting:
            pairs.append((waiting.pop(label), cell))
        else:
            waiting[label] = cell
    if len(pairs) < count:
        raise MalformedInput(f"only {len(pairs)} start/goal pairs fit on {grid.name} with radius "
                             f"{json_number(mpq(radius))}, asked for {count}", "--agents")
    return pairs


# ----- the instance -------------------------------------------------------------------------------------------
def import_movingai(map_path, scen_path=None, agents: "int | None" = None, seed: int = 0,
                    radius=DEFAULT_RADIUS) -> dict:
    """Instance JSON for a MovingAI map with agents from a ``.scen`` (rows in order, at most ``agents``) or, without
    one, ``agents`` pairs drawn with ``seed``.  ``source`` records the map, the scenario, the rows used and how many
    were skipped (and why)."""
    r = _check_radius(radius)
    grid = read_map(map_path)
    source: dict = {"format": "movingai", "map": grid.name, "width": grid.width, "height": grid.height}
    if scen_path is not None:
        rows = read_scen(scen_path)
        check_rows_fit(grid, rows, str(scen_path))
        pairs, used, skipped = agents_from_scen(grid, rows, r, agents)
        if agents is not None and len(pairs) < agents:
            raise MalformedInput(f"only {len(pairs)} of the {len(rows)} rows fit as agents with radius "
                                 f"{json_number(r)} ({_skip_text(skipped)}), asked for {agents}", "--agents")
        source.update({"scen": Path(scen_path).name, "rows": used, "skipped": sum(skipped.values()),
                       "skipped_by_reason": {k: v for k, v in skipped.items() if v}})
    else:
        if agents is None:
            raise MalformedInput("give a .scen file or --agents N (drawn with --seed)", "import movingai")
        if agents < 1:
            raise MalformedInput(f"must be at least 1, got {agents}", "--agents")
        pairs = random_agents(grid, agents, seed, r)
        source.update({"seed": seed, "agents": agents})
    obstacles = [obstacle_json(shell, holes) for shell, holes in merged_obstacles(grid)]
    stem = Path(grid.name).stem
    return {"name": f"{stem} ({Path(scen_path).stem})" if scen_path is not None else f"{stem} (seed {seed})",
            "radius": json_number(r),
            "obstacles": obstacles,
            "starts": [[json_number(c) for c in grid.centre(*s)] for s, _ in pairs],
            "goals": [[json_number(c) for c in grid.centre(*g)] for _, g in pairs],
            "bounds": [[0, 0], [grid.width, grid.height]],
            "source": source}


def _skip_text(skipped: dict) -> str:
    parts = [f"{n} {reason}" for reason, n in skipped.items() if n]
    return "skipped: " + (", ".join(parts) if parts else "none")
