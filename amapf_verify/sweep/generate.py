"""Generated sweep instances: one per (family, m, separation, clearance, obstacles, seed), reproducibly.

A tight hexagonal packing whose nearest-neighbour distances lie in [s·r, s·r + 10⁻⁶·r] for the separation s asked
(so the instance sits *at* that separation, where the algorithm's hypotheses start or stop holding), with
``obstacles`` axis-aligned rectangles dropped into it; every site closer to an obstacle than the clearance asked
is removed (decided exactly: squared distances against the exact square of the bound), and 2m of the remaining
sites are drawn as starts and goals.  The draws come from :class:`random.Random` seeded by a hash of the
parameters, so the same parameters give the same instance on every machine (coordinates are exact rationals).

Family ``wrap-tiles`` (:func:`wrap_tiles_instance`, issue 18 item 4) tiles *wrap motifs* — 3- and 4-agent
configurations on a 5 × 5 patch of the same packing whose last-exit plans turn round a filled goal — so that
filled-goal wraps, rare in the hexagonal family, happen in every run; ``obstacles`` mixed polygons
(triangles, rotated squares, L shapes) sit in the gaps between tiles.
"""

from __future__ import annotations

import hashlib
import math
import random
from functools import lru_cache

import hypothesis  # noqa: F401  (first: its entry point imports our strategies, which must not be half-imported)
from gmpy2 import mpq

from .. import strategies as S
from ..model import Instance
from ..model.validation import parse_bound

#: the packing's margin above the separation: nearest neighbours at s·r + [0, 10⁻⁶]·r
MARGIN_DIGITS = 6
#: fraction of the packing's sites the agents' starts and goals take (the rest leaves room to move)
OCCUPANCY = mpq(1, 2)


@lru_cache(maxsize=None)  # sympy parses the bound once per sweep, not once per instance
def bound_squared(text: str, what: str) -> tuple:
    """``(canonical text, exact square as mpq)`` of a bound given as text (``2sqrt3``, ``3.3``, ``sqrt5``)."""
    canon, sq_text = parse_bound(text, what)
    try:
        sq = mpq(sq_text)
    except ValueError:
        from ..errors import MalformedInput

        raise MalformedInput(f"the square of the {what} must be rational, got ({canon})² = {sq_text}",
                             f"--{what}") from None
    return canon, sq


def _rng(*parts) -> random.Random:
    digest = hashlib.sha256("|".join(str(p) for p in parts).encode()).digest()
    return random.Random(int.from_bytes(digest[:8], "big"))


#: the generator families of ``sweep --generate --family``
FAMILIES = ("hex", "wrap-tiles", "wrap-tiles-6", "wrap-tiles-corners")


def family_instance(family: str, m: int, separation: str = "2sqrt3", clearance: str = "sqrt5", obstacles: int = 0,
                    seed: int = 0) -> Instance:
    """The generated instance of ``family`` (one of :data:`FAMILIES`)."""
    if family == "hex":
        return generated_instance(m, separation, clearance, obstacles, seed)
    if family == "wrap-tiles":
        return wrap_tiles_instance(m, separation, clearance, obstacles, seed)
    if family == "wrap-tiles-6":
        return wrap_tiles_instance(m, separation, clearance, obstacles, seed, motifs=WRAP6_MOTIFS)
    if family == "wrap-tiles-corners":
        return wrap_tiles_instance(m, separation, clearance, obstacles, seed, motifs=WRAP_CORNER_MOTIFS)
    from ..errors import MalformedInput

    raise MalformedInput(f"unknown family {family!r} (one of {', '.join(FAMILIES)})", "--family")


def generated_instance(m: int, separation: str = "2sqrt3", clearance: str = "sqrt5", obstacles: int = 0,
                       seed: int = 0) -> Instance:
    """The sweep instance for these parameters (see the module docstring).  ``m`` ≥ 1 agents."""
    sep_text, sep_sq = bound_squared(separation, "separation")
    clr_text, clr_sq = bound_squared(clearance, "clearance")
    rng = _rng("amapf-verify sweep instance", m, sep_text, clr_text, obstacles, seed)
    a, c = S._hex_spacing(sep_sq, mpq(1), MARGIN_DIGITS, 0)
    # enough sites that 2m of them are a fraction OCCUPANCY of what the obstacles leave
    need = math.ceil(2 * m / OCCUPANCY) + 8 * obstacles
    cols = max(2, math.isqrt(need) + 1)
    rows = -(-need // cols)
    while True:
        sites = S._hex_sites(rows, cols, a, c)
        width, height = cols * a, rows * c
        rects = []
        for _ in range(obstacles):
            # half sizes r/2 … 3r/2, centres on a grid of r/4 inside the packing
            w, h = mpq(rng.randint(2, 6), 4), mpq(rng.randint(2, 6), 4)
            cx = mpq(rng.randint(0, int(4 * width)), 4)
            cy = mpq(rng.randint(0, int(4 * height)), 4)
            rects.append([(cx - w, cy - h), (cx + w, cy - h), (cx + w, cy + h), (cx - w, cy + h)])
        free = [p for p in sites if all(S._sq_clearance(p, o) >= clr_sq for o in rects)]
        if len(free) >= 2 * m:
            break
        rows += 1  # the obstacles took too many sites: a larger packing (the draws go on from the same stream)
    chosen = rng.sample(free, 2 * m)
    name = f"sweep m={m} separation={sep_text} clearance={clr_text} obstacles={obstacles} seed={seed}"
    return Instance(starts=chosen[:m], goals=chosen[m:], obstacles=rects, radius=mpq(1), name=name)


#: Wrap motifs (issue 18 item 4): (starts, goals) as (column, row) sites of a 5 × 5 patch of the packing
#: (:func:`strategies._hex_sites` indexing: row k shifted by a/2 when k is odd).  Each was found by a seeded search
#: over random 3- and 4-agent draws on the patch at separation 2√2 (bench/sweep_wraps.py): alone, its last-exit plan
#: has a step 6 (6a or 6b) whose re-solved assignment sends an agent round the goal that step filled (an arc of
#: radius 2r).  About 1 draw in 1000 does: a goal is filled only when no path of the current assignment comes
#: within 2r of it, so only paths planned after a step 6 can wrap one.
WRAP_MOTIFS = (
    (((1, 0), (1, 2), (0, 0)), ((1, 1), (0, 3), (2, 2))),
    (((1, 0), (0, 0), (1, 4)), ((0, 3), (2, 2), (4, 3))),
    (((0, 4), (0, 3), (1, 0)), ((2, 3), (4, 1), (2, 0))),
    (((3, 0), (3, 3), (4, 3)), ((3, 4), (0, 4), (4, 0))),
    (((2, 3), (4, 1), (4, 4)), ((1, 0), (2, 1), (0, 0))),
    (((0, 2), (1, 2), (1, 0)), ((0, 1), (1, 3), (4, 3))),
    (((0, 1), (4, 3), (3, 3), (4, 1)), ((3, 2), (0, 2), (4, 0), (0, 0))),
    (((3, 2), (1, 0), (2, 4), (1, 2)), ((2, 3), (3, 1), (4, 3), (2, 1))),
    (((0, 1), (4, 0), (3, 0), (3, 3)), ((4, 2), (0, 3), (3, 4), (4, 4))),
    (((1, 1), (3, 2), (1, 0), (4, 0)), ((2, 1), (4, 3), (4, 4), (4, 1))),
    (((0, 0), (0, 2), (2, 1), (2, 3)), ((2, 2), (3, 2), (3, 4), (3, 3))),
)
#: A wrap motif of the rarer kind (a 6 × 6 patch; 1 of 22 000 draws of 4 and 5 agents): a *step-6* move turns
#: round a filled goal — the blocker travels γ_j after the last exit P along an arc of radius 2r.
WRAP6_MOTIFS = (
    (((5, 1), (2, 4), (0, 0), (1, 3), (2, 3)), ((5, 4), (5, 0), (1, 5), (5, 5), (4, 4))),
)


#: Wrap motifs with a polygon inside the patch: (starts, goals, (kind, site, size)) — a mixed polygon
#: (:func:`mixed_polygon`) centred on a free site of the patch.  Alone, the last-exit plan turns round a filled goal
#: *and* round a corner of the polygon (an arc of radius r): the first four finds of a seeded search over 4-agent
#: draws with a random polygon (bench/sweep_wraps.py --find-motifs, ``find_corner_motifs``).
WRAP_CORNER_MOTIFS = (
    (((3, 0), (1, 3), (0, 1), (1, 0)), ((2, 3), (3, 3), (2, 2), (2, 4)), ("triangle", (1, 1), mpq(1, 4))),
    (((3, 4), (0, 4), (1, 3), (0, 3)), ((1, 0), (2, 4), (1, 1), (3, 0)), ("triangle", (1, 2), mpq(1, 4))),
    (((2, 0), (3, 1), (2, 2), (0, 1)), ((1, 1), (4, 1), (2, 3), (4, 4)), ("triangle", (3, 2), mpq(3, 8))),
    (((1, 4), (3, 3), (2, 3), (2, 0)), ((3, 0), (0, 3), (1, 0), (0, 4)), ("L", (1, 3), mpq(1, 4))),
)


def mixed_polygon(kind: str, at, size) -> list:
    """A triangle, a square rotated by the rational unit vector (3/5, 4/5), or an L, centred near ``at``; exact
    vertices, counter-clockwise, every vertex within size·√2 of ``at``."""
    x, y = at
    s = mpq(size)
    if kind == "triangle":
        return [(x - s, y - s), (x + s, y - s), (x, y + s)]
    if kind == "rotated":
        u, v = mpq(3, 5) * s, mpq(4, 5) * s
        return [(x + u, y + v), (x - v, y + u), (x - u, y - v), (x + v, y - u)]
    t = s / 2
    return [(x - s, y - s), (x + s, y - s), (x + s, y - s + t), (x - s + t, y - s + t), (x - s + t, y + s),
            (x - s, y + s)]


def wrap_tiles_instance(m: int, separation: str = "2sqrt2", clearance: str = "sqrt5", obstacles: int = 0,
                        seed: int = 0, motifs=WRAP_MOTIFS) -> Instance:
    """Wrap motifs tiled on a tight hexagonal packing (the module docstring's margin): tiles as wide as the motifs'
    patch and one row higher, rounded up to an even number of rows (an even row offset keeps the packing's
    stagger), in rows of about √(m/2) tiles, each a motif drawn from ``motifs`` (:data:`WRAP_MOTIFS`; family
    ``wrap-tiles-6``: :data:`WRAP6_MOTIFS`; ``wrap-tiles-corners``: :data:`WRAP_CORNER_MOTIFS`, each with its
    polygon) — the last one cut to its first agents when m is not a sum of motif sizes — ``gap`` free
    columns between tiles — drawn from 1–3 (with 1 neighbouring tiles' paths interact), 3 when ``obstacles`` > 0.
    ``obstacles`` mixed polygons (kind and size drawn) go into the gaps, one per gap, left to right and top
    down; a polygon closer than the clearance to a site is not placed (decided exactly)."""
    sep_text, sep_sq = bound_squared(separation, "separation")
    clr_text, clr_sq = bound_squared(clearance, "clearance")
    rng = _rng("amapf-verify wrap-tiles instance", m, sep_text, clr_text, obstacles, seed)
    a, c = S._hex_spacing(sep_sq, mpq(1), MARGIN_DIGITS, 0)
    gap = 3 if obstacles else rng.randint(1, 3)
    cells = [q for motif in motifs for q in motif[0] + motif[1]]
    tile_cols = max(i for i, _ in cells) + 1
    tile_rows = max(k for _, k in cells) + 2
    tile_rows += tile_rows % 2
    across = max(1, math.isqrt(m // 2))  # rows of about √(m/2) tiles: the scene roughly square

    def site(i, k):
        return (i * a + (a / 2 if k % 2 else 0), k * c)

    starts, goals, slots, inner = [], [], [], []
    t = 0
    while len(starts) < m:
        ox, oy = (t % across) * (tile_cols + gap), (t // across) * tile_rows
        motif = motifs[rng.randrange(len(motifs))]
        tile_starts, tile_goals = motif[0], motif[1]
        n = min(len(tile_starts), m - len(starts))
        starts += [site(i + ox, k + oy) for i, k in tile_starts[:n]]
        goals += [site(i + ox, k + oy) for i, k in tile_goals[:n]]
        if len(motif) > 2:  # the motif's own polygon, on its free site
            kind, (i, k), size = motif[2]
            inner.append(mixed_polygon(kind, site(i + ox, k + oy), size))
        if t % across != across - 1:  # the gap to the tile's right: its middle column, the patch's middle row
            slots.append(((ox + tile_cols - 1 + mpq(gap + 1, 2)) * a, (oy + tile_rows // 2 - 1) * c))
        t += 1
    sites = starts + goals
    polygons = [p for p in inner if all(S._sq_clearance(q, p) >= clr_sq for q in sites)]
    for at in slots[:obstacles]:
        kind = ("triangle", "rotated", "L")[rng.randrange(3)]
        poly = mixed_polygon(kind, at, mpq(rng.randint(2, 4), 4))
        if all(S._sq_clearance(p, poly) >= clr_sq for p in sites):
            polygons.append(poly)
    name = (f"sweep wrap-tiles m={m} separation={sep_text} clearance={clr_text} obstacles={obstacles} "
            f"seed={seed}")
    return Instance(starts=starts, goals=goals, obstacles=polygons, radius=mpq(1), name=name)
