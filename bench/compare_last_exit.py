"""Cost of ``last-exit`` against ``relaxed`` on instances both accept (separation 2√3·r, clearance √5·r).

Both algorithms plan each instance with the exact kernel; both plans are certified exactly; the table compares
cost, the lower bound (the first min-sum assignment: the same for both) and the step counts.  The two differ only
from the first step whose exit point lies inside B(τ, 2r) (relaxed: 6(b); last-exit: the exit point itself).

    .venv/bin/python bench/compare_last_exit.py --out reports/last-exit/compare-relaxed.json

Instances: the sweep's generated packings at 2√3 (m 4–24, 0/1/3 rectangles, seeds) and the σ₀ families of
``bench/sweep_last_exit.py`` re-drawn at separation² = 12 (corner wraps, mixed-polygon scenes, swapped blocks,
fig. 5 6(b) configurations).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

import hypothesis  # noqa: F401


import planner
from amapf_verify import strategies as S
from amapf_verify.certify import certify
from amapf_verify.model import load_plan
from amapf_verify.sweep.generate import generated_instance

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from sweep_last_exit import _drawn  # noqa: E402


def instances(seeds: int):
    out = [("hex", generated_instance(m, "2sqrt3", "sqrt5", obs, seed))
           for m in (4, 8, 16, 24) for obs in (0, 1, 3) for seed in range(seeds)]
    out += [("corner", i) for i in _drawn(S.corner_wrap_instances(max_agents=6), 4 * seeds, "cmp_corner")]
    out += [("scene", i) for i in _drawn(S.scene_instances(max_agents=8), 4 * seeds, "cmp_scene")]
    out += [("swap", i) for i in _drawn(S.swapped_blocks(max_rows=5, max_cols=5), 4 * seeds, "cmp_swap")]
    out += [("fig5", i) for i in _drawn(S.fig5_instances("6b"), 4 * seeds, "cmp_fig5")]
    return out


def run(family, inst) -> dict:
    row = {"family": family, "name": inst.name, "m": inst.m}
    for alg in ("relaxed", "last-exit"):
        t0 = time.perf_counter()
        res = planner.plan(inst, alg, "exact", progress=False)
        row[f"{alg}_seconds"] = round(time.perf_counter() - t0, 3)
        row[f"{alg}_solved"] = res.solved
        if not res.solved:
            row[f"{alg}_error"] = (res.error or "")[:200]
            continue
        row[f"{alg}_cost"] = res.cost
        row[f"{alg}_lower_bound"] = res.lower_bound
        row[f"{alg}_steps"] = res.steps
        row[f"{alg}_within_bound"] = res.cost_bound_ok
        row[f"{alg}_certified"] = certify(inst, load_plan(res.plan.to_json("exact")), kernel="exact").certified
    return row


def summary(rows) -> dict:
    both = [r for r in rows if r.get("relaxed_solved") and r.get("last-exit_solved")]
    diff = [r["last-exit_cost"] - r["relaxed_cost"] for r in both]
    with6b = [r for r in both if r["relaxed_steps"]["6b"] > 0]
    d6 = [r["last-exit_cost"] - r["relaxed_cost"] for r in with6b]
    gap = lambda a, rs: [(r[f"{a}_cost"] - r[f"{a}_lower_bound"]) / r["m"] for r in rs]  # noqa: E731
    return {"instances": len(rows), "both_solved": len(both),
            "both_certified": sum(bool(r["relaxed_certified"] and r["last-exit_certified"]) for r in both),
            "both_within_4mr": sum(bool(r["relaxed_within_bound"] and r["last-exit_within_bound"]) for r in both),
            "with_relaxed_6b": len(with6b),
            "last_exit_cheaper": sum(d < -1e-9 for d in diff), "equal": sum(abs(d) <= 1e-9 for d in diff),
            "relaxed_cheaper": sum(d > 1e-9 for d in diff),
            "cost_difference_on_6b_instances": {"mean": statistics.mean(d6) if d6 else None,
                                                "min": min(d6) if d6 else None, "max": max(d6) if d6 else None},
            "gap_per_m": {"relaxed_mean": statistics.mean(gap("relaxed", both)) if both else None,
                          "last_exit_mean": statistics.mean(gap("last-exit", both)) if both else None,
                          "relaxed_max": max(gap("relaxed", both), default=None),
                          "last_exit_max": max(gap("last-exit", both), default=None)}}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds", type=int, default=10)
    args = ap.parse_args(argv)
    rows = [run(f, i) for f, i in instances(args.seeds)]
    out = {"format": "amapf-verify-compare/1", "command": "bench/compare_last_exit.py --seeds " + str(args.seeds),
           "summary": summary(rows), "rows": rows}
    with open(args.out, "w") as fh:
        json.dump(out, fh, indent=1, sort_keys=True)
    json.dump(out["summary"], sys.stdout, indent=1)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
