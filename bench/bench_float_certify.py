"""How many float-kernel plans certify exactly (issue 19, item 4).

Over the embedded instances and the reference sweep's instances (``--m 4,8 --separation 2.2,2.6,3,2sqrt3,4
--obstacles 0,1 --seeds 11``): plan with the relaxed algorithm in the float kernel (below the requirements with
``check=False``, as ``--allow-below-bound``), write the plan as ``plan`` does (snapped exactly), certify it with
the exact certifier.  An instance's *slack* is the largest relative δ (of 1e-6, 1e-9, 1e-12, 0) such that it meets
the relaxed algorithm's requirements at radius r(1 + δ), decided exactly; the target counts instances with slack
≥ 1e-9.  Prints one line per group and, with ``--json``, the rows.

    .venv/bin/python bench/bench_float_certify.py [--json OUT.json] [--quick]
"""

from __future__ import annotations

import argparse
import json
import sys
import time

SEPARATIONS = ["2.2", "2.6", "3", "2sqrt3", "4"]
SLACKS = ["1e-6", "1e-9", "1e-12"]


def _instances(quick: bool):
    from amapf_verify.model import embedded
    from amapf_verify.sweep.generate import generated_instance

    for name in embedded.names():
        yield "embedded", name, embedded.load(name)
    seeds = 3 if quick else 11
    for sep in SEPARATIONS:
        for obs in (0, 1):
            for m in (4, 8):
                for seed in range(seeds):
                    yield f"sweep sep {sep}", f"m{m}-sep{sep}-obs{obs}-s{seed}", generated_instance(m, sep, "sqrt5",
                                                                                                     obs, seed)


def slack(instance) -> str:
    """The largest of SLACKS (else "0", else "below") at which the instance meets the requirements."""
    import dataclasses

    from amapf_verify.numbers import get_kernel
    from planner.algorithm import RequirementViolation, check_requirements

    E = get_kernel("exact")
    try:
        check_requirements(instance, "relaxed")
    except RequirementViolation:
        return "below"
    for text in SLACKS:
        bigger = dataclasses.replace(instance, radius=E.num(instance.radius) * (1 + E.num(text)))
        try:
            check_requirements(bigger, "relaxed")
            return text
        except RequirementViolation:
            continue
    return "0"


def run_one(instance) -> dict:
    import planner
    from amapf_verify.certify import certify
    from amapf_verify.model import load_plan, plan_output_json

    t0 = time.perf_counter()
    below = slack(instance) == "below"
    res = planner.plan(instance, algorithm="relaxed", kernel="float", trace=False, check=not below, progress=False)
    if not res.solved:
        return {"solved": False, "certified": None, "error": res.error, "seconds": time.perf_counter() - t0}
    cert = certify(instance, load_plan(plan_output_json(res.plan, instance)), kernel="exact")
    first = cert.violations[0].message if cert.violations else None
    return {"solved": True, "certified": cert.certified, "first_violation": first,
            "margin": getattr(res, "float_margin", None), "seconds": time.perf_counter() - t0}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", metavar="OUT")
    ap.add_argument("--quick", action="store_true", help="3 seeds instead of 11")
    args = ap.parse_args(argv)
    rows = []
    for group, name, inst in _instances(args.quick):
        row = {"group": group, "name": name, "slack": slack(inst)}
        row.update(run_one(inst))
        rows.append(row)
        print(f"{group:18s} {name:28s} slack {row['slack']:>6s}  "
              + ("unsolved" if not row["solved"] else "certified" if row["certified"] else
                 f"NOT certified: {row['first_violation']}"), file=sys.stderr)

    def rate(sel):
        solved = [r for r in sel if r["solved"]]
        ok = sum(1 for r in solved if r["certified"])
        return ok, len(solved), len(sel)

    target = [r for r in rows if r["slack"] in ("1e-6", "1e-9")]
    for label, sel in (("slack >= 1e-9 r (the target)", target),
                       ("slack < 1e-9 r (tight)", [r for r in rows if r["slack"] in ("1e-12", "0")]),
                       ("below the requirements", [r for r in rows if r["slack"] == "below"]),
                       ("all", rows)):
        ok, solved, n = rate(sel)
        pct = f"{100 * ok / solved:.1f} %" if solved else "-"
        print(f"{label:32s} certified {ok}/{solved} solved ({pct}); {n} instances")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(rows, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
