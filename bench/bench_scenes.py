"""Benchmark of the obstacle representation: polygons with holes cut into simple pieces, and the wrap vertices
(locally convex corners of the union) the planner builds its circles from.

    .venv/bin/python bench/bench_scenes.py [--holes 100,400,1600] [--json]

Measured in one run, on a square ring pierced by a grid of square holes (a MovingAI-like walled region with rooms)
and on a city of touching squares (a grid map's blocked cells, one obstacle per cell):

* reading the instance (ring checks and the exact decomposition) per hole count, and the pieces made (k + 1);
* the wrap vertices of the pieces' union: with the per-polygon vertex index (a vertex of a polygon gets its sector
  without point location) and without it (point location in every candidate polygon), and their ratio;
* planning and certifying the embedded ``mixed_shapes`` scene exactly (seconds).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from amapf_verify.geometry.polygons import ObstacleRegion  # noqa: E402
from amapf_verify.model import load_instance  # noqa: E402
from amapf_verify.numbers import get_kernel  # noqa: E402


def ring_with_holes(n_holes):
    side = int(round(n_holes ** 0.5))
    holes = [[[10 * i + 3, 10 * j + 3], [10 * i + 8, 10 * j + 3], [10 * i + 8, 10 * j + 8], [10 * i + 3, 10 * j + 8]]
             for i in range(side) for j in range(side)]
    size = 10 * side + 3
    return {"obstacles": [{"shell": [[0, 0], [size, 0], [size, size], [0, size]], "holes": holes}],
            "starts": [], "goals": []}


def city_of_cells(n):
    """n × n blocks of 3 × 3 touching unit squares, blocks 2 apart."""
    cells = [[[x, y], [x + 1, y], [x + 1, y + 1], [x, y + 1]]
             for bi in range(n) for bj in range(n) for x in range(5 * bi, 5 * bi + 3) for y in range(5 * bj, 5 * bj + 3)]
    return {"obstacles": cells, "starts": [], "goals": []}


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def wrap_times(K, polygons):
    with_index, t_index = timed(lambda: ObstacleRegion(K, polygons).wrap_vertices())

    def without():
        region = ObstacleRegion(K, polygons)
        region._vertex_index = None  # every sector through point location (the code before the index)
        return region.wrap_vertices()

    plain, t_plain = timed(without)
    assert with_index == plain
    return {"wrap_vertices": len(with_index), "seconds_indexed": round(t_index, 4),
            "seconds_point_location": round(t_plain, 4), "ratio": round(t_plain / t_index, 2)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--holes", default="100,400,1600")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    K = get_kernel("exact")
    rows = []
    for k in [int(x) for x in args.holes.split(",")]:
        inst, t_load = timed(lambda: load_instance(ring_with_holes(k)))
        rows.append({"case": f"ring with {k} holes", "pieces": len(inst.obstacles), "seconds_read": round(t_load, 3),
                     **wrap_times(K, inst.obstacles)})
    for n in (4, 8):
        inst, t_load = timed(lambda: load_instance(city_of_cells(n)))
        rows.append({"case": f"city: {len(inst.obstacles)} touching cells", "pieces": len(inst.obstacles),
                     "seconds_read": round(t_load, 3), **wrap_times(K, inst.obstacles)})
    import planner
    from amapf_verify.model import embedded
    from amapf_verify.certify import certify

    scene = embedded.load("mixed_shapes")
    res, t_plan = timed(lambda: planner.plan(scene, kernel="exact"))
    cert, t_cert = timed(lambda: certify(scene, res.plan))
    rows.append({"case": "mixed_shapes plan + certify (exact)", "seconds_plan": round(t_plan, 3),
                 "seconds_certify": round(t_cert, 3), "certified": cert.certified})
    if args.json:
        print(json.dumps(rows, indent=1))
    else:
        for row in rows:
            print("  ".join(f"{k}={v}" for k, v in row.items()))


if __name__ == "__main__":
    main()
