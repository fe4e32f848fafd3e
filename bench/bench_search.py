"""Benchmark of `amapf-verify search` (a script, not a timed test).

Reports, measured in one run on this machine:

* throughput of ``search --target collision`` (candidates planned with the exact kernel and certified exactly)
  in instances per minute, on 1 process and on every core, and the ratio (the parallel speed-up);
* where a candidate's time goes: generation + hypothesis vs planning vs exact certification (ratios);
* examples needed to find a planted bug (the planner's ``compare_sq`` reading squared distances 10⁻¹⁵ too large).

    .venv/bin/python bench/bench_search.py [--seconds 60] [--workers N]

The machine's load average is printed beside the numbers: on a shared machine throughput scales with the cores
actually free.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time


def throughput(seconds: float, workers: int) -> tuple[int, float]:
    from amapf_verify.search.engine import run_search

    with tempfile.TemporaryDirectory() as out:
        res = run_search("collision", budget_seconds=seconds, seed=1, out=out, workers=workers, progress=False,
                         use_database=False)
    assert not res["counterexamples"], res["counterexamples"]
    return res["examined"], res["seconds"]


def split_of_time(n: int = 120) -> dict:
    """Time of each part of a candidate, on one process, over n candidates of the collision arms."""
    from gmpy2 import mpq
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    import planner
    from amapf_verify.certify import certify
    from amapf_verify.search.engine import target_arms

    parts = {"plan": 0.0, "certify": 0.0, "total": 0.0, "count": 0}
    strategy = st.one_of(target_arms("collision", mpq(12)))

    @settings(max_examples=n, database=None, deadline=None, suppress_health_check=list(HealthCheck))
    @given(strategy)
    def probe(inst):
        t0 = time.perf_counter()
        res = planner.plan(inst, "relaxed", "exact", check=False, progress=False)
        t1 = time.perf_counter()
        certify(inst, res.plan)
        t2 = time.perf_counter()
        parts["plan"] += t1 - t0
        parts["certify"] += t2 - t1
        parts["count"] += 1

    t = time.perf_counter()
    probe()
    parts["total"] = time.perf_counter() - t
    return parts


def planted_bug_examples(max_examples: int = 600) -> dict:
    from gmpy2 import mpq

    import planner.algorithm as PA
    from amapf_verify.numbers import exact as E
    from amapf_verify.search.engine import run_search

    real = PA.G

    class OffByAHair:
        def __getattr__(self, name):
            return getattr(real, name)

        def compare_sq(self, K, sq, bound):
            if isinstance(sq, (E.MPQ, E.Real)):
                sq = sq + mpq(1, 10 ** 15)
            return real.compare_sq(K, sq, bound)

    PA.G = OffByAHair()
    try:
        out = {}
        for seed in range(3):
            res = run_search("collision", max_examples=max_examples, seed=seed, workers=1, progress=False,
                             out=None)
            out[seed] = (res["examined"], res["seconds"], [c["m"] for c in res["counterexamples"]])
        return out
    finally:
        PA.G = real


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    args = ap.parse_args()
    print(f"cores: {os.cpu_count()}, load average before: {os.getloadavg()[0]:.2f}")

    parts = split_of_time()
    other = parts["total"] - parts["plan"] - parts["certify"]
    per = 1000 * parts["total"] / parts["count"]
    print(f"per candidate (1 process, {parts['count']} candidates): total {per:.1f} ms"
          f" = plan {parts['plan'] / parts['total']:.0%} + exact certify {parts['certify'] / parts['total']:.0%}"
          f" + generation/hypothesis {other / parts['total']:.0%};"
          f" certify/plan = {parts['certify'] / parts['plan']:.2f}")

    n1, s1 = throughput(args.seconds, 1)
    print(f"collision, 1 process : {n1} candidates in {s1:.1f} s = {60 * n1 / s1:.0f} / min"
          f" (load {os.getloadavg()[0]:.2f})")
    nw, sw = throughput(args.seconds, args.workers)
    print(f"collision, {args.workers} processes: {nw} candidates in {sw:.1f} s = {60 * nw / sw:.0f} / min"
          f" (load {os.getloadavg()[0]:.2f}); speed-up {(nw / sw) / (n1 / s1):.2f}×")

    for seed, (examined, seconds, ms) in planted_bug_examples().items():
        state = f"found (m = {ms})" if ms else "not found"
        print(f"planted 1e-15 bug, seed {seed}: {state} after {examined} candidates, {seconds:.1f} s")


if __name__ == "__main__":
    main()
