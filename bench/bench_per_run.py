"""The per-run lemma checks (proofs/per_run.py) on polygon-heavy sweep families: their results, and their time
against another checkout's, in one run.

    # sameness: the check_trace JSON of every run, one line each (run it once per checkout, then cmp the files;
    # --separation 2.6 puts the runs below the bound, so that violation messages are compared too)
    PYTHONPATH=/work/wt/perrun-before .venv/bin/python bench/bench_per_run.py --dump before.jsonl
    .venv/bin/python bench/bench_per_run.py --dump after.jsonl
    # time: this checkout's per_run against BEFORE's, interleaved on the same tasks (whole sweep runs, run_one)
    .venv/bin/python bench/bench_per_run.py --before /work/wt/perrun-before --families wrap-tiles-corners \\
        --m 32,64 --obstacles 3 --seeds 3

Each task is a ``sweep --generate`` run (last-exit, exact kernel, separation 2√2, clearance √5).  ``--dump`` plans
every task and writes ``{"id", "result"}`` with ``result`` the check_trace output (sorted keys); the default grid is
the polygon-heavy families at small m.  ``--before DIR`` loads DIR/proofs/per_run.py as a second module and runs
``amapf_verify.sweep.run.run_one`` twice per task, once with each ``check_trace`` (the order alternates, the parse
cache is emptied first), checks that both give the same JSON on the run's trace, and prints the sums of
``t_lemma_checks`` and ``t_total`` and their ratios.  Timings are noisy on a shared machine: compare ratios.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import sys
import time
from pathlib import Path

import hypothesis  # noqa: F401  (first: its entry point imports our strategies)

import planner
import proofs.per_run as per_run
from amapf_verify.sweep.generate import family_instance
from amapf_verify.sweep.run import run_one

#: (family, obstacles) of the default grid: the families with polygons
DEFAULT_GRID = (("wrap-tiles", 2), ("wrap-tiles", 6), ("wrap-tiles-6", 4), ("wrap-tiles-corners", 0),
                ("wrap-tiles-corners", 3))


def tasks(grid, ms, seeds, separation="2sqrt2"):
    for family, obstacles in grid:
        for m in ms:
            for seed in range(seeds):
                inst = family_instance(family, m, separation, "sqrt5", obstacles, seed)
                tid = f"{family} m={m} separation={separation} obstacles={obstacles} seed={seed}"
                yield tid, inst, {"id": tid, "params": {"m": m, "obstacles": obstacles, "seed": seed},
                                  "instance": inst.to_json(), "algorithm": "last-exit", "kernel": "exact"}


def dump(out, grid, ms, seeds, separation) -> None:
    n = 0
    with open(out, "w") as fh:
        for tid, inst, _ in tasks(grid, ms, seeds, separation):
            try:
                res = planner.plan(inst, "last-exit", "exact", trace=True, check=False, progress=False,
                                   raise_errors=True)
            except planner.PlannerError as exc:  # no trace to check (stuck, no standalone goal): say so
                fh.write(json.dumps({"id": tid, "unsolved": type(exc).__name__}, sort_keys=True) + "\n")
                continue
            result = per_run.check_trace(res.trace, inst.to_json())
            fh.write(json.dumps({"id": tid, "result": result}, sort_keys=True) + "\n")
            n += 1
    print(f"{n} runs checked → {out} (per_run from {per_run.__file__})")


def load_before(path):
    spec = importlib.util.spec_from_file_location("per_run_before", Path(path) / "proofs" / "per_run.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def compare_times(before_dir, grid, ms, seeds) -> int:
    old = load_before(before_dir)
    new_check = per_run.check_trace
    sums = {"old": {"t_lemma_checks": 0.0, "t_total": 0.0}, "new": {"t_lemma_checks": 0.0, "t_total": 0.0}}
    differ = 0
    stats0 = dict(getattr(per_run, "FILTER_STATS", {}))
    for k, (tid, inst, task) in enumerate(tasks(grid, ms, seeds)):
        rows = {}
        for which in (("old", "new") if k % 2 == 0 else ("new", "old")):
            per_run.check_trace = old.check_trace if which == "old" else new_check
            if which == "new" and hasattr(per_run, "_num_cached"):
                per_run._num_cached.cache_clear()
            try:
                rows[which] = run_one(task)
            finally:
                per_run.check_trace = new_check
        same_row = all(rows["old"][c] == rows["new"][c] for c in ("status", "lemma_checked", "lemma_violations"))
        # the full JSON on one trace of the run
        res = planner.plan(inst, "last-exit", "exact", trace=True, check=False, progress=False, raise_errors=True) \
            if rows["new"]["solved"] else None
        same_json = res is None or (json.dumps(old.check_trace(res.trace, inst.to_json()), sort_keys=True)
                                    == json.dumps(new_check(res.trace, inst.to_json()), sort_keys=True))
        differ += not (same_row and same_json)
        for which in ("old", "new"):
            for col in sums[which]:
                sums[which][col] += rows[which][col] or 0.0
        print(f"{tid}: lemma checks {rows['old']['t_lemma_checks'] or 0:.3f} s → {rows['new']['t_lemma_checks'] or 0:.3f} s,"
              f" total {rows['old']['t_total']:.3f} s → {rows['new']['t_total']:.3f} s"
              f"{'' if same_row and same_json else '  DIFFERENT'}", flush=True)
    o, n = sums["old"], sums["new"]
    print(f"lemma checks: {o['t_lemma_checks']:.2f} s → {n['t_lemma_checks']:.2f} s "
          f"(× {o['t_lemma_checks'] / max(n['t_lemma_checks'], 1e-9):.1f} faster); "
          f"total: {o['t_total']:.2f} s → {n['t_total']:.2f} s (× {o['t_total'] / max(n['t_total'], 1e-9):.2f}); "
          f"share of the lemma checks in the total: {o['t_lemma_checks'] / o['t_total']:.0%} → "
          f"{n['t_lemma_checks'] / n['t_total']:.0%}")
    stats = getattr(per_run, "FILTER_STATS", {})
    print("filter:", {k: stats[k] - stats0.get(k, 0) for k in stats}, "load:", os.getloadavg())
    print("results differ on", differ, "tasks" if differ != 1 else "task")
    return 1 if differ else 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dump", help="write every run's check_trace JSON here (JSONL)")
    ap.add_argument("--before", help="a checkout whose proofs/per_run.py to time against")
    ap.add_argument("--families", help="comma-separated families (default: the polygon-heavy grid)")
    ap.add_argument("--obstacles", default=None, help="comma-separated obstacle counts (with --families)")
    ap.add_argument("--m", default="4,6,8,10,12", help="comma-separated agent counts")
    ap.add_argument("--seeds", type=int, default=12)
    ap.add_argument("--separation", default="2sqrt2",
                    help="the instances' separation (below 2sqrt2, e.g. 2.6, the lemma hypotheses fail: messages)")
    a = ap.parse_args(argv)
    ms = [int(x) for x in a.m.split(",")]
    if a.families:
        obstacles = [int(x) for x in (a.obstacles or "0").split(",")]
        grid = tuple((f, k) for f in a.families.split(",") for k in obstacles)
    else:
        grid = DEFAULT_GRID
    t0 = time.perf_counter()
    if a.dump:
        dump(a.dump, grid, ms, a.seeds, a.separation)
    rc = compare_times(a.before, grid, ms, a.seeds) if a.before else 0
    print(f"{time.perf_counter() - t0:.1f} s", file=sys.stderr)
    return rc


if __name__ == "__main__":
    sys.exit(main())
