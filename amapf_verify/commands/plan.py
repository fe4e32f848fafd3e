"""``amapf-verify plan`` — plan an instance with the paper's original (separation 4r) or relaxed (2√3 r) algorithm.

Exit codes: 0 solved (plan written, checked exactly first); 1 the instance violates the algorithm's requirements,
the algorithm cannot proceed (no standalone goal — a counterexample file is written — or a disconnected free
space), or a float-kernel plan failed the independent certifier; 2 malformed input or a bad output path (checked
before planning); 4 internal error — e.g. an exact-kernel plan the independent certifier rejects (a planner bug).
Before anything is written the plan, read back from the JSON to be written, is certified by ``amapf_verify.certify``;
nothing unsafe or partial is ever written: outputs go through a temporary file and a rename.  ``-o -`` writes the
plan to standard output.
"""

from __future__ import annotations

import dataclasses
import json
import sys

from ..errors import InternalError, MalformedInput
from ..jsonio import write_json
from ..model import plan_output_json
from ..model.scaling import RADIUS_EXPONENT_RANGE, scale_instance, scale_plan, unit_scale
from ..outputs import STDOUT, check_output_file, input_argument, output_argument
from . import add_json_argument, add_kernel_argument, read_instance


def add_arguments(parser) -> None:
    input_argument(parser, "instance", metavar="INSTANCE",
                        help="instance JSON file, or embedded:NAME for a shipped instance (amapf_verify.model.embedded)")
    parser.add_argument("--algorithm", choices=("relaxed", "original", "last-exit"), default="relaxed",
                        help="relaxed (paper 4.2, separation 2√3 r, steps 6(a)/6(b)) or original (4.1, separation "
                             "4r); default relaxed")
    add_kernel_argument(parser)
    output_argument(parser, "-o", "--output", metavar="PLAN", required=True, stdout=True,
                    help="where to write the plan JSON ('-': standard output)")
    output_argument(parser, "--trace", metavar="TRACE", help="also write the decision trace JSON")
    output_argument(parser, "--counterexample", metavar="FILE",
                        help="where to write the state if no standalone goal exists (default: PLAN with "
                             ".counterexample.json)")
    output_argument(parser, "--schedule", metavar="TIMED",
                        help="also schedule the plan concurrently (as `amapf-verify schedule`) and write the "
                             "certified timed plan here")
    parser.add_argument("--allow-below-bound", action="store_true",
                        help="plan even if the instance violates the algorithm's separation/clearance requirements "
                             "(validated exactly and reported as below-bound in the JSON and the trace); when no goal "
                             "is standalone, exit 1 with the certified counterexample and no plan")
    from ..engines import add_engine_arguments

    # where the geodesic columns run (large batches of Dijkstra per goal); the plan is the same on every engine
    add_engine_arguments(parser, default="local")
    add_json_argument(parser)


def required_extras(args) -> list:
    return [("sweep", "plan --engine dask")] if getattr(args, "engine", "local") == "dask" else []


def _load(spec: str):
    return read_instance(spec)


def run(args) -> int:
    import planner

    if args.output == STDOUT and args.json:
        raise MalformedInput("-o - and --json both write to standard output; choose one", "-o")
    counterexample_path = args.counterexample or (None if args.output == STDOUT
                                                  else _sibling(args.output, ".counterexample.json"))
    if counterexample_path is not None and not args.counterexample:  # the default name is checked like the others
        check_output_file(counterexample_path, "--counterexample", [args.instance])
    instance = _load(args.instance)
    k = unit_scale(instance, args.instance)  # scale-invariance: plan at radius ~1 (exactly scaled by 2^k), scale back
    if k and (args.trace or args.allow_below_bound):
        raise MalformedInput(f"the radius is outside [2^-{RADIUS_EXPONENT_RANGE}, 2^{RADIUS_EXPONENT_RANGE}]: the "
                             "plan is made on the instance scaled by a power of two and the trace or counterexample "
                             "would be in those coordinates; rescale the instance to record them",
                             "--trace" if args.trace else "--allow-below-bound")
    below = _below_bound(instance, args.algorithm) if args.allow_below_bound else None
    from ..engines import engine_from_args, start

    engine = engine_from_args(args)
    try:
        with start(engine):
            res = planner.plan(scale_instance(instance, k) if k else instance, algorithm=args.algorithm,
                               kernel=args.kernel, trace=bool(args.trace), check=below is None,
                               raise_errors=below is not None, engine=engine if args.engine != "local" else None)
    except planner.NoStandaloneGoal as exc:
        args._counterexample_path = counterexample_path
        return _no_standalone_below_bound(args, exc, below)
    except planner.PlannerError as exc:
        summary = {"solved": False, "below_bound": below, "error": str(exc)}
        print(f"amapf-verify plan: {exc}", file=sys.stderr)
        if args.json:
            print(json.dumps(summary))
        return 1
    cost_bound_ok = res.cost_bound_ok  # decided at the planner's scale
    if k:
        res = dataclasses.replace(res, plan=None if res.plan is None else scale_plan(res.plan, -k),
                                  cost=None if res.cost is None else res.cost * 2.0 ** -k,
                                  lower_bound=None if res.lower_bound is None else res.lower_bound * 2.0 ** -k)
    summary = {"solved": res.solved, "cost": res.cost, "lower_bound": res.lower_bound, "steps": res.steps,
               "seconds": round(res.seconds, 6), "cost_bound_ok": cost_bound_ok,
               "phases": {name: round(t, 6) for name, t in res.phases.items()}, "counters": dict(res.counters)}
    if below is not None:
        summary["below_bound"] = below
        if res.trace is not None:
            res.trace["below_bound"] = below
    if not res.solved:
        if res.failure == "no_standalone_goal":
            path = counterexample_path
            if path is None:
                print(f"amapf-verify plan: {res.error} (give --counterexample FILE to save the state)",
                      file=sys.stderr)
            else:
                write_json(path, res.counterexample_state)
                print(f"amapf-verify plan: {res.error}; state saved to {path}", file=sys.stderr)
                summary["counterexample"] = str(path)
        else:
            print(f"amapf-verify plan: {res.error}", file=sys.stderr)
        summary["error"] = res.error
        if args.json:
            print(json.dumps(summary))
        return 1
    plan_json = plan_output_json(res.plan, instance)
    rejection = _independent_check(instance, plan_json)
    if rejection is not None:
        summary["solved"] = False
        summary["error"] = f"the independent certifier rejects the plan: {rejection}"
        if args.kernel != "float":  # an exact planner's plan that fails certification is a planner bug
            raise InternalError(f"{summary['error']} (a planner bug; no plan written)")
        margin = res.float_margin or {}
        summary["float_margin"] = margin
        if margin.get("applied") is False:  # a tight instance: the float planner could keep no margin
            why = f"{margin['reason']}; no plan written"
        else:
            why = "float-kernel rounding beyond the planner's margin; plan with --kernel exact; no plan written"
        print(f"amapf-verify plan: {summary['error']} ({why})", file=sys.stderr)
        if args.json:
            print(json.dumps(summary))
        return 1
    if args.trace:
        write_json(args.trace, res.trace)
    write_json(args.output, plan_json)
    if getattr(args, "schedule", None):
        from ..model import load_plan
        from .schedule import schedule_and_write

        code, summary["schedule"] = schedule_and_write(instance, load_plan(plan_json),
                                                       args.schedule, False, "plan", quiet=args.json)
        if code:
            if args.json:
                print(json.dumps(summary))
            return code
    if args.json:
        print(json.dumps(summary))
    else:
        print(f"solved: {instance.m} agents, cost {res.cost:.6g} (lower bound {res.lower_bound:.6g}, "
              f"cost ≤ lower bound + 4mr: {cost_bound_ok}), steps 5/6a/6b = {res.steps['5']}/"
              f"{res.steps['6a']}/{res.steps['6b']}, {res.seconds:.3f} s", file=sys.stderr)
    return 0


def _independent_check(instance, plan_json) -> "str | None":
    """Certify what will be written, read back from its JSON, with the independent exact certifier (it never
    imports the planner); the first violation's message when it rejects the plan, else None."""
    from ..certify import certify
    from ..model import Plan

    cert = certify(instance, Plan.from_json(plan_json, "plan"), kernel="exact")
    if cert.certified:
        return None
    return cert.violations[0].message if cert.violations else "not certified"


def _sibling(path, suffix):
    p = str(path)
    return (p[:-5] if p.endswith(".json") else p) + suffix



def _below_bound(instance, algorithm) -> dict:
    """``--allow-below-bound``: the requirements, validated exactly; violations are reported, never silenced."""
    from planner.algorithm import CLEARANCE, SEPARATION

    from ..model.validation import validate

    res = validate(instance, separation=SEPARATION[algorithm], clearance=CLEARANCE, kernel="exact")
    msgs = [v.message() for v in res.violations]
    out = {"separation": SEPARATION[algorithm], "clearance": CLEARANCE, "valid": res.valid,
           "violations": len(msgs), "first_violations": msgs[:20]}
    if msgs:
        more = f" (and {len(msgs) - 1} more)" if len(msgs) > 1 else ""
        print(f"amapf-verify plan: below the {algorithm} algorithm's bound: {msgs[0]}{more}; planning anyway "
              "(--allow-below-bound)", file=sys.stderr)
    return out


def _no_standalone_below_bound(args, exc, below) -> int:
    """No standalone goal: certify it on the planner's state (every optimal assignment examined exactly, lengths
    exact or arb balls) and write the counterexample — no plan."""
    from ..certify.theorem5 import examine, summary_line
    from planner.theorem5_state import planner_state_costs

    state = dict(exc.state)
    p = exc.planner
    goals, paths, costs = planner_state_costs(p)
    check = examine(goals, p.inst.radius, paths, costs)
    index = {"agents": list(p.rem_starts), "goals": list(p.rem_goals)}  # the check's rows/columns → instance indices
    it = state.get("iteration", 0)
    state["theorem5_check"] = check | {"indices": index}
    state["scope"] = ("the instance as given (no goal filled): a counterexample to Theorem 5" if it == 0 else
                      f"the state after {it} move(s), goals {state.get('filled_goals')} filled (obstacles of F): a "
                      "counterexample to the standalone-goal claim at that iteration, not to Theorem 5 for the initial "
                      "instance")
    state["certified"] = check["verdict"] == "no-standalone-goal"
    state["below_bound"] = below
    path = getattr(args, "_counterexample_path", None) or args.counterexample or _sibling(args.output,
                                                                                        ".counterexample.json")
    write_json(path, state)
    print(f"amapf-verify plan: {exc}; certified check: {summary_line(check)}; {state['scope']}; state saved to "
          f"{path}; no plan written", file=sys.stderr)
    if args.json:
        print(json.dumps({"solved": False, "below_bound": below, "error": str(exc), "counterexample": str(path),
                          "certified": state["certified"], "iteration": it, "verdict": check["verdict"]}))
    return 1
