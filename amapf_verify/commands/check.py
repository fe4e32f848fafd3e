"""``amapf-verify check INSTANCE PLAN [--trace TRACE] [--kernel K] [--json] [-o CERT]``: certify a plan exactly.

Exit 0 when certified (and, with ``--trace``, every recorded decision is confirmed), 1 when not, 2 when the
instance, plan or trace is malformed.  See docs/certify.md.
"""

from __future__ import annotations

import builtins
import functools
import sys

from ..errors import EXIT_FAILED, EXIT_OK, MalformedInput
from ..jsonio import dumps, load_exact, write_json
from ..model import load_instance, load_plan
from ..outputs import STDOUT, input_argument, output_argument
from . import add_json_argument, add_kernel_argument, read_instance


def add_arguments(parser) -> None:
    input_argument(parser, "instance", help="instance JSON file")
    input_argument(parser, "plan", help="plan JSON file")
    input_argument(parser, "--trace", help="planner trace JSON: re-check every recorded decision exactly")
    add_kernel_argument(parser)
    add_json_argument(parser)
    output_argument(parser, "-o", "--output", metavar="CERT", stdout=True,
                    help="write the certificate JSON to this file ('-': standard output)")


def run(args) -> int:
    from ..certify import certify, recheck_trace

    if args.output == STDOUT and args.json:
        raise MalformedInput("-o - and --json both write to standard output; choose one", "-o")

    instance = read_instance(args.instance)
    plan = load_plan(args.plan)
    trace = load_exact(args.trace, "trace file") if args.trace else None
    bar = None
    if sys.stderr.isatty() and len(plan.moves) >= 200:  # long runs show progress on a terminal only
        from tqdm import tqdm

        bar = tqdm(total=len(plan.moves), unit="move", desc="certify", file=sys.stderr, leave=False)
    try:
        cert = certify(instance, plan, kernel=args.kernel,
                       progress=(lambda done, total: bar.update(1)) if bar is not None else None)
        if trace is not None:
            cert.recheck = recheck_trace(instance, trace, kernel=args.kernel)
    except MalformedInput as exc:  # name the file, not just the document
        where = exc.where or ""
        for doc, path in (("plan", args.plan), ("trace", args.trace)):
            if where.startswith(doc):
                where = path + where[len(doc):]
        raise MalformedInput(exc.message, where) from None
    finally:
        if bar is not None:
            bar.close()
    ok = cert.certified and (cert.recheck is None or cert.recheck.agrees)
    out = cert.to_json()
    if args.output:
        write_json(args.output, out)
    if args.json:
        sys.stdout.write(dumps(out))
    else:  # with -o - the certificate is standard output: the summary goes to stderr
        _summary(cert, out, sys.stderr if args.output == STDOUT else sys.stdout)
    return EXIT_OK if ok else EXIT_FAILED


def _summary(cert, out, stream=None) -> None:
    print = functools.partial(builtins.print, file=stream or sys.stdout)  # noqa: A001 — every line to one stream

    word = "CERTIFIED" if cert.certified else "NOT CERTIFIED"
    print(f"{word} ({out['kind']} plan, {out['counts']['moves']} moves, kernel {out['kernel']})")
    for label, key in (("min agent gap", "min_agent_gap"), ("min clearance", "min_clearance")):
        m = out[key]
        if m is None:
            continue
        if m.get("exact", True):
            print(f"  {label}: {m['distance']} ≈ {m['distance_float']:.17g} (needs ≥ {m['required']})")
        else:
            lo, hi = m["distance_bounds_float"]
            print(f"  {label}: in [{lo:.17g}, {hi:.17g}] (needs ≥ {m['required']})")
    for v in cert.violations[:20]:
        print(f"  violation [{v.check}]: {v.message}")
    if len(cert.violations) > 20:
        print(f"  … {len(cert.violations) - 20} more (see --json)")
    if cert.recheck is not None:
        r = cert.recheck
        print(f"trace re-check ({r.trace_kernel} trace, {r.iterations} iterations): "
              + ("every decision confirmed" if r.agrees else f"{len(r.disagreements)} disagreement(s)"))
        for d in r.disagreements[:20]:
            print(f"  iteration {d['iteration']} [{d['decision']}]: {d['message']}")
