"""Benchmark of the certifier: exact vs float certification of one generated plan with 1,000 moves.

The plan (seeded, known safe by construction): agents on a 40 × 25 grid of spacing 4 move diagonally to the goal
(2, 2) up and right of their start — by a straight segment, or by a quarter-circle arc of radius 2 (round (2, 0)
clockwise or round (0, 2) counter-clockwise) — in a shuffled order; every path stays ≥ √8 > 2 from every other
start and goal.  A row of square obstacles above the grid and a bounds box give the clearance check work.

    .venv/bin/python bench/bench_certify.py [--moves 1000] [--repeat 3] [--seed 1] [--json]

Reports the best-of-``repeat`` seconds per kernel and the ratio exact / float measured in the same run (the goal
is exact ≤ 3 × float), plus how many decisions fell through the filter to exact arithmetic.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from amapf_verify.certify import certify  # noqa: E402
from amapf_verify.model import load_instance, load_plan  # noqa: E402
from amapf_verify.numbers.exact import SIGN_STATS  # noqa: E402


def generate(moves: int, seed: int):
    rng = random.Random(seed)
    cols = 40
    rows = -(-moves // cols)
    starts = [(4 * i, 4 * j) for j in range(rows) for i in range(cols)][:moves]
    goals = [(x + 2, y + 2) for x, y in starts]
    top = 4 * rows + 4
    obstacles = [[[8 * k, top], [8 * k + 3, top], [8 * k + 3, top + 3], [8 * k, top + 3]] for k in range(cols // 2)]
    inst = {"radius": 1, "starts": [list(p) for p in starts], "goals": [list(p) for p in goals],
            "obstacles": obstacles, "bounds": [[-4, -4], [4 * cols + 4, top + 8]]}
    order = list(range(moves))
    rng.shuffle(order)
    plan_moves = []
    for a in order:
        x, y = starts[a]
        kind = rng.randrange(3)
        if kind == 0:
            pieces = [{"line": [x + 2, y + 2]}]
        elif kind == 1:
            pieces = [{"arc": {"center": [x + 2, y], "to": [x + 2, y + 2], "ccw": False}}]
        else:
            pieces = [{"arc": {"center": [x, y + 2], "to": [x + 2, y + 2], "ccw": True}}]
        plan_moves.append({"agent": a, "goal": a, "path": {"start": [x, y], "pieces": pieces}})
    return load_instance(inst), load_plan({"radius": 1, "kind": "sequential", "moves": plan_moves})


def best_time(fn, repeat):
    best, result = float("inf"), None
    for _ in range(repeat):
        t = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - t)
    return best, result


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--moves", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    inst, plan = generate(args.moves, args.seed)
    rows = {}
    for kernel in ("float", "exact"):
        before = dict(SIGN_STATS)
        seconds, cert = best_time(lambda: certify(inst, plan, kernel=kernel), args.repeat)
        if not cert.certified:
            print(f"{kernel}: the generated plan was not certified: {cert.violations[:3]}", file=sys.stderr)
            return 1
        rows[kernel] = {"seconds": round(seconds, 4), "exact_evaluations": cert.counts["exact_evaluations"],
                        "pieces": cert.counts["pieces"],
                        "signs": {k: (SIGN_STATS[k] - before[k]) // args.repeat for k in SIGN_STATS}}
    ratio = rows["exact"]["seconds"] / rows["float"]["seconds"]
    out = {"moves": args.moves, "agents": len(inst.starts), "kernels": rows, "exact_over_float": round(ratio, 3),
           "goal": "exact <= 3 x float", "met": ratio <= 3}
    if args.json:
        print(json.dumps(out, indent=1))
    else:
        print(f"certify {args.moves} moves, {len(inst.starts)} agents, {rows['exact']['pieces']} pieces")
        for k, r in rows.items():
            print(f"  {k:5s}: {r['seconds']:.3f} s   exact evaluations {r['exact_evaluations']}")
        print(f"  exact / float = {ratio:.2f}  (goal ≤ 3: {'met' if ratio <= 3 else 'NOT met'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
