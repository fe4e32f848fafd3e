"""Timing of the lemma engines at the paper's constants: `python bench/bench_proofs.py` (one line per lemma/engine)."""

import time

from proofs.engine import prove
from proofs.lemmas import LEMMAS, UNIVERSAL


def main():
    for name in UNIVERSAL:
        lem = LEMMAS[name]
        for eng in ("bnb", "z3", "cvc5"):
            t = time.perf_counter()
            r = prove(lem, lem.defaults(), engines=(eng,), timeout=60)
            per = ", ".join(f"{c['case']}: {c['engines'][eng].get('seconds', 0):.3f}s" for c in r["cases"])
            print(f"{name:7s} {eng:5s} {r['status']:9s} {time.perf_counter() - t:7.2f}s wall  [{per}]", flush=True)


if __name__ == "__main__":
    main()
