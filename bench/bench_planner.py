"""Benchmark of the planner: random valid instances (seeded) in an obstacle map, m = 50 … 1000.

For each size it reports the time per phase (geodesics, assignment, standalone/blocker, constructions), the
steps taken, and the ratio  plan time / (one geodesic matrix + one assignment)  measured on the same instance in
the same run — the cost of the whole algorithm in units of its first iteration.

    .venv/bin/python bench/bench_planner.py [--sizes 50 100 200] [--kernel exact] [--float-from 400] [--seed 1]

Sizes from ``--float-from`` up are planned with the float kernel (the exact kernel's per-decision cost makes
m = 1000 slow); the table says which kernel ran.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import shapely
from scipy.optimize import linear_sum_assignment
from scipy.spatial import cKDTree

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import planner  # noqa: E402
from amapf_verify.model import Instance  # noqa: E402
from planner.freespace import FreeSpace  # noqa: E402
from planner.geodesics import TangentGraph  # noqa: E402

SEPARATION = 3.6  # a little above 2√3 so the random instances are generic
CLEARANCE = 2.3  # a little above √5


def obstacle_map(side: float, rng) -> list:
    """A warehouse-like map: rows of rectangular shelves with aisles, jittered."""
    shelves = []
    step_x, step_y = 14.0, 16.0
    x = 6.0
    while x + 3 < side - 6:
        y = 6.0
        while y + 8 < side - 6:
            w, h = 2 + rng.integers(0, 2), 6 + rng.integers(0, 3)
            shelves.append([(x, y), (x + w, y), (x + w, y + h), (x, y + h)])
            y += step_y
        x += step_x
    return shelves


def random_instance(m: int, seed: int) -> Instance:
    rng = np.random.default_rng(seed)
    side = float(np.ceil(np.sqrt(2 * m * 40.0)))
    obstacles = obstacle_map(side, rng)
    shapes = shapely.polygons([np.array(p, dtype=float) for p in obstacles]) if obstacles else []
    pts = []
    tree_pts = np.zeros((0, 2))
    while len(pts) < 2 * m:
        cand = np.round(rng.uniform(CLEARANCE, side - CLEARANCE, size=(4 * m, 2)), 2)
        if len(shapes):
            d = np.min(np.stack([shapely.distance(shapely.points(cand), s) for s in shapes]), axis=0)
            cand = cand[d >= CLEARANCE]
        for p in cand:
            if len(pts) >= 2 * m:
                break
            if len(pts):
                if tree_pts.shape[0] != len(pts):
                    tree = cKDTree(np.array(pts))
                    tree_pts = np.array(pts)
                near = [q for q in pts[len(tree_pts):]]
                if tree.query_ball_point(p, SEPARATION) or any(np.hypot(*(p - q)) < SEPARATION for q in near):
                    continue
            pts.append(p)
            if len(pts) % 64 == 0:
                tree = cKDTree(np.array(pts))
                tree_pts = np.array(pts)
    pts = np.array(pts)
    starts, goals = pts[:m], pts[m:]

    def txt(v):
        return f"{int(round(v * 100))}/100"

    obj = {"name": f"bench_m{m}_s{seed}", "radius": 1,
           "obstacles": [[[txt(x), txt(y)] for x, y in p] for p in obstacles],
           "starts": [[txt(x), txt(y)] for x, y in starts], "goals": [[txt(x), txt(y)] for x, y in goals],
           "bounds": [[0, 0], [int(side), int(side)]]}
    return Instance.from_json(obj)


def first_iteration_seconds(inst, kernel) -> float:
    """One geodesic matrix (tangent graph + Dijkstra from every goal) and one assignment, from scratch."""
    from amapf_verify.numbers import get_kernel

    t0 = time.perf_counter()
    fs = FreeSpace(get_kernel(kernel), inst)
    g = TangentGraph(fs, range(inst.m), range(inst.m))
    D = g.lengths(list(range(inst.m)), list(range(inst.m)))
    linear_sum_assignment(np.where(np.isfinite(D), D, 1e18))
    return time.perf_counter() - t0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[50, 100, 200, 400, 1000])
    ap.add_argument("--kernel", default="exact")
    ap.add_argument("--float-from", type=int, default=400, help="use the float kernel from this size up")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--algorithm", default="relaxed")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    rows = []
    planner.check_requirements(planner.embedded.load("open_field"), "relaxed")  # imports (sympy) outside the timings
    for m in args.sizes:
        kernel = "float" if m >= args.float_from else args.kernel
        inst = random_instance(m, args.seed)
        res = planner.plan(inst, args.algorithm, kernel, trace=False, progress=False)
        base = first_iteration_seconds(inst, kernel)
        row = {"m": m, "kernel": kernel, "solved": res.solved, "error": res.error, "seconds": round(res.seconds, 3),
               "first_iteration_seconds": round(base, 3), "ratio": round(res.seconds / base, 2) if base else None,
               "phases": {k: round(v, 3) for k, v in res.phases.items()}, "steps": res.steps,
               "obstacles": len(inst.obstacles), "cost": res.cost, "lower_bound": res.lower_bound,
               "cost_bound_ok": res.cost_bound_ok}
        rows.append(row)
        if args.json:
            print(json.dumps(row), flush=True)
        else:
            ph = row["phases"]
            print(f"m={m:5d} {kernel:6s} solved={res.solved} plan {row['seconds']:8.2f}s  first-iter "
                  f"{row['first_iteration_seconds']:7.2f}s  ratio {row['ratio']}  geodesics {ph.get('geodesics')}"
                  f"  requirements {ph.get('requirements')}  assignment {ph.get('assignment')}  standalone/blocker {ph.get('standalone_blocker')}  "
                  f"constructions {ph.get('constructions')}  steps {res.steps}  cost≤lb+4mr {res.cost_bound_ok}",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
