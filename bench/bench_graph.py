"""Benchmark of the planner's first distance matrix: the tangent graph of F and Dijkstra from every goal.

For each instance — the warehouse instances of ``bench_planner.py`` (``--sizes``) and MovingAI maps imported from
``bench/maps`` (``--maps``, see bench/maps/README.md) — it reports the free space's set-up (wrap vertices, decided
exactly), the tangent graph's nodes and edges, the time to build it, the time of Dijkstra from every goal, and the
candidate edges the accelerator tested.  With ``--before DIR`` (a checkout of an older planner, e.g.
``git worktree add /tmp/before <commit>``) the same matrix is computed by that planner in a child process of the same
run and the two are compared: sizes, times as ratios, and the largest difference between the matrices.

    .venv/bin/python bench/bench_graph.py [--sizes 100 200 400] [--maps room100 berlin20 berlin100] [--before DIR]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
MAP_CASES = {"room100": ("room-64-64-8", 100), "berlin20": ("Berlin_1_256", 20), "berlin100": ("Berlin_1_256", 100)}


def instance_json(case: str, maps: Path) -> dict:
    sys.path.insert(0, str(ROOT))
    if case.startswith("warehouse"):
        sys.path.insert(0, str(ROOT / "bench"))
        from bench_planner import random_instance

        return random_instance(int(case[len("warehouse"):]), 1).to_json()
    from amapf_verify.importers.movingai import import_movingai

    stem, agents = MAP_CASES[case]
    return import_movingai(maps / f"{stem}.map", maps / f"{stem}-random-1.scen", agents=agents)


def first_matrix(instance_path: str, matrix_path: str, kernel: str) -> dict:
    """Run in the planner checkout on sys.path[0]: the first matrix of the instance, saved to matrix_path."""
    from amapf_verify.model import Instance
    from amapf_verify.numbers import get_kernel
    from planner.freespace import FreeSpace
    from planner.geodesics import TangentGraph

    inst = Instance.from_json(json.loads(Path(instance_path).read_text()))
    m = inst.m
    t0 = time.perf_counter()
    fs = FreeSpace(get_kernel(kernel), inst)
    t1 = time.perf_counter()
    g = TangentGraph(fs, range(m), range(m))
    t2 = time.perf_counter()
    D = g.lengths(list(range(m)), list(range(m)))
    t3 = time.perf_counter()
    np.save(matrix_path, D)
    return {"wraps": len(fs.wrap_vertices), "nodes": int(g.N), "edges": int(g.n_edges),
            "free_space_s": t1 - t0, "graph_s": t2 - t1, "dijkstra_s": t3 - t2}


def run_in(checkout: Path, instance_path: str, matrix_path: str, kernel: str) -> dict:
    code = ("import sys, json; sys.path.insert(0, sys.argv[1]); sys.path.insert(1, sys.argv[2]);"
            "from bench_graph import first_matrix;"
            "print(json.dumps(first_matrix(sys.argv[3], sys.argv[4], sys.argv[5])))")
    out = subprocess.run([sys.executable, "-c", code, str(checkout), str(ROOT / "bench"), instance_path, matrix_path,
                          kernel], capture_output=True, text=True, cwd=checkout)
    if out.returncode != 0:
        return {"error": out.stderr.strip().splitlines()[-1] if out.stderr.strip() else f"exit {out.returncode}"}
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="*", default=[100, 200, 400])
    ap.add_argument("--maps", nargs="*", choices=sorted(MAP_CASES), default=[])
    ap.add_argument("--maps-dir", type=Path, default=ROOT / "bench" / "maps")
    ap.add_argument("--kernel", default="exact")
    ap.add_argument("--before", type=Path, help="an older planner checkout to compare with, in the same run")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    cases = [f"warehouse{m}" for m in args.sizes] + list(args.maps)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for case in cases:
            ipath = str(Path(tmp) / f"{case}.json")
            Path(ipath).write_text(json.dumps(instance_json(case, args.maps_dir)))
            row = {"case": case, "after": run_in(ROOT, ipath, str(Path(tmp) / "after.npy"), args.kernel)}
            if args.before is not None:
                row["before"] = run_in(args.before, ipath, str(Path(tmp) / "before.npy"), args.kernel)
                if "error" not in row["before"] and "error" not in row["after"]:
                    a, b = np.load(Path(tmp) / "after.npy"), np.load(Path(tmp) / "before.npy")
                    both = np.isfinite(a) & np.isfinite(b)
                    row["same_reachability"] = bool(np.array_equal(np.isfinite(a), np.isfinite(b)))
                    row["max_abs_difference"] = float(np.max(np.abs(a[both] - b[both]))) if both.any() else 0.0
            rows.append(row)
            if args.json:
                print(json.dumps(row), flush=True)
                continue
            aft, bef = row["after"], row.get("before")

            def fmt(r):
                if "error" in r:
                    return f"error: {r['error']}"
                return (f"wraps {r['wraps']:5d}  nodes {r['nodes']:7d}  edges {r['edges']:7d}  free space "
                        f"{r['free_space_s']:6.2f}s  graph {r['graph_s']:7.2f}s  dijkstra {r['dijkstra_s']:6.2f}s")

            print(f"{case:14s} after  {fmt(aft)}", flush=True)
            if bef is not None:
                print(f"{'':14s} before {fmt(bef)}", flush=True)
                if "error" not in bef and "error" not in aft:
                    fm = lambda r: r["graph_s"] + r["dijkstra_s"]  # noqa: E731
                    print(f"{'':14s} ratio before/after: nodes {bef['nodes'] / aft['nodes']:.2f}  graph "
                          f"{bef['graph_s'] / aft['graph_s']:.2f}  dijkstra {bef['dijkstra_s'] / aft['dijkstra_s']:.2f}"
                          f"  first matrix {fm(bef) / fm(aft):.2f}  same reachability {row['same_reachability']}"
                          f"  max |Δ| {row['max_abs_difference']:.2e}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
