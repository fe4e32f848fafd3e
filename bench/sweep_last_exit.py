"""The last-exit algorithm's evidence sweep (issue 18): tight packings at exactly 2√2·r, written as instance files
for ``amapf-verify sweep --instances DIR --algorithm last-exit``.

Families (every instance at separation in [2√2·r, 2√2·r + 10⁻⁶·r] or drawn by the project's strategies at
separation² = 8, clearance √5·r, all validated exactly before they are written):

* ``hex``       the sweep's generated packings (``amapf_verify.sweep.generate``), m 4–24, 0/1/3 rectangles;
* ``corner``    ``strategies.corner_wrap_instances`` (goals at obstacle corners, paths wrap them);
* ``scene``     ``strategies.scene_instances`` (mixed polygons: rotated rectangles, convex, L/U/comb, touching);
* ``swap``      ``strategies.swapped_blocks`` (two dense streams pass each other; later paths wrap filled goals);
* ``fig5``      ``strategies.fig5_instances("6b")`` (a blocker inside the paper's Fig. 5 region);
* ``doorway``   two rooms joined by a door, each packed at 2√2 (m 8 … 128), every agent passes the door;
* ``movingai``  the embedded MovingAI map ``movingai_rooms`` (cells of 8·r), its free space packed at 2√2, m ≥ 100.

Hypothesis draws are derandomized (the same hypothesis version gives the same instances); the packings come from
seeded ``random.Random``.  Float geometry (shapely) only pre-filters candidate sites; the exact validator decides.

    .venv/bin/python bench/sweep_last_exit.py --out /tmp/le-instances
    .venv/bin/amapf-verify sweep --instances /tmp/le-instances --algorithm last-exit --engine processes \\
        --workers 2 --table csv --out reports/sweep-last-exit
"""

from __future__ import annotations

import argparse
import json
import random
import sys
from pathlib import Path

import hypothesis  # noqa: F401  (first: its entry point imports our strategies)
from gmpy2 import mpq

from amapf_verify import strategies as S
from amapf_verify.model import Instance
from amapf_verify.model.validation import validate
from amapf_verify.sweep.generate import generated_instance

SEP = "2*sqrt(2)"
SEP_SQ = mpq(8)


def _drawn(strategy, n: int, name: str) -> list:
    """n derandomized draws of a strategy (distinct instances, in draw order)."""
    from hypothesis import HealthCheck, Phase, given, settings

    out, seen = [], set()

    @settings(max_examples=n, derandomize=True, database=None, phases=[Phase.generate], deadline=None,
              suppress_health_check=list(HealthCheck))
    @given(strategy)
    def collect(inst):
        key = json.dumps(inst.to_json(), sort_keys=True)
        if key not in seen:
            seen.add(key)
            out.append(inst)

    collect.__name__ = f"collect_{name}"  # the derandomized seed depends on the test's name
    collect()
    return out


def _hex_lattice(width, height):
    a, c = S._hex_spacing(SEP_SQ, mpq(1), 6, 0)
    cols = int(width / a) + 2
    rows = int(height / c) + 2
    return [p for p in S._hex_sites(rows, cols, a, c) if 0 <= p[0] <= width and 0 <= p[1] <= height]


def _clear_sites(sites, polygons, width, height, margin=1e-6):
    """Sites at float clearance > √5 + margin from every polygon and the box sides (a filter; exact check later)."""
    from shapely.geometry import Point, Polygon
    from shapely.ops import unary_union

    union = unary_union([Polygon([(float(x), float(y)) for x, y in shell],
                                 [[(float(x), float(y)) for x, y in h] for h in holes]) for shell, holes in polygons]) \
        if polygons else None
    c = 5 ** 0.5 + margin
    out = []
    for p in sites:
        x, y = float(p[0]), float(p[1])
        if min(x, y, width - x, height - y) < c:
            continue
        if union is not None and union.distance(Point(x, y)) < c:
            continue
        out.append(p)
    return out


def _component_sites(sites, polygons, width, height):
    """The sites in the largest connected piece of the centre space (≥ r from obstacles and box sides)."""
    from shapely.geometry import Point, Polygon, box
    from shapely.ops import unary_union

    free = box(0, 0, float(width), float(height))
    if polygons:
        free = free.difference(unary_union([Polygon([(float(x), float(y)) for x, y in shell],
                                                    [[(float(x), float(y)) for x, y in h] for h in holes])
                                            for shell, holes in polygons]))
    f = free.buffer(-1.0)
    parts = list(getattr(f, "geoms", [f]))
    big = max(parts, key=lambda g: g.area)
    return [p for p in sites if big.contains(Point(float(p[0]), float(p[1])))]


def _obstacles_json(polygons):
    out = []
    for shell, holes in polygons:
        sj = [[str(x), str(y)] for x, y in shell]
        out.append({"shell": sj, "holes": [[[str(x), str(y)] for x, y in h] for h in holes]} if holes else sj)
    return out


def _instance(name, starts, goals, polygons, width, height) -> "Instance | None":
    js = {"name": name, "radius": 1, "obstacles": _obstacles_json(polygons),
          "starts": [[str(x), str(y)] for x, y in starts], "goals": [[str(x), str(y)] for x, y in goals],
          "bounds": [[0, 0], [str(width), str(height)]]}
    inst = Instance.from_json(js, name)
    return inst if validate(inst, separation=SEP, clearance="sqrt(5)", kernel="exact").valid else None


def doorway(m: int, seed: int, door: int = 8):
    """Two rooms packed at 2√2, a wall with one door between them; starts left, goals right."""
    rng = random.Random(f"last-exit doorway {m} {seed} {door}")
    side = 6
    while True:
        width, height = 2 * side + 2, side
        wall = [(mpq(side), mpq(0)), (mpq(side + 2), mpq(0)), (mpq(side + 2), mpq(height)), (mpq(side), mpq(height))]
        lo, hi = mpq(height - door, 2), mpq(height + door, 2)
        polys = [([wall[0], wall[1], (wall[1][0], lo), (wall[0][0], lo)], []),
                 ([(wall[0][0], hi), (wall[1][0], hi), wall[2], wall[3]], [])]
        sites = _clear_sites(_hex_lattice(mpq(width), mpq(height)), polys, width, height)
        left = [p for p in sites if p[0] < side]
        right = [p for p in sites if p[0] > side + 2]
        if min(len(left), len(right)) >= m * 2:  # half the room's sites: room to move
            break
        side += 4
    return _instance(f"doorway m={m} seed={seed}", rng.sample(left, m), rng.sample(right, m), polys, width, height)


def movingai(m: int, seed: int, cell: int = 8):
    """The embedded MovingAI map, cells of ``cell``·r, its free space packed at 2√2; 2m sites drawn."""
    from amapf_verify.importers.movingai import merged_obstacles, read_map

    grid = read_map(Path(__file__).resolve().parents[1] / "amapf_verify" / "model" / "instances" / "movingai_rooms.map")
    k = mpq(cell)
    polys = [([(k * x, k * y) for x, y in shell], [[(k * x, k * y) for x, y in h] for h in holes])
             for shell, holes in merged_obstacles(grid)]
    width, height = k * grid.width, k * grid.height
    sites = _clear_sites(_hex_lattice(width, height), polys, width, height)
    sites = _component_sites(sites, polys, width, height)
    rng = random.Random(f"last-exit movingai {m} {seed} {cell}")
    chosen = rng.sample(sites, 2 * m)
    return _instance(f"movingai_rooms m={m} seed={seed}", chosen[:m], chosen[m:], polys, width, height)


def families(scale: float = 1.0) -> dict:
    n = lambda k: max(1, int(k * scale))  # noqa: E731
    out = {"hex": [generated_instance(m, SEP, "sqrt(5)", obs, seed)
                   for m in (4, 8, 16, 24) for obs in (0, 1, 3) for seed in range(n(56))]}
    out["corner"] = _drawn(S.corner_wrap_instances(max_agents=6, separation_sq=SEP_SQ), n(120), "corner")
    out["scene"] = _drawn(S.scene_instances(max_agents=8, separation_sq=SEP_SQ), n(120), "scene")
    out["swap"] = _drawn(S.swapped_blocks(max_rows=5, max_cols=5, separation_sq=SEP_SQ), n(100), "swap")
    out["fig5"] = _drawn(S.fig5_instances("6b", separation_sq=SEP_SQ), n(60), "fig5")
    out["doorway"] = [doorway(m, seed) for m in (8, 16, 32, 64, 100, 128) for seed in range(n(2))]
    out["movingai"] = [movingai(m, seed) for m in (100, 120) for seed in range(n(3))]
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True, help="folder for the instance files")
    ap.add_argument("--scale", type=float, default=1.0, help="fraction of each family's count (default 1)")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    counts = {}
    for fam, insts in families(args.scale).items():
        kept = [i for i in insts if i is not None]
        counts[fam] = {"written": len(kept), "rejected": len(insts) - len(kept),
                       "m": [min((i.m for i in kept), default=0), max((i.m for i in kept), default=0)]}
        for k, inst in enumerate(kept):
            js = inst.to_json()
            js["name"] = f"{fam}-{k:04d} " + (js.get("name") or "")
            (out / f"{fam}-{k:04d}.json").write_text(json.dumps(js, sort_keys=True) + "\n")
    json.dump(counts, sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
