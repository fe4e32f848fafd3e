"""``amapf-verify plan`` — plan an instance with the paper's original (separation 4r) or relaxed (2√3 r) algorithm.

Exit codes: 0 solved (plan written, checked exactly first); 1 the instance violates the algorithm's requirements,
the algorithm cannot proceed (no standalone goal — a counterexample file is written — or a disconnected free
space), or the plan failed the pre-write safety check (possible with ``--kernel float``); 2 malformed input.
Nothing unsafe or partial is ever written: outputs go through a temporary file and a rename.
"""

from __future__ import annotations

import json
import sys

from ..jsonio import write_json
from ..model import plan_output_json
from . import add_json_argument, add_kernel_argument


def add_arguments(parser) -> None:
    parser.add_argument("instance", metavar="INSTANCE",
                        help="instance JSON file, or embedded:NAME for a shipped instance (planner.embedded)")
    parser.add_argument("--algorithm", choices=("relaxed", "original"), default="relaxed",
                        help="relaxed (paper 4.2, separation 2√3 r, steps 6(a)/6(b)) or original (4.1, separation "
                             "4r); default relaxed")
    add_kernel_argument(parser)
    parser.add_argument("-o", "--output", metavar="PLAN", required=True, help="where to write the plan JSON")
    parser.add_argument("--trace", metavar="TRACE", help="also write the decision trace JSON")
    parser.add_argument("--counterexample", metavar="FILE",
                        help="where to write the state if no standalone goal exists (default: PLAN with "
                             ".counterexample.json)")
    parser.add_argument("--schedule", metavar="TIMED",
                        help="also schedule the plan concurrently (as `amapf-verify schedule`) and write the "
                             "certified timed plan here")
    add_json_argument(parser)


def _load(spec: str):
    from ..model import load_instance

    if spec.startswith("embedded:"):
        from planner import embedded

        return embedded.load(spec[len("embedded:"):])
    return load_instance(spec)


def run(args) -> int:
    import planner

    instance = _load(args.instance)
    res = planner.plan(instance, algorithm=args.algorithm, kernel=args.kernel, trace=bool(args.trace))
    summary = {"solved": res.solved, "cost": res.cost, "lower_bound": res.lower_bound, "steps": res.steps,
               "seconds": round(res.seconds, 6), "cost_bound_ok": res.cost_bound_ok}
    if not res.solved:
        if res.failure == "no_standalone_goal":
            path = args.counterexample or _sibling(args.output, ".counterexample.json")
            write_json(path, res.counterexample_state)
            print(f"amapf-verify plan: {res.error}; state saved to {path}", file=sys.stderr)
            summary["counterexample"] = str(path)
        else:
            print(f"amapf-verify plan: {res.error}", file=sys.stderr)
        summary["error"] = res.error
        if args.json:
            print(json.dumps(summary))
        return 1
    violations = planner.check_moves(instance, res.plan, args.kernel)
    if violations:
        summary["solved"] = False
        summary["error"] = f"the plan failed the exact safety check: {violations[0]}"
        print(f"amapf-verify plan: {summary['error']} (no plan written)", file=sys.stderr)
        if args.json:
            print(json.dumps(summary))
        return 1
    if args.trace:
        write_json(args.trace, res.trace)
    write_json(args.output, plan_output_json(res.plan, instance))
    if getattr(args, "schedule", None):
        from ..model import load_plan
        from .schedule import schedule_and_write

        code, summary["schedule"] = schedule_and_write(instance, load_plan(plan_output_json(res.plan, instance)),
                                                       args.schedule, False, "plan", quiet=args.json)
        if code:
            if args.json:
                print(json.dumps(summary))
            return code
    if args.json:
        print(json.dumps(summary))
    else:
        print(f"solved: {instance.m} agents, cost {res.cost:.6g} (lower bound {res.lower_bound:.6g}, "
              f"cost ≤ lower bound + 4mr: {res.cost_bound_ok}), steps 5/6a/6b = {res.steps['5']}/"
              f"{res.steps['6a']}/{res.steps['6b']}, {res.seconds:.3f} s", file=sys.stderr)
    return 0


def _sibling(path, suffix):
    p = str(path)
    return (p[:-5] if p.endswith(".json") else p) + suffix

