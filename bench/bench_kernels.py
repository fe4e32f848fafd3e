"""Benchmark of the number kernels under the geometry predicates, and of the filters that make exact affordable.

    .venv/bin/python bench/bench_kernels.py [--n 4000] [--seed 1] [--json]

Measured in one run, on the same seeded inputs (rational coordinates with denominator 1000):

* throughput (operations per second) per kernel of: orientation; point–segment squared distance compared with
  4 = (2r)²; segment–circle crossing construction (with √); the sign of a constructed radical (a crossing point's
  x-coordinate against a rational);
* the ratios exact/float and symbolic/exact of the time per operation;
* how exact signs were decided (``amapf_verify.numbers.exact.SIGN_STATS``: rational arithmetic, interval filter,
  arb balls, separation bound) on random and on near-tight inputs (constructed points exactly on the circle);
* the batch filter's undecided fraction (entries sent to the exact predicate) for point–point pairs (m = 1000
  agents: 2000 points, 2·10⁶ pairs), point–segment and point–arc, on random and on near-tight inputs.

The symbolic kernel runs on a tenth of the inputs (it is the slow reference); rates are per operation.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from amapf_verify import geometry as G  # noqa: E402
from amapf_verify.geometry import Arc, batch  # noqa: E402
from amapf_verify.numbers import exact, get_kernel  # noqa: E402


def rational_points(rng, n, span=20_000):
    return [(rng.randint(-span, span), rng.randint(-span, span)) for _ in range(n)]


def to_kernel(K, pts):
    return [(K.num(x) / 1000, K.num(y) / 1000) for x, y in pts]


def rate(fn, items):
    t = time.perf_counter()
    for it in items:
        fn(it)
    dt = time.perf_counter() - t
    return len(items) / dt if dt > 0 else float("inf")


def throughput(n, seed):
    rng = random.Random(seed)
    raw = rational_points(rng, 4 * n)
    results = {}
    for name in ("float", "exact", "symbolic"):
        K = get_kernel(name)
        m = n if name != "symbolic" else max(20, n // 10)
        pts = to_kernel(K, raw[: 4 * m])
        quads = [tuple(pts[4 * i: 4 * i + 4]) for i in range(m)]
        four = K.num(4)
        rho_sq = K.num(25)
        crossings = []

        def cross_op(q):
            a, b, c, _ = q
            c2 = ((a[0] + b[0]) / 2 + K.num(1) / 3, (a[1] + b[1]) / 2)  # near the segment: two crossings
            out = G.segment_circle_crossings(K, a, b, c2, rho_sq)
            crossings.append((out, q[3]))

        ops = {
            "orientation": rate(lambda q: G.orientation(K, q[0], q[1], q[2]), quads),
            "point_segment_compare": rate(lambda q: G.compare_sq(K, G.sq_dist_point_segment(K, q[0], q[1], q[2]),
                                                                 four), quads),
            "segment_circle_crossings": rate(cross_op, quads),
        }
        radicals = [(pt[1][0], d[0]) for out, d in crossings for pt in out]
        ops["sign_of_constructed_radical"] = rate(lambda xd: K.sign(xd[0] - xd[1]), radicals) if radicals else None
        results[name] = ops
    ratios = {}
    for op in results["float"]:
        f, e, s = results["float"][op], results["exact"][op], results["symbolic"][op]
        if f and e and s:
            ratios[op] = {"exact/float": f / e, "symbolic/exact": e / s}
    return results, ratios


def sign_stats(n, seed):
    """How exact signs were decided: random inputs vs near-tight ones (points constructed on the circle)."""
    K = get_kernel("exact")
    rng = random.Random(seed + 1)
    pts = to_kernel(K, rational_points(rng, 3 * n))
    out = {}
    for label in ("random", "near_tight"):
        for key in exact.SIGN_STATS:
            exact.SIGN_STATS[key] = 0
        for i in range(n):
            a, b, c = pts[3 * i: 3 * i + 3]
            if label == "random":
                G.compare_sq(K, G.sq_dist_point_segment(K, c, a, b), 4)
                for t, p, _ in G.segment_circle_crossings(K, a, b, c, K.num(25) * 10**6):
                    K.sign(p[0] - c[0])
            else:
                # the crossing points lie exactly on the circle: |p − c|² − ρ² = 0 must be proven, not guessed
                mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2 + K.num(1) / 7)
                for t, p, _ in G.segment_circle_crossings(K, a, b, mid, K.num(4)):
                    K.sign(G.squared_distance(K, p, mid) - 4)
                    K.sign(G.squared_distance(K, p, mid) - 4 - K.num("1e-30"))
        total = sum(exact.SIGN_STATS.values())
        out[label] = {k: v for k, v in exact.SIGN_STATS.items()}
        out[label]["total"] = total
    return out


def batch_undecided(seed):
    """Undecided fraction of the batch filters, random vs near-tight inputs."""
    K = get_kernel("exact")
    rng = np.random.default_rng(seed)
    out = {}
    # pairs: 2000 points on a jittered grid of spacing 4 (m = 1000 agents), bound (2√3)² = 12
    grid = [(4 * i * 1000 + int(x), 4 * j * 1000 + int(y)) for (i, j), (x, y) in
            zip([(i, j) for i in range(50) for j in range(40)], rng.integers(0, 400, size=(2000, 2)))]
    pts = to_kernel(K, grid)
    t = time.perf_counter()
    s, u = batch.pairwise_compare_sq_dist(K, pts, K.num(12))
    n = len(pts)
    out["pairs_random"] = {"pairs": n * (n - 1) // 2, "undecided": int(u.sum()),
                           "seconds": round(time.perf_counter() - t, 3)}
    # near-tight pairs: every other point at exactly / within 10⁻¹⁸ of distance 2√3 from its partner
    s3 = K.sqrt(K.num(3))
    tight = []
    for k in range(1000):
        p = (K.num(10 * k), K.num(0))
        eps = K.num([0, 1, -1, 3][k % 4]) / 10**18
        tight += [p, (p[0] + s3 + eps, K.num(3))]
    s, u = batch.pairwise_compare_sq_dist(K, tight, K.num(12))
    n = len(tight)
    out["pairs_near_tight"] = {"pairs": n * (n - 1) // 2, "undecided": int(u.sum()), "tight_pairs": 1000}
    # point–segment and point–arc against 2², random and near-tight
    rnd = to_kernel(K, [(int(x), int(y)) for x, y in rng.integers(-20000, 20000, size=(5000, 2))])
    a, b = (K.num(-7), K.num(2)), (s3 * 5, K.num(3))
    arc = Arc((K.num(0), K.num(0)), (K.num(3), K.num(4)), (K.num(-5), K.num(0)), True)
    for label, P in (("random", rnd),
                     ("near_tight", [(K.num(x) / 8, K.num(2) + K.num(int(e)) / 10**17)
                                     for x, e in zip(range(-40, 40), rng.integers(-3, 4, size=80))]
                      + [(K.num(3) * (1 + K.num(2) / 5), K.num(4) * (1 + K.num(2) / 5)) for _ in range(20)])):
        _, u_seg = batch.compare_sq_dist_points_segment(K, P, (K.num(-7), K.num(0)), (K.num(7), K.num(0)), 4)
        _, u_seg2 = batch.compare_sq_dist_points_segment(K, P, a, b, 4)
        _, u_arc = batch.compare_sq_dist_points_arc(K, P, arc, 4)
        out[f"point_segment_{label}"] = {"points": 2 * len(P), "undecided": int(u_seg.sum() + u_seg2.sum())}
        out[f"point_arc_{label}"] = {"points": len(P), "undecided": int(u_arc.sum())}
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=4000, help="operations per kernel (symbolic: n/10)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    results, ratios = throughput(args.n, args.seed)
    stats = sign_stats(max(200, args.n // 4), args.seed)
    und = batch_undecided(args.seed)
    doc = {"ops_per_second": results, "ratios": ratios, "exact_sign_stages": stats, "batch_filter": und}
    if args.json:
        print(json.dumps(doc, indent=1))
        return 0
    print("throughput (operations / second)")
    print(f"  {'operation':30s} {'float':>12s} {'exact':>12s} {'symbolic':>12s} {'exact/float':>12s} "
          f"{'symb/exact':>12s}")
    for op, per in results["float"].items():
        r = ratios.get(op, {})
        print(f"  {op:30s} {per or 0:12.0f} {results['exact'][op] or 0:12.0f} {results['symbolic'][op] or 0:12.0f} "
              f"{r.get('exact/float', float('nan')):12.1f} {r.get('symbolic/exact', float('nan')):12.1f}")
    print("exact kernel: how signs were decided")
    for label, st in stats.items():
        tot = st["total"] or 1
        parts = ", ".join(f"{k} {v} ({100 * v / tot:.1f}%)" for k, v in st.items() if k != "total")
        print(f"  {label:12s} {parts}")
    print("batch filter: entries left undecided (sent to the exact predicate)")
    for label, st in und.items():
        total = st.get("pairs", st.get("points"))
        extra = f", {st['seconds']} s" if "seconds" in st else ""
        print(f"  {label:28s} {st['undecided']:8d} of {total:9d} ({100 * st['undecided'] / total:.4f}%){extra}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
