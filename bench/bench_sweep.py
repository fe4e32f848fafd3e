"""Benchmark of `amapf-verify sweep` on the execution seam (a script, not a timed test).

Reports, measured in one run on this machine, for the same sweep (tiny generated instances: plan with the exact
kernel → certify → re-check → per-run lemma checks):

* instances per minute on the plain process pool (``--engine processes``) and on a Dask ``LocalCluster`` with 1 and
  with 2 workers (``--engine dask``), and the ratios between them;
* the scheduling overhead per task: wall × workers − Σ (the tasks' own time, measured inside the workers), per
  task — what dispatching, JSON transport and waiting cost on top of the work;
* the bare seam's cost per task: a trivial task (``json:loads``) through each engine;
* start-up: starting the LocalCluster, and the first tasks on fresh workers (each imports the planner stack),
  reported apart from the throughput (``--cold`` counts them in).

    .venv/bin/python bench/bench_sweep.py [--seeds 6] [--trivial 200] [--json OUT]

The machine's load average is printed beside the numbers: on a shared machine the 2-worker numbers scale with the
cores actually free.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time


def tasks(seeds: int) -> list:
    from amapf_verify.sweep.tasks import generated_tasks

    return generated_tasks([4, 8], ["3.3", "2sqrt3", "4"], ["sqrt5"], [0, 1], seeds, "relaxed", "exact", True)


def measure(engine, work: list, trivial: int) -> dict:
    from amapf_verify.sweep import run_sweep

    with tempfile.TemporaryDirectory() as out:
        # warm the workers up: every worker imports the planner stack on its first task
        t0 = time.perf_counter()
        list(engine.map("amapf_verify.sweep.run:run_one", {f"warm{k}": work[k] for k in range(engine_width(engine))}))
        warm = time.perf_counter() - t0
        summary = run_sweep(work, out, engine, table_format="csv")
        wall = summary["this_session"]["seconds"]  # the runs only (not the table and plots written after)
        rows = [json.loads(line) for line in open(os.path.join(out, "results.jsonl"), encoding="utf-8")]
    busy = sum(r["t_total"] for r in rows)
    width = engine_width(engine)
    t0 = time.perf_counter()
    list(engine.map("json:loads", {f"t{k}": "{}" for k in range(trivial)}))
    bare = (time.perf_counter() - t0) / trivial
    assert summary["status"]["error"] == summary["status"]["lost"] == 0, summary["status"]
    return {"engine": engine.name, "workers": width, "runs": len(rows), "wall": wall, "warm_up": warm,
            "per_minute": 60 * len(rows) / wall, "task_seconds": busy / len(rows),
            "overhead_per_task": (wall * width - busy) / len(rows), "bare_seam_per_task": bare,
            "incidents": engine.incidents.to_json()}


def engine_width(engine) -> int:
    return engine.describe().get("workers") or 1


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", type=int, default=6, help="seeds per grid point (the grid has 12 points)")
    parser.add_argument("--trivial", type=int, default=200, help="trivial tasks for the bare seam cost")
    parser.add_argument("--json", metavar="OUT", help="also write the numbers as JSON")
    args = parser.parse_args()

    from amapf_verify.engines import Engine

    work = tasks(args.seeds)
    import planner  # noqa: F401  (imported here once: the pool's forked processes inherit it, as Dask's
    import proofs.per_run  # noqa: F401   warmed-up workers have it — the throughput compares warm engines)

    results = []
    with Engine("processes", workers=2) as engine:
        results.append(measure(engine, work, args.trivial))
    for n in (1, 2):
        t0 = time.perf_counter()
        with Engine("dask", workers=n) as engine:
            start = time.perf_counter() - t0
            res = measure(engine, work, args.trivial)
        res["cluster_start"] = start
        results.append(res)

    load = os.getloadavg()
    print(f"bench_sweep: {len(work)} runs (m 4,8; separation 3.3, 2√3, 4; 0/1 obstacles; exact kernel), "
          f"load average {load[0]:.2f} on {os.cpu_count()} cores")
    print(f"{'engine':<18}{'runs/min':>10}{'s/task':>9}{'overhead/task':>15}{'bare seam/task':>16}"
          f"{'warm-up':>9}{'start':>8}")
    for r in results:
        label = f"{r['engine']} × {r['workers']}"
        print(f"{label:<18}{r['per_minute']:>10.1f}{r['task_seconds']:>9.3f}{r['overhead_per_task'] * 1000:>12.1f} ms"
              f"{r['bare_seam_per_task'] * 1000:>13.2f} ms{r['warm_up']:>8.1f}s"
              + (f"{r['cluster_start']:>7.1f}s" if "cluster_start" in r else f"{'—':>8}"))
    pool, d1, d2 = results
    print(f"ratios: dask×2 / dask×1 = {d2['per_minute'] / d1['per_minute']:.2f}, "
          f"dask×2 / processes×2 = {d2['per_minute'] / pool['per_minute']:.2f}, "
          f"dask×1 / processes×2 = {d1['per_minute'] / pool['per_minute']:.2f}")
    if args.json:
        from amapf_verify.jsonio import write_json

        write_json(args.json, {"runs": len(work), "load_average": load, "cores": os.cpu_count(),
                               "results": results})


if __name__ == "__main__":
    main()
