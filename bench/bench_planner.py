"""Benchmark of the planner on warehouse instances (rows of shelves, random starts and goals, seeded).

For each m it plans with the exact kernel (and the float kernel, for the exact/float ratio), each run in its own
process so that its peak memory (ru_maxrss) is its own, then checks the exact plan with the certifier and the
trace's assignment certificates.  One row per m:

* first iteration (the planner's own: free space, tangent graph, the first columns, the first assignment and its
  paths, the first move), plan, check (exact certifier), certificates (optimality re-check), peak memory;
* the work counters: columns computed / recomputed, graph builds, assignment rounds, dual widenings, and the
  assigned paths' phase with its decisions (``path_decisions``: total, settled by a construction fact, gone exact —
  the interval filter decided the rest; docs/planner.md, issue 22 item 2);
* exact/float plan-time ratio, plan / first iteration, and the exponent of plan time fitted over the sizes.

    .venv/bin/python bench/bench_planner.py [--sizes 125 250 500 1000] [--no-float] [--seed 1] [--json]
    .venv/bin/python bench/bench_planner.py --sizes 4000 --no-float --no-check      # the stretch size
    .venv/bin/python bench/bench_planner.py --sizes 10000 --no-float --no-check     # the m = 10,000 row
    .venv/bin/python bench/bench_planner.py --scene dense --sizes 1000 --no-float   # issue 22's dense warehouse
    .venv/bin/python bench/bench_planner.py --scene slanted --sizes 1000            # long slanted walls

Scenes (``--scene``, seeded): ``warehouse`` (rows of shelves, random agents ≥ 3.6 apart), ``dense`` (issue 22:
0.4·m racks, a third L-shaped — 400 racks and 1,882 vertices at m = 1000 — agents on a jittered 4r lattice in the
aisles), ``slanted`` (long diagonal walls with gaps, unit pillars between them).

``--full-first`` also times today's "first iteration" (the full m × m geodesic matrix and one scipy assignment)
for comparison; it is slow from m = 1000 up.

``--engine processes|dask [--workers N]`` plans with the geodesic columns on that engine (``plan(engine=)``:
large batches of columns on a process pool or a Dask LocalCluster, the graph shipped once per version).
``--columns-only`` times just that part, in one process and on one graph: the first tangent graph is built once,
then the first round of columns (every goal, as far as its nearest starts — the planner's largest request) is
computed locally and on each engine of ``--engines`` (default local, processes and dask with 2 workers),
interleaved ``--repeat`` times, and the lengths and trees are checked identical:

    .venv/bin/python bench/bench_planner.py --sizes 4000 --columns-only --repeat 2
    .venv/bin/python bench/bench_planner.py --sizes 1000 --engine processes --workers 2 --no-float

``--progress`` passes the child's stderr through with a line a minute (elapsed time, resident and peak memory,
the planner function the main thread is in): how far a long row got.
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
import shapely.geometry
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


#: dense warehouse: racks per agent (400 racks at m = 1000), the share of L-shaped racks, rack pitch (x, y)
DENSE_RACKS_PER_AGENT = 0.4
DENSE_L_SHARE = 1 / 3
DENSE_PITCH = (12.0, 16.0)
#: dense warehouse: agents on a 4r lattice, each site jittered by at most this in x and in y (2·√2·0.15 < 4 − 2√3·…:
#: two sites stay ≥ 4 − 0.43 > 3.46 apart, above the relaxed algorithm's separation 2√3)
LATTICE = 4.0
LATTICE_JITTER = 0.15


def dense_obstacles(m: int, rng) -> "tuple[list, float]":
    """The obstacle-dense warehouse of issue 22: 0.4·m racks on a square grid of pitch 12 × 16, a third of them
    L-shaped (a 2–3 × 7–9 upright with a 4 × 2 foot at its bottom or top, left or right), the rest rectangles:
    about 1,870 vertices at m = 1000."""
    n = max(1, int(round(DENSE_RACKS_PER_AGENT * m)))
    nx = int(np.ceil(np.sqrt(n * DENSE_PITCH[1] / DENSE_PITCH[0])))
    racks = []
    for k in range(n):
        x0 = 8.0 + (k % nx) * DENSE_PITCH[0] + 5.0
        y0 = 8.0 + (k // nx) * DENSE_PITCH[1] + 3.0
        w, h = 2 + int(rng.integers(0, 2)), 7 + int(rng.integers(0, 3))
        if rng.random() < DENSE_L_SHARE:
            foot_right, foot_bottom = bool(rng.integers(0, 2)), bool(rng.integers(0, 2))
            # an L: upright [x0, x0 + w] × [y0, y0 + h] and a foot of 4 × 2 on one side of its bottom or top
            fy0, fy1 = (y0, y0 + 2) if foot_bottom else (y0 + h - 2, y0 + h)
            fx0 = x0 + w if foot_right else x0 - 4
            shape = shapely.union(shapely.box(x0, y0, x0 + w, y0 + h), shapely.box(fx0, fy0, fx0 + 4, fy1))
            ring = shapely.geometry.polygon.orient(shapely.simplify(shape, 0)).exterior.coords[:-1]
            racks.append([(float(x), float(y)) for x, y in ring])  # 6 corners, counter-clockwise
        else:
            racks.append([(x0, y0), (x0 + w, y0), (x0 + w, y0 + h), (x0, y0 + h)])
    ny = (n + nx - 1) // nx
    side = float(np.ceil(16.0 + max(nx * DENSE_PITCH[0], ny * DENSE_PITCH[1])))
    return racks, side


def dense_instance(m: int, seed: int) -> Instance:
    """Issue 22's obstacle-dense warehouse: :func:`dense_obstacles`, and the 2m starts and goals drawn (seeded)
    from the sites of a jittered 4r lattice in the aisles (≥ CLEARANCE from every rack and the walls)."""
    rng = np.random.default_rng(seed)
    racks, side = dense_obstacles(m, rng)
    xs = np.arange(LATTICE / 2, side - CLEARANCE, LATTICE)
    X, Y = np.meshgrid(xs, xs, indexing="ij")
    sites = np.stack([X.ravel(), Y.ravel()], axis=1)
    sites = np.round(sites + rng.uniform(-LATTICE_JITTER, LATTICE_JITTER, size=sites.shape), 2)
    inside = np.all((sites >= CLEARANCE) & (sites <= side - CLEARANCE), axis=1)
    tree = shapely.STRtree([shapely.Polygon(p) for p in racks])
    pts = shapely.points(sites)
    near = tree.query(pts, predicate="dwithin", distance=CLEARANCE)
    clear = inside.copy()
    clear[near[0]] = False
    free = sites[clear]
    if len(free) < 2 * m:
        raise ValueError(f"dense warehouse: only {len(free)} lattice sites for {2 * m} starts and goals")
    pick = free[rng.permutation(len(free))[:2 * m]]
    return _instance(f"dense_m{m}_s{seed}", racks, pick[:m], pick[m:], side)


def _instance(name, obstacles, starts, goals, side) -> Instance:
    def txt(v):
        return f"{int(round(v * 100))}/100"

    obj = {"name": name, "radius": 1,
           "obstacles": [[[txt(x), txt(y)] for x, y in p] for p in obstacles],
           "starts": [[txt(x), txt(y)] for x, y in starts], "goals": [[txt(x), txt(y)] for x, y in goals],
           "bounds": [[0, 0], [int(side), int(side)]]}
    return Instance.from_json(obj)


def slanted_walls(side: float, rng) -> list:
    """Long slanted walls: parallel strips of width 1 across the map at a slope of about 1/2 (jittered), with a
    gap of 12 somewhere in each — edges whose bounding boxes cover a large part of the map — and unit pillars
    every 9 units between them (≥ 4 from the walls), whose many short edges make the blocker grid fine."""
    walls = []
    for y0 in np.arange(10.0, side - 10.0, 22.0):
        slope = 0.5 + 0.01 * int(rng.integers(-5, 6))
        gap = float(rng.integers(10, int(side) - 22))
        for xa, xb in ((4.0, gap), (gap + 12.0, side - 4.0)):
            if xb - xa < 4:
                continue
            ya, yb = y0 + slope * (xa - 4.0), y0 + slope * (xb - 4.0)
            ya, yb = min(ya, side - 6.0), min(yb, side - 6.0)
            if yb - ya < 2:
                continue
            walls.append([(xa, ya), (xb, yb), (xb, yb + 1.0), (xa, ya + 1.0)])
    wall_shapes = shapely.union_all([shapely.Polygon(w) for w in walls])
    pillars = []
    for x in np.arange(8.0, side - 8.0, 9.0):
        for y in np.arange(8.0, side - 8.0, 9.0):
            if shapely.distance(wall_shapes, shapely.box(x, y, x + 1, y + 1)) >= 4.0:
                pillars.append([(x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1)])
    return walls + pillars


def random_instance(m: int, seed: int, obstacles_of=obstacle_map) -> Instance:
    """Random starts and goals (≥ SEPARATION apart, ≥ CLEARANCE from the obstacles) on a map ``obstacles_of``."""
    rng = np.random.default_rng(seed)
    side = float(np.ceil(np.sqrt(2 * m * 40.0)))
    obstacles = obstacles_of(side, rng)
    shapes = shapely.polygons([np.array(p, dtype=float) for p in obstacles]) if obstacles else []
    shape_tree = shapely.STRtree(shapes) if len(shapes) else None
    pts = []
    tree_pts = np.zeros((0, 2))
    while len(pts) < 2 * m:
        cand = np.round(rng.uniform(CLEARANCE, side - CLEARANCE, size=(4 * m, 2)), 2)
        if len(shapes):
            # the same test as min over the shapes of the distance ≥ CLEARANCE, measured only for the pairs an
            # R-tree finds within CLEARANCE + 0.01 (the others are farther, so they pass): not shapes × candidates
            # distances (3,465 × 40,000 at m = 10,000, most of the instance's making)
            pts_c = shapely.points(cand)
            ci, si = shape_tree.query(pts_c, predicate="dwithin", distance=CLEARANCE + 0.01)
            near = shapely.distance(pts_c[ci], shapes[si]) < CLEARANCE
            keep = np.ones(len(cand), dtype=bool)
            keep[ci[near]] = False
            cand = cand[keep]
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
    name = "bench" if obstacles_of is obstacle_map else obstacles_of.__name__
    return _instance(f"{name}_m{m}_s{seed}", obstacles, pts[:m], pts[m:], side)


#: the scenes of ``--scene``: m, seed → instance
SCENES = {"warehouse": random_instance, "dense": dense_instance,
          "slanted": lambda m, seed: random_instance(m, seed, slanted_walls)}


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


def watch(every: float = 60.0) -> None:
    """A daemon thread writing to stderr, every ``every`` seconds, the elapsed time, this process's resident and
    peak memory (/proc/self/status) and the innermost planner function the main thread is running."""
    import threading
    import traceback

    t0 = time.perf_counter()
    main = threading.main_thread().ident

    def status():
        mem = {}
        with open("/proc/self/status") as fh:
            for line in fh:
                if line.startswith(("VmRSS:", "VmHWM:")):
                    mem[line.split(":")[0]] = int(line.split()[1]) // 1024
        frames = traceback.extract_stack(sys._current_frames().get(main))
        ours = [f"{Path(f.filename).stem}.{f.name}" for f in frames if "/planner/" in f.filename]
        return (f"[watch] {time.perf_counter() - t0:7.0f} s  rss {mem.get('VmRSS', 0)} MB  peak "
                f"{mem.get('VmHWM', 0)} MB  in {' > '.join(ours[-3:]) or frames[-1].name}")

    def loop():
        while True:
            time.sleep(every)
            print(status(), file=sys.stderr, flush=True)

    threading.Thread(target=loop, daemon=True).start()


def _engine(name, workers):
    """An entered amapf_verify.engines.Engine (None for local)."""
    if name in (None, "local"):
        return None
    from amapf_verify.engines import Engine

    return Engine(name, workers=workers).__enter__()


def one_run(m, kernel, seed, algorithm, check, full_first, scene="warehouse", engine=None, workers=None,
            progress=False, trace=None) -> dict:
    """Plan (and check) one instance in this process; the row of the table.  ``trace`` (default: ``check``)
    records the planner's trace — the certificates the check re-verifies; the float run of a pair records it too
    without checking it, so that the two kernels of the exact/float ratio do the same work."""
    from amapf_verify.certify import certify
    from amapf_verify.certify.optimality import check_trace_certificates
    from amapf_verify.model import load_plan

    planner.check_requirements(embedded.load("open_field"), "relaxed")  # imports outside the timings
    inst = SCENES[scene](m, seed)
    if progress:
        watch()
    eng = _engine(engine, workers)
    try:
        res = planner.plan(inst, algorithm, kernel, trace=check if trace is None else trace, progress=progress,
                           engine=eng)
    finally:
        if eng is not None:
            eng.close()
    row = {"scene": scene, "m": m, "kernel": kernel, "engine": engine or "local", "workers": workers,
           "solved": res.solved, "error": res.error, "plan": round(res.seconds, 2),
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


def columns_run(m, seed, scene, engines, workers, repeat) -> dict:
    """``--columns-only``: one graph, the first round of columns on each engine, interleaved; identical?"""
    from planner.algorithm import COLUMN_BATCH, _Planner
    from planner.columns import columns, graph_arrays

    import threading

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from bench_planner_memory import sample

    planner.check_requirements(embedded.load("open_field"), "relaxed")
    inst = SCENES[scene](m, seed)
    places, stop = {}, threading.Event()  # where the build's memory peaks (bench_planner_memory's sampler)
    sampler = threading.Thread(target=sample, args=(0.5, stop, places), daemon=True)
    sampler.start()
    t0 = time.perf_counter()
    p = _Planner(inst, "relaxed", "exact", False, False)
    g = p._graph()
    build = time.perf_counter() - t0
    stop.set()
    sampler.join()
    build_peak = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
    rows = [g.starts.index(s) for s in p.rem_starts]
    limits = {q: p._first_limit(q) for q in p.rem_goals}
    order = sorted(p.rem_goals, key=lambda q: limits[q])  # as compute_columns(first=True) batches them
    batches = [order[lo:lo + COLUMN_BATCH] for lo in range(0, len(order), COLUMN_BATCH)]
    b_cols = [[g.goals.index(q) for q in b] for b in batches]
    b_lims = [max(limits[q] for q in b) for b in batches]
    shipped = {k: int(v.nbytes) for k, v in graph_arrays(g).items()}
    row = {"scene": scene, "m": m, "nodes": int(g.N), "edges": int(g.T.nnz), "graph_build": round(build, 2),
           "columns": len(order), "batches": len(batches), "shipped_mb": round(sum(shipped.values()) / 2 ** 20, 1),
           "workers": workers, "build_peak_mb": build_peak,
           "build_places": [{"where": k, "peak_rss_mb": v[0], "seconds": round(v[1], 1)}
                            for k, v in sorted(places.items(), key=lambda kv: -kv[1][0])[:6]], "runs": {}}
    reference = None
    for name in engines:
        row["runs"][name] = {"seconds": [], "ship": [], "start": None}
    started = {}
    try:
        for name in engines:
            t0 = time.perf_counter()
            started[name] = _engine(name, workers)
            row["runs"][name]["start"] = round(time.perf_counter() - t0, 2)
        for _ in range(repeat):
            for name in engines:
                eng = started[name]
                t0 = time.perf_counter()
                if eng is None:
                    got = [columns(g, rows, c, lim) for c, lim in zip(b_cols, b_lims)]
                    got = [(L, [(t.nodes, t.parent) for t in trees]) for L, trees in got]
                    ship = 0.0
                else:
                    p.engine, p._shipped, p.counters, p.phases = eng, None, {}, {}
                    got = p._columns_on_engine(g, rows, b_cols, b_lims)
                    ship = p.phases.get("engine_ship", 0.0)
                    p._unship()
                row["runs"][name]["seconds"].append(round(time.perf_counter() - t0, 2))
                row["runs"][name]["ship"].append(round(ship, 3))
                if any(x is None for x in got):
                    row["runs"][name]["identical"] = False
                    continue
                if reference is None:
                    reference = got
                same = all(np.array_equal(a[0], b[0]) and all(np.array_equal(x[0], y[0]) and np.array_equal(x[1], y[1])
                                                                for x, y in zip(a[1], b[1]))
                           for a, b in zip(got, reference))
                row["runs"][name]["identical"] = row["runs"][name].get("identical", True) and bool(same)
    finally:
        for eng in started.values():
            if eng is not None:
                eng.close()
    base = min(row["runs"][engines[0]]["seconds"])
    for name in engines:
        row["runs"][name]["speedup"] = round(base / min(row["runs"][name]["seconds"]), 2)
    row["peak_mb"] = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
    return row


def _child(m, kernel, args) -> dict:
    cmd = [sys.executable, __file__, "--one", str(m), kernel, "--seed", str(args.seed), "--algorithm", args.algorithm,
           "--scene", args.scene, "--engine", args.engine] + (["--workers", str(args.workers)] if args.workers else [])
    # float plans are timed for the ratio only: not checked, but with the exact run's trace (the same work)
    cmd += [] if args.check and kernel == "exact" else ["--no-check"] + (["--trace"] if args.check else [])
    cmd += ["--full-first"] if args.full_first else []
    cmd += ["--progress"] if args.progress else []
    if args.columns_only:
        cmd += ["--columns-only", "--repeat", str(args.repeat), "--engines", *args.engines]
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=None if args.progress else subprocess.PIPE, text=True)
    if out.returncode != 0:
        return {"m": m, "kernel": kernel, "solved": False,
                "error": (out.stderr or "").strip().splitlines()[-1:] or f"exit status {out.returncode}"}
    return json.loads(out.stdout.strip().splitlines()[-1])


def table(rows) -> str:
    head = ("| m | first iteration | plan | plan / first | check | certificates (proved/ties/rejected) | peak MB "
            "| columns (recomputed) | graph builds | assignment rounds | dual widenings | paths "
            "| path decisions (construction/exact) | exact/float |")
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
            f"{r.get('phases', {}).get('paths', '—')} s | "
            f"{c.get('path_decisions', '—')} ({c.get('path_decisions_construction', '—')}/"
            f"{c.get('path_decisions_exact', '—')}) | "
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
    ap.add_argument("--scene", choices=sorted(SCENES), default="warehouse",
                    help="warehouse (rows of shelves, random agents), dense (issue 22: 400 racks per 1000 agents, a "
                         "third L-shaped, agents on a jittered 4r lattice) or slanted (long diagonal walls)")
    ap.add_argument("--algorithm", default="relaxed")
    ap.add_argument("--no-float", dest="float", action="store_false", help="skip the float runs (no ratio)")
    ap.add_argument("--no-check", dest="check", action="store_false", help="skip the certifier and certificates")
    ap.add_argument("--full-first", action="store_true", help="also time the full-matrix first iteration")
    ap.add_argument("--trace", action="store_true", help=argparse.SUPPRESS)  # --one: record the trace, unchecked
    ap.add_argument("--engine", choices=("local", "processes", "dask"), default="local",
                    help="where the planner's large batches of geodesic columns run (default local)")
    ap.add_argument("--workers", type=int, default=None, help="engine workers (default 2 with --columns-only)")
    ap.add_argument("--columns-only", action="store_true",
                    help="time only the first round of columns on one graph, on each of --engines")
    ap.add_argument("--engines", nargs="+", default=["local", "processes", "dask"])
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--progress", action="store_true", help="the child's stderr through, a status line a minute")
    ap.add_argument("--one", nargs=2, metavar=("M", "KERNEL"), help=argparse.SUPPRESS)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    if args.columns_only and args.workers is None:
        args.workers = 2
    if args.one:
        if args.columns_only:
            print(json.dumps(columns_run(int(args.one[0]), args.seed, args.scene, args.engines, args.workers,
                                         args.repeat)))
            return 0
        row = one_run(int(args.one[0]), args.one[1], args.seed, args.algorithm, args.check, args.full_first,
                      args.scene, args.engine, args.workers, args.progress, args.check or args.trace)
        print(json.dumps(row))
        return 0
    rows = []
    for m in args.sizes:
        if args.columns_only:
            row = _child(m, "exact", args)
            print(json.dumps(row), flush=True)
            continue
        for kernel in ("exact", "float") if args.float else ("exact",):
            row = _child(m, kernel, args)
            rows.append(row)
            print(json.dumps(row), flush=True, file=sys.stdout if args.json else sys.stderr)
    if not args.json and not args.columns_only:
        print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
