"""Benchmark of the planner on warehouse instances (rows of shelves, random starts and goals, seeded).

For each m it plans with the exact kernel (and the float kernel, for the exact/float ratio), each run in its own
process so that its peak memory (ru_maxrss) is its own, then checks the exact plan with the certifier and the
trace's assignment certificates.  One row per m:

* first iteration (the planner's own: free space, tangent graph, the first columns, the first assignment and its
  paths, the first move), plan, check (exact certifier), certificates (optimality re-check), peak memory;
* the work counters: columns computed / recomputed, graph builds, assignment rounds, dual widenings;
* exact/float plan-time ratio, plan / first iteration, and the exponent of plan time fitted over the sizes.

    .venv/bin/python bench/bench_planner.py [--sizes 125 250 500 1000] [--no-float] [--seed 1] [--json]
    .venv/bin/python bench/bench_planner.py --sizes 4000 --no-float --no-check      # the stretch size

``--full-first`` also times today's "first iteration" (the full m × m geodesic matrix and one scipy assignment)
for comparison; it is slow from m = 1000 up.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import shapely
from scipy.optimize import linear_sum_assignment
from scipy.spatial import cKDTree

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import planner  # noqa: E402
from amapf_verify.model import Instance, embedded  # noqa: E402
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
    """Today's first iteration: the full geodesic matrix (tangent graph + Dijkstra from every goal) and one
    scipy assignment, from scratch."""
    from amapf_verify.numbers import get_kernel

    t0 = time.perf_counter()
    fs = FreeSpace(get_kernel(kernel), inst)
    g = TangentGraph(fs, range(inst.m), range(inst.m))
    D = g.lengths(list(range(inst.m)), list(range(inst.m)))
    linear_sum_assignment(np.where(np.isfinite(D), D, 1e18))
    return time.perf_counter() - t0


def one_run(m, kernel, seed, algorithm, check, full_first) -> dict:
    """Plan (and check) one instance in this process; the row of the table."""
    from amapf_verify.certify import certify
    from amapf_verify.certify.optimality import check_trace_certificates
    from amapf_verify.model import load_plan

    planner.check_requirements(embedded.load("open_field"), "relaxed")  # imports outside the timings
    inst = random_instance(m, seed)
    res = planner.plan(inst, algorithm, kernel, trace=check, progress=False)
    row = {"m": m, "kernel": kernel, "solved": res.solved, "error": res.error, "plan": round(res.seconds, 2),
           "first_iteration": round(res.phases.get("first_iteration", float("nan")), 2),
           "phases": {k: round(v, 2) for k, v in res.phases.items()}, "counters": res.counters, "steps": res.steps,
           "cost_bound_ok": res.cost_bound_ok}
    if res.solved and check:
        t0 = time.perf_counter()
        cert = certify(inst, load_plan(res.plan.to_json(kernel)), kernel="exact")
        row["check"] = round(time.perf_counter() - t0, 2)
        row["certified"] = cert.certified
        t0 = time.perf_counter()
        opt = check_trace_certificates(inst, res.trace)
        row["certificates"] = round(time.perf_counter() - t0, 2)
        row["optimality"] = {k: opt[k] for k in ("certified", "undecided", "rejected")}
    if full_first:
        row["full_first_iteration"] = round(first_iteration_seconds(inst, kernel), 2)
    row["peak_mb"] = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
    return row


def _child(m, kernel, args) -> dict:
    cmd = [sys.executable, __file__, "--one", str(m), kernel, "--seed", str(args.seed), "--algorithm", args.algorithm]
    cmd += [] if args.check and kernel == "exact" else ["--no-check"]  # float plans: timed for the ratio only
    cmd += ["--full-first"] if args.full_first else []
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        return {"m": m, "kernel": kernel, "solved": False, "error": out.stderr.strip().splitlines()[-1:]}
    return json.loads(out.stdout.strip().splitlines()[-1])


def table(rows) -> str:
    head = ("| m | first iteration | plan | plan / first | check | certificates (proved/ties/rejected) | peak MB "
            "| columns (recomputed) | graph builds | assignment rounds | dual widenings | exact/float |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        if r["kernel"] != "exact":
            continue
        fl = next((x for x in rows if x["m"] == r["m"] and x["kernel"] == "float" and x.get("solved")), None)
        c = r.get("counters", {})
        opt = r.get("optimality")
        lines.append(
            f"| {r['m']} | {r.get('first_iteration', '—')} s | {r.get('plan', '—')} s | "
            f"{round(r['plan'] / r['first_iteration'], 2) if r.get('first_iteration') else '—'} | "
            f"{r.get('check', '—')} s | "
            + (f"{opt['certified']}/{opt['undecided']}/{opt['rejected']} ({r['certificates']} s)" if opt else "—")
            + f" | {r.get('peak_mb', '—')} | {c.get('columns_computed', '—')} ({c.get('columns_recomputed', '—')}) | "
            f"{c.get('graph_builds', '—')} | {c.get('assignment_rounds', '—')} | {c.get('dual_widenings', '—')} | "
            f"{round(r['plan'] / fl['plan'], 2) if fl else '—'} |")
    ok = [r for r in rows if r["kernel"] == "exact" and r.get("solved") and 125 <= r["m"] <= 1000]
    if len(ok) >= 2:
        slope = np.polyfit(np.log([r["m"] for r in ok]), np.log([r["plan"] for r in ok]), 1)[0]
        lines.append(f"\nfitted exponent of plan time over m = {ok[0]['m']}…{ok[-1]['m']}: {slope:.2f}")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[125, 250, 500, 1000])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--algorithm", default="relaxed")
    ap.add_argument("--no-float", dest="float", action="store_false", help="skip the float runs (no ratio)")
    ap.add_argument("--no-check", dest="check", action="store_false", help="skip the certifier and certificates")
    ap.add_argument("--full-first", action="store_true", help="also time the full-matrix first iteration")
    ap.add_argument("--one", nargs=2, metavar=("M", "KERNEL"), help=argparse.SUPPRESS)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    if args.one:
        row = one_run(int(args.one[0]), args.one[1], args.seed, args.algorithm, args.check, args.full_first)
        print(json.dumps(row))
        return 0
    rows = []
    for m in args.sizes:
        for kernel in ("exact", "float") if args.float else ("exact",):
            row = _child(m, kernel, args)
            rows.append(row)
            print(json.dumps(row), flush=True, file=sys.stdout if args.json else sys.stderr)
    if not args.json:
        print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
