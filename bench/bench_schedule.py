"""Benchmark of the concurrent scheduler (issue 13): makespan against the lower bound, and the time to schedule
and certify against the sequential ``check`` of the same plan, measured in one run.

For every instance: plan (the planner, exact kernel; ``--float-from`` switches large sizes to float, whose plans
are snapped exactly and certified like any other), certify the sequential plan, schedule it, certify the timed plan.
Reported: sequential time Σ|γ_i|, makespan, lower bound max_i |γ_i|, makespan / lower bound, Σ|γ| / makespan,
seconds, (schedule + certify) / sequential check, the certifier's ``undecided`` count (how often a budget ran out).

Instances: the embedded ones; the planner benchmark's warehouse (``bench_planner.random_instance``: shelves, 40
units of area per start or goal) at every size and seed; and a crowded warehouse (the same shelves, ``--crowded``
units of area per point, default 26); and two rooms joined by one door (``doorway_instance``), where every robot
must pass the same door.

    .venv/bin/python bench/bench_schedule.py [--sizes 50 100 200] [--seeds 2] [--movingai MAP SCEN]
                                             [--no-random] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import planner  # noqa: E402
from bench_planner import CLEARANCE, SEPARATION, obstacle_map, random_instance  # noqa: E402
from amapf_verify.model import embedded  # noqa: E402

from amapf_verify.certify import certify  # noqa: E402
from amapf_verify.model import Instance, load_plan, plan_output_json  # noqa: E402
from amapf_verify.schedule import schedule  # noqa: E402


def crowded_instance(m: int, seed: int, area_per_point: float) -> Instance:
    """The planner benchmark's shelves with starts and goals packed at ``area_per_point`` (separation 3.6, clearance
    2.3 as there); coordinates exact hundredths."""
    import shapely

    rng = np.random.default_rng(seed)
    side = float(np.ceil(np.sqrt(2 * m * area_per_point)))
    shelves = obstacle_map(side, rng)
    shapes = [shapely.Polygon(p) for p in shelves]
    pts: list = []
    for _ in range(200):
        cand = np.round(rng.uniform(CLEARANCE, side - CLEARANCE, size=(8 * m, 2)), 2)
        if shapes:
            d = np.min(np.stack([shapely.distance(shapely.points(cand), s) for s in shapes]), axis=0)
            cand = cand[d >= CLEARANCE]
        for p in cand:
            if len(pts) >= 2 * m:
                break
            if not pts or not cKDTree(np.array(pts)).query_ball_point(p, SEPARATION):
                pts.append(p)
        if len(pts) >= 2 * m:
            break
    if len(pts) < 2 * m:
        raise RuntimeError(f"could not place {2 * m} points at {area_per_point} per point")
    order = rng.permutation(2 * m)
    pts = np.array(pts)[order]

    def txt(v):
        return f"{int(round(v * 100))}/100"

    return Instance.from_json({"name": f"crowded_m{m}_s{seed}", "radius": 1,
                               "obstacles": [[[txt(x), txt(y)] for x, y in p] for p in shelves],
                               "starts": [[txt(x), txt(y)] for x, y in pts[:m]],
                               "goals": [[txt(x), txt(y)] for x, y in pts[m:]],
                               "bounds": [[0, 0], [int(side), int(side)]]})


def doorway_instance(m: int, door: int = 6) -> Instance:
    """Two rooms joined by one door (``door`` wide, in units of r = 1): m starts on a grid in the left room, m goals
    on a grid in the right — every robot passes the door, so robots really queue.  Spacing 4 (≥ 2√3), clearance
    ≥ 3 (≥ √5)."""
    cols = max(1, int(np.ceil(np.sqrt(m / 2))))
    rows = int(np.ceil(m / cols))
    room_w, height = 4 * cols + 2, 4 * rows + 2
    wall_x0, wall_x1 = room_w, room_w + 2
    width = wall_x1 + room_w
    mid = height / 2
    lo, hi = mid - door / 2, mid + door / 2
    obstacles = [[[wall_x0, 0], [wall_x1, 0], [wall_x1, lo], [wall_x0, lo]],
                 [[wall_x0, hi], [wall_x1, hi], [wall_x1, height], [wall_x0, height]]]
    grid = [(3 + 4 * c, 3 + 4 * r) for r in range(rows) for c in range(cols)][:m]
    starts = [[x, y] for x, y in grid]
    goals = [[wall_x1 + x, y] for x, y in grid]
    return Instance.from_json({"name": f"doorway_m{m}", "radius": 1, "obstacles": obstacles, "starts": starts,
                               "goals": goals, "bounds": [[0, 0], [width, height]]})


def measure(name: str, inst: Instance, kernel: str) -> dict:
    t0 = time.perf_counter()
    res = planner.plan(inst, kernel=kernel)
    t_plan = time.perf_counter() - t0
    if not res.solved:
        return {"instance": name, "m": inst.m, "error": res.error}
    plan = load_plan(plan_output_json(res.plan, inst))
    t0 = time.perf_counter()
    seq_cert = certify(inst, plan, kernel="exact")
    t_check = time.perf_counter() - t0
    if not seq_cert.certified:
        return {"instance": name, "m": inst.m, "error": "sequential plan not certified"}
    out = schedule(inst, plan, check_input=False)
    row = out.summary()
    undecided = sum(v.check == "undecided" for v in out.certificate.violations)
    return {"instance": name, "m": inst.m, "kernel": kernel, **{k: row[k] for k in (
        "sequential_time", "makespan", "lower_bound", "ratio", "speedup", "certified", "repairs",
        "seconds_schedule", "seconds_certify", "near_sample_pairs")},
        "undecided": undecided, "seconds_plan": round(t_plan, 3), "seconds_check_sequential": round(t_check, 3),
        "schedule_certify_over_check": (row["seconds_schedule"] + row["seconds_certify"]) / t_check}


def print_row(r: dict) -> None:
    if "error" in r:
        print(f"{r['instance']:<22} m={r['m']:<4} {r['error']}", flush=True)
        return
    print(f"{r['instance']:<22} {r['m']:>4} {r['sequential_time']:>10.2f} {r['makespan']:>9.3f} "
          f"{r['lower_bound']:>9.3f} {r['ratio']:>7.4f} {r['speedup']:>8.2f} {r['seconds_check_sequential']:>8.3f} "
          f"{r['seconds_schedule']:>8.3f} {r['seconds_certify']:>8.3f} {r['schedule_certify_over_check']:>6.2f} "
          f"{r['undecided']:>4} {'yes' if r['certified'] else 'NO'}", flush=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[50, 100, 200])
    ap.add_argument("--seeds", type=int, default=2, help="random instances per size and family")
    ap.add_argument("--float-from", type=int, default=10 ** 9,
                    help="plan with the float kernel from this size up (default: never; float plans of m = 200 "
                         "failed the exact check in this run's tests — clearance 1 − 10⁻¹⁵ at obstacle corners)")
    ap.add_argument("--crowded", type=float, default=26.0, help="area per point of the crowded warehouse")
    ap.add_argument("--no-embedded", action="store_true")
    ap.add_argument("--movingai", nargs=2, metavar=("MAP", "SCEN"), help="also a MovingAI map and scenario "
                    "(the importer's default radius 1/5), e.g. bench/maps/room-64-64-8.map and its -random-1.scen")
    ap.add_argument("--movingai-agents", type=int, default=100, help="agents from the scenario (default 100)")
    ap.add_argument("--no-random", action="store_true", help="skip the warehouse and crowded families")
    ap.add_argument("--doorway-max", type=int, default=100,
                    help="largest size of the one-door rooms (planning them is slow: every path passes the door)")
    ap.add_argument("--json", metavar="OUT", help="write every row as JSON here")
    args = ap.parse_args(argv)
    print(f"{'instance':<22} {'m':>4} {'Σ|γ|':>10} {'makespan':>9} {'max|γ|':>9} {'ratio':>7} {'speedup':>8} "
          f"{'check s':>8} {'sched s':>8} {'cert s':>8} {'(s+c)/chk':>6} {'und':>4} cert")
    rows = []
    if not args.no_embedded:
        for name in embedded.names():
            rows.append(measure(name, embedded.load(name), "exact"))
            print_row(rows[-1])
    if args.movingai:
        from amapf_verify.importers.movingai import import_movingai

        obj = import_movingai(args.movingai[0], args.movingai[1], agents=args.movingai_agents)
        rows.append(measure(f"movingai_{Path(args.movingai[0]).stem}_{args.movingai_agents}",
                            Instance.from_json(obj), "exact"))
        print_row(rows[-1])
    for m in args.sizes:
        kernel = "float" if m >= args.float_from else "exact"
        for seed in range(1, 0 if args.no_random else args.seeds + 1):
            for name, inst in ((f"warehouse_m{m}_s{seed}", random_instance(m, seed)),
                               (f"crowded_m{m}_s{seed}", crowded_instance(m, seed, args.crowded))):
                rows.append(measure(name, inst, kernel))
                print_row(rows[-1])
        if m <= args.doorway_max:
            rows.append(measure(f"doorway_m{m}", doorway_instance(m), kernel))
            print_row(rows[-1])
    ok = [r for r in rows if "error" not in r]
    ratios = [r["ratio"] for r in ok]
    if ratios:
        print(f"\nmakespan / lower bound over {len(ratios)} instances: min {min(ratios):.4f}, median "
              f"{statistics.median(ratios):.4f}, max {max(ratios):.4f}; every timed plan certified: "
              f"{all(r['certified'] for r in ok)}; undecided pairs: {sum(r['undecided'] for r in ok)}; "
              f"repairs: {sum(r['repairs'] for r in ok)}")
        for m in args.sizes:
            sel = [r for r in ok if r["m"] == m]
            if sel:
                ratio_text = ", ".join(f"{r['ratio']:.3f}" for r in sel)
                cost_text = ", ".join(f"{r['schedule_certify_over_check']:.2f}" for r in sel)
                print(f"  m = {m}: ratio {ratio_text}; (schedule + certify) / sequential check {cost_text}")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
