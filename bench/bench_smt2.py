"""Solver times on the whole-statement formulas and the sharpness families, and cvc5's proof objects.

    .venv/bin/python bench/bench_smt2.py [--out DIR] [--timeout S] [--only NAME,...]

1. Writes every whole-statement formula at the paper's values (Lemmas 1, 2, 4 and Theorem 5's chain) and every
   sharpness family as SMT-LIB2 files into DIR (default /tmp/amapf-smt2-bench), expected answer unsat.
2. Runs z3 (``z3 -smt2``) and cvc5 (``--nl-cov``) on each, one child process per file, with a budget of S seconds
   (default 300), and prints answer and wall time.
3. For every file cvc5 proves unsat, asks cvc5 for its proof object (``--produce-proofs --dump-proofs``, cvc5's
   default CPC format) and writes it beside the file as ``<file>.cvc5proof``, with its size, the time and the
   number of steps cvc5 could not justify further (``trust`` rules: e.g. the coverings' own lemmas).
4. Looks for an independent checker of those proofs on PATH (``ethos`` for CPC, ``carcara`` for Alethe, ``lfscc``
   for LFSC).  None of them is packaged on PyPI, Debian or npm (the registries this project installs from), so
   none is installed here; the step then says so and checks nothing.
Writes DIR/bench.json.  Timings on a shared machine are noisy: the load is printed with them.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

CHECKERS = {"ethos": "CPC (cvc5's default proof format)", "carcara": "Alethe", "lfscc": "LFSC"}


def write_files(out: Path, only) -> list:
    import sympy as sp

    from proofs import families
    from proofs.lemmas import LEMMAS
    from proofs.theorem5 import chain
    from proofs.whole import SOLVER_LINES, WHOLE, claim_text, smt2_text

    runs = [(n, LEMMAS[n].defaults()) for n in ("lemma1", "lemma2", "lemma4")]
    runs += [(lem.name, P) for _, _, lem, P in chain(sp.sympify("2*sqrt(3)"))]
    seen, paths = set(), []
    for name, P in runs:
        claim = claim_text(name, P)
        if claim in seen or (only and name not in only):
            continue
        seen.add(claim)
        for f in WHOLE[name].build(P):
            p = out / f"{len(seen) - 1:02d}-{f.name}.smt2"
            p.write_text(smt2_text(f, lemma=LEMMAS[name], params=P, expected="unsat", claim=claim,
                                   solvers=SOLVER_LINES, extra="proof: whole statement"))
            paths.append(p)
    for name in families.FAMILIES:
        if only and f"sharp-{name}" not in only:
            continue
        p = out / f"sharp-{name}.smt2"
        p.write_text(families.smt2_text(families.FAMILIES[name]()))
        paths.append(p)
    return paths


def main() -> int:
    from proofs.replay import CVC5_FRONTEND, run_file, solver_command

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="/tmp/amapf-smt2-bench")
    ap.add_argument("--timeout", type=float, default=300.0)
    ap.add_argument("--only", default="", help="comma list of lemma names / sharp-<name> to run (default all)")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "cvc5_smtlib.py").write_text(CVC5_FRONTEND)
    only = {x.strip() for x in args.only.split(",") if x.strip()}
    paths = write_files(out, only)
    commands = {s: solver_command(s, out) for s in ("z3", "cvc5")}
    print(f"load average {os.getloadavg()[0]:.1f}; z3: {commands['z3'][1]}; cvc5: {commands['cvc5'][1]}")
    rows = []
    for p in paths:
        row = {"file": p.name}
        for s, (prefix, _) in commands.items():
            r = run_file(p, s, args.timeout, prefix)
            row[s] = {"answer": r["answer"], "seconds": r["seconds"]}
        print(f"{p.name:32s} z3 {row['z3']['answer']:7s} {row['z3']['seconds']:8.2f}s   "
              f"cvc5 {row['cvc5']['answer']:7s} {row['cvc5']['seconds']:8.2f}s", flush=True)
        if row["cvc5"]["answer"] == "unsat":
            t0 = time.perf_counter()
            r = run_file(p, "cvc5", args.timeout, commands["cvc5"][0], extra=("--dump-proofs",))
            proof = r["output"].split("\n", 1)[1] if r["answer"] == "unsat" else ""
            if proof:
                ppath = p.with_suffix(".smt2.cvc5proof")
                ppath.write_text(proof)
                trust = len(re.findall(r":rule trust\b", proof))
                why = sorted(set(re.findall(r"; trust TRUST (\w+)", proof)))
                row["cvc5_proof"] = {"file": ppath.name, "bytes": len(proof.encode()), "trust_steps": trust,
                                     "trusted_rules": why, "seconds": round(time.perf_counter() - t0, 3)}
                print(f"{'':32s} cvc5 proof {ppath.name}: {len(proof.encode())} bytes, {trust} trust steps "
                      f"({', '.join(why) or '-'}), {row['cvc5_proof']['seconds']:.2f}s")
        rows.append(row)
    found = {c: shutil.which(c) for c in CHECKERS}
    checkers = {c: w for c, w in found.items() if w}
    if not checkers:
        note = ("no independent checker of cvc5's proof formats found (ethos for CPC, carcara for Alethe, lfscc "
                "for LFSC): none is packaged on PyPI, Debian or npm, so none is installed; proofs not checked")
        print(note)
    else:
        note = "checkers found: " + ", ".join(checkers) + " (not wired: run them on the .cvc5proof files by hand)"
        print(note)
    (out / "bench.json").write_text(json.dumps({"load": os.getloadavg()[0], "timeout": args.timeout, "rows": rows,
                                                "checker": note}, indent=1, sort_keys=True) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
