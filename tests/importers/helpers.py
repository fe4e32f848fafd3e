"""Ground truth for the importer tests, computed independently of the importers: the map text read by hand, and
polygons rasterised by exact ray casting."""

from fractions import Fraction as Fr
from pathlib import Path

DATA = Path(__file__).parent / "data"
POCKET = DATA / "pocket.map"    # an enclosed free pocket (a hole), corner-touching cells, blocks on the border
CORNERS = DATA / "corners.map"  # no enclosed free cells: every obstacle a simple polygon


def blocked_cells_of(text: str) -> set:
    rows = text.splitlines()[4:]
    return {(x, y) for y, row in enumerate(rows) for x, c in enumerate(row) if c not in ".G"}


def ring_contains(ring, px: Fr, py: Fr) -> bool:
    """Even-odd rule for a point off every edge line (half-integer point, integer rectilinear ring), exactly."""
    crossings = 0
    for (ax, ay), (bx, by) in zip(ring, ring[1:] + ring[:1]):
        if ax == bx and ax > px and min(ay, by) < py < max(ay, by):
            crossings += 1
    return crossings % 2 == 1


def rasterise(obstacles, width, height) -> set:
    cells = set()
    for y in range(height):
        for x in range(width):
            px, py = Fr(2 * x + 1, 2), Fr(2 * (height - y) - 1, 2)
            for o in obstacles:
                shell, holes = (o, []) if isinstance(o, list) else (o["shell"], o["holes"])
                if ring_contains(shell, px, py) and not any(ring_contains(h, px, py) for h in holes):
                    cells.add((x, y))
    return cells
