"""Where the planner's memory goes: one plan (bench_planner's scenes) with a sampler thread that reads this
process's resident memory (/proc/self/status VmRSS) every ``--every`` seconds together with the main thread's
innermost planner frames, then the sizes of what the planner holds at the end (D and its stamps, the kept
shortest-path trees, the graph versions they keep alive, the tangent-graph candidates).

    .venv/bin/python bench/bench_planner_memory.py --m 1000 [--scene warehouse] [--every 0.2] [--top 12]

The table: for each place (the innermost three planner functions on the stack), the highest resident memory
sampled while the main thread was there and how long it was there — the peak's owner is the first row.
Sampling sees resident memory, not allocations: a temporary that lives between two samples is missed (lower
``--every``), and memory freed to the allocator but not to the system still counts.
"""

from __future__ import annotations

import argparse
import json
import resource
import sys
import threading
import time
import traceback
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_planner import SCENES  # noqa: E402


def _rss_mb() -> int:
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) // 1024
    return 0


def sample(every: float, stop: threading.Event, out: dict) -> None:
    main = threading.main_thread().ident
    last = time.perf_counter()
    while not stop.wait(every):
        frames = traceback.extract_stack(sys._current_frames().get(main))
        ours = [f"{Path(f.filename).stem}.{f.name}" for f in frames if "/planner/" in f.filename]
        key = " > ".join(ours[-3:]) or "(outside the planner)"
        now = time.perf_counter()
        rss = _rss_mb()
        peak, seconds = out.get(key, (0, 0.0))
        out[key] = (max(peak, rss), seconds + now - last)
        last = now


def nbytes(x) -> int:
    if isinstance(x, np.ndarray):
        return x.nbytes
    if isinstance(x, dict):
        return sum(nbytes(v) for v in x.values())
    if isinstance(x, (list, tuple)):
        return sum(nbytes(v) for v in x)
    return 0


def held(p) -> dict:
    """Sizes (MB) of what the planner holds now."""
    mb = lambda b: round(b / 2 ** 20, 1)  # noqa: E731
    trees = [t for t in p.col_tree.values() if t is not None]
    done = set(range(p.m)) - set(p.rem_goals)
    graphs = {id(t.graph): t.graph for t in trees}
    if p.graph is not None:
        graphs[id(p.graph)] = p.graph
    g_bytes = {}
    for g in graphs.values():
        for name, v in vars(g).items():
            if name in ("fs", "K", "_points"):
                continue
            g_bytes[name] = g_bytes.get(name, 0) + (nbytes(v) if not hasattr(v, "data") or isinstance(v, np.ndarray)
                                                    else v.data.nbytes + v.indices.nbytes + v.indptr.nbytes)
    cand = p.candidates
    return {"D_and_stamps": mb(p.D.nbytes + p.exact_at.nbytes), "trees": len(trees),
            "trees_mb": mb(sum(t.nbytes for t in trees)),
            "trees_of_filled_goals": sum(1 for q, t in p.col_tree.items() if t is not None and q in done),
            "graph_versions_alive": len(graphs), "graph_arrays_mb": {k: mb(v) for k, v in sorted(g_bytes.items(),
                                                                                           key=lambda kv: -kv[1])[:8]},
            "candidates_mb": mb(sum(nbytes(v) for v in vars(cand).values())) if cand is not None else 0,
            "path_cache": len(p.path_cache), "exact_points": len(p.point_cache)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--m", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--scene", choices=sorted(SCENES), default="warehouse")
    ap.add_argument("--every", type=float, default=0.2)
    ap.add_argument("--top", type=int, default=12)
    args = ap.parse_args(argv)
    from planner.algorithm import _Planner

    inst = SCENES[args.scene](args.m, args.seed)
    places: dict = {}
    stop = threading.Event()
    thread = threading.Thread(target=sample, args=(args.every, stop, places), daemon=True)
    t0 = time.perf_counter()
    base = _rss_mb()
    thread.start()
    p = _Planner(inst, "relaxed", "exact", False, False)
    p.run()
    stop.set()
    thread.join()
    out = {"scene": args.scene, "m": args.m, "seconds": round(time.perf_counter() - t0, 1), "rss_before_mb": base,
           "peak_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024), "held_at_end": held(p),
           "counters": p.counters,
           "places": [{"where": k, "peak_rss_mb": v[0], "seconds": round(v[1], 1)}
                      for k, v in sorted(places.items(), key=lambda kv: -kv[1][0])[:args.top]]}
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
