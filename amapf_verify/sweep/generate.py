"""Generated sweep instances: one per (m, separation, clearance, obstacles, seed), reproducibly.

A tight hexagonal packing whose nearest-neighbour distances lie in [s·r, s·r + 10⁻⁶·r] for the separation s asked
(so the instance sits *at* that separation, where the algorithm's hypotheses start or stop holding), with
``obstacles`` axis-aligned rectangles dropped into it; every site closer to an obstacle than the clearance asked
is removed (decided exactly: squared distances against the exact square of the bound), and 2m of the remaining
sites are drawn as starts and goals.  The draws come from :class:`random.Random` seeded by a hash of the
parameters, so the same parameters give the same instance on every machine (coordinates are exact rationals).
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
