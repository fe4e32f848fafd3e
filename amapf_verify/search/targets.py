"""The search targets and the unit of work: :func:`examine` — one instance → one verdict.

``examine(target, instance_json, options) -> dict`` is a pure function of picklable data (JSON in, JSON out): it
plans the instance with the real planner, checks what the target asks with the real certifier / re-check /
per-run lemma checks, and returns a verdict::

    {"target": ..., "found": bool, "kind": str | None, "summary": str, "margin": float,
     "details": {...}, "artifacts": {"plan": ..., "trace": ..., "certificate": ..., "state": ...}}

``found`` is decided exactly (the certifier's exact kernel, the exact re-check, exact lemma checks, rigorous arb
balls for path lengths).  ``margin`` is only a *heuristic* steering hypothesis's ``target()`` — how far the
instance is from being a counterexample (smaller = closer; ≤ 0 when found) — and is computed with floats, since
no decision rests on it.

Targets (issue 6):

* ``collision``: the planner emits a plan the exact certifier rejects;
* ``theorem5``: an optimal assignment with no standalone goal (the paper's Theorem 5 fails);
* ``decision``: a float-kernel planner decision that the exact re-check overturns;
* ``cost-bound``: cost > lower bound + 4·m·r (Theorem 6), decided with rigorous arb enclosures;
* ``lemma``: a planner step whose lemma hypotheses do not hold (``proofs.per_run.check_trace``).

Any target also reports a planner crash (an exception that is not one of the planner's documented errors) as a
counterexample of kind ``planner-crash``: a valid instance must never crash the planner.
"""

from __future__ import annotations

import math
import time
import traceback

from ..model.plan import path_length_ball  # the cost-bound target's rigorous lengths
from ..model import Instance
from ..numbers.arb import to_arb

TARGETS = ("collision", "theorem5", "decision", "cost-bound", "lemma")

#: the re-check's disagreement kinds that are discrete choices of the algorithm (the rest are constructed values)
DISCRETE_DECISIONS = frozenset({"assignment", "standalone", "blocker", "blocking_ties", "branch", "junction_piece",
                                "move"})


class TargetUnavailable(RuntimeError):
    """A target's checker is not installed (e.g. ``lemma`` without ``proofs.per_run``)."""


def _planner():
    import planner  # the search sits above the planner (ARCHITECTURE.md); imported lazily for light start-up

    return planner


def _plan(instance: Instance, options: dict, kernel: str):
    """Plan with requirements unchecked: the strategies generate instances valid at ``options['separation']``
    by construction (tests prove it), and below the algorithm's bound we *want* to see what the algorithm does."""
    return _planner().plan(instance, options.get("algorithm", "relaxed"), kernel, trace=True, check=False,
                           progress=False)


def _verdict(target, found, kind, summary, margin, details=None, **artifacts) -> dict:
    if not math.isfinite(margin):
        margin = 1e9 if margin > 0 else -1e9
    return {"target": target, "found": bool(found), "kind": kind if found else None, "summary": summary,
            "margin": float(margin), "details": details or {},
            "artifacts": {k: v for k, v in artifacts.items() if v is not None}}


def _float_point(K, p):
    return (K.num(p[0]), K.num(p[1]))


def _pieces_float(K, path: dict):
    """A trace/plan path as the geometry's pieces (Segment / Arc) in the float kernel."""
    from .. import geometry as G

    cur = _float_point(K, path["start"])
    out = []
    for pc in path["pieces"]:
        if "line" in pc:
            nxt = _float_point(K, pc["line"])
            out.append(G.Segment(cur, nxt))
        else:
            a = pc["arc"]
            nxt = _float_point(K, a["to"])
            out.append(G.Arc(_float_point(K, a["center"]), cur, nxt, bool(a["ccw"])))
        cur = nxt
    return out


def _sq_dist_to_path(K, p, pieces) -> float:
    from .. import geometry as G

    best = math.inf
    for pc in pieces:
        d = G.sq_dist_point_piece(K, p, pc)
        best = min(best, float(d))
    return best


def standalone_slack(trace_or_state: dict, goals, radius: float, iterations=None) -> float:
    """Heuristic distance from a Theorem 5 counterexample: min over iterations of max over assigned goals τ of
    (min over the *other* assigned paths of |x − τ|) − 2r  (eq. 6; ≥ 0 iff that iteration has a standalone
    goal).  Floats: it only steers the search."""
    from ..numbers import get_kernel

    K = get_kernel("float")
    paths = trace_or_state.get("paths")
    iters = iterations if iterations is not None else trace_or_state.get("iterations", [])
    worst = math.inf
    for it in iters:
        entries = it["assignment"]
        pieces = [_pieces_float(K, paths[e["path"]] if paths is not None else e["path"]) for e in entries]
        best = -math.inf
        for k, e in enumerate(entries):
            tau = _float_point(K, goals[e["goal"]])
            d = min((_sq_dist_to_path(K, tau, pieces[q]) for q in range(len(entries)) if q != k), default=math.inf)
            best = max(best, (math.sqrt(d) if math.isfinite(d) else 1e9) - 2 * radius)
        worst = min(worst, best)
    return worst


def _goals_float(instance: Instance):
    return [(float(x), float(y)) for x, y in instance.goals]


# ----- the targets --------------------------------------------------------------------------------------------
def _collision(instance, options):
    from ..certify import certify

    res = _plan(instance, options, options.get("kernel", "exact"))
    if not res.solved:
        return _verdict("collision", False, None, f"not solved ({res.failure}): {res.error}", 1e9,
                        {"failure": res.failure})
    plan = res.plan
    if res.kernel == "float":
        # a float plan's arc ends are off their circles by rounding; snap it exactly (model.snap_to_exact) so the
        # certifier judges the motion, not the last bits of the written doubles
        from ..model import snap_to_exact

        plan = snap_to_exact(plan, instance)
    cert = certify(instance, plan, kernel="exact")
    r = float(instance.radius)
    gaps = [max(g["gap_float"], 0.0) / r for g in (cert.min_agent_gap, cert.min_clearance)
            if g and g.get("gap_float") is not None]
    margin = min(gaps) if gaps else 1e9
    found = not cert.certified
    summary = (f"{len(cert.violations)} violation(s) in the {res.algorithm} plan: {cert.violations[0].to_json()}"
               if found else f"certified (min gap {margin:.3g} r)")
    return _verdict("collision", found, "collision", summary, -1.0 if found else margin,
                    {"steps": res.steps, "violations": len(cert.violations), "snapped": plan is not res.plan},
                    plan=plan.to_json("exact" if plan is not res.plan else res.kernel), trace=res.trace,
                    certificate=cert.to_json())


def _theorem5(instance, options):
    res = _plan(instance, options, options.get("kernel", "exact"))
    r = float(instance.radius)
    if res.failure == "no_standalone_goal" or res.counterexample_state is not None:
        state = res.counterexample_state
        details = {"conflicts": state.get("conflicts") if state else None}
        if state is not None and not state.get("filled_goals"):
            # the initial state: certify it (every optimal assignment examined, exactly; planner/theorem5_state.py)
            from planner.theorem5_state import check_instance

            check = check_instance(instance)
            details |= {"certified": check["verdict"] == "no-standalone-goal", "check_verdict": check["verdict"]}
            if check["verdict"] == "standalone":  # the planner's float assignment was not optimal: no counterexample
                return _verdict("theorem5", False, None, "the planner's assignment had no standalone goal, but every "
                                "optimal assignment has one (certified)", 0.0, details)
        elif state is not None:
            details |= {"certified": None, "scope": f"mid-run state after {len(state['filled_goals'])} move(s)"}
        return _verdict("theorem5", True, "no-standalone-goal", res.error, -1.0, details, state=state,
                        plan=state.get("prefix_plan") if state else None)
    if not res.solved:
        return _verdict("theorem5", False, None, f"not solved ({res.failure}): {res.error}", 1e9,
                        {"failure": res.failure})
    slack = standalone_slack(res.trace, _goals_float(instance), r)
    return _verdict("theorem5", False, None, f"a standalone goal at every step (least slack {slack:.3g})",
                    slack / r, {"steps": res.steps}, plan=res.plan.to_json(res.kernel), trace=res.trace)


def _decision(instance, options):
    from ..certify import recheck_trace
    from ..numbers import get_kernel

    res = _plan(instance, options, "float")
    if not res.solved:
        return _verdict("decision", False, None, f"float planner: not solved ({res.failure}): {res.error}", 1e9,
                        {"failure": res.failure})
    report = recheck_trace(instance, res.trace, kernel="exact")
    # heuristic closeness: the tightest decision the trace records — |‖γ_j(t) − τ‖² − 4r²| (6(a) vs 6(b)) and the
    # closest pair of centres to the separation bound
    K = get_kernel("float")
    r2 = float(instance.radius) ** 2
    closeness = math.inf
    for it in res.trace.get("iterations", []):
        bp = it.get("blocking_point")
        if bp is not None:
            tau = _float_point(K, instance.goals[it["standalone_goal"]])
            p = _float_point(K, bp)
            closeness = min(closeness, abs((p[0] - tau[0]) ** 2 + (p[1] - tau[1]) ** 2 - 4 * r2) / r2)
    margin = math.log10(closeness) if 0 < closeness < math.inf else (-20.0 if closeness == 0 else 1e9)
    # a *decision* is a discrete choice; a constructed point off by more than the re-check's float tolerance is
    # numerical inaccuracy, reported in the details but not a decision overturned
    overturned = [d for d in report.disagreements if d.get("decision") in DISCRETE_DECISIONS]
    inaccurate = [d for d in report.disagreements if d.get("decision") not in DISCRETE_DECISIONS]
    found = bool(overturned)
    if found:
        summary = f"{len(overturned)} float decision(s) overturned: {overturned[0]}"
    elif inaccurate:
        summary = (f"every discrete float decision confirmed exactly; {len(inaccurate)} constructed value(s) "
                   f"outside the re-check's float tolerance ({inaccurate[0].get('decision')})")
    else:
        summary = "every float decision confirmed exactly"
    return _verdict("decision", found, "decision", summary, -30.0 if found else margin,
                    {"steps": res.steps, "overturned": len(overturned), "inaccurate": len(inaccurate),
                     "inaccurate_kinds": sorted({d.get("decision") for d in inaccurate})},
                    plan=res.plan.to_json("float"), trace=res.trace, recheck=report.to_json())


def _cost_bound(instance, options):
    res = _plan(instance, options, options.get("kernel", "exact"))
    if not res.solved:
        return _verdict("cost-bound", False, None, f"not solved ({res.failure}): {res.error}", 1e9,
                        {"failure": res.failure})
    plan_json = res.plan.to_json(res.kernel)
    trace = res.trace
    import flint

    cost = sum((path_length_ball(mv["path"]) for mv in plan_json["moves"]), start=flint.arb(0))
    first = trace["iterations"][0]["assignment"] if trace.get("iterations") else []
    lower = sum((path_length_ball(trace["paths"][e["path"]]) for e in first), start=flint.arb(0))
    m, r = instance.m, float(instance.radius)
    r_exact = to_arb(instance.radius)
    excess = cost - lower - 4 * m * r_exact
    found = bool(excess > 0)  # arb: True only when the whole ball is above 0
    undecided = not found and not bool(excess <= 0)
    slack = -float(excess.mid()) / (4 * m * r)
    summary = (f"cost {float(cost.mid()):.6g} > lower bound {float(lower.mid()):.6g} + 4·m·r" if found else
               ("undecided within arb precision" if undecided else f"within the bound (slack {slack:.3g} of 4mr)"))
    return _verdict("cost-bound", found, "cost-bound", summary, -1.0 if found else slack,
                    {"cost": float(cost.mid()), "lower_bound": float(lower.mid()), "m": m, "undecided": undecided,
                     "steps": res.steps}, plan=plan_json, trace=trace)


def _lemma(instance, options):
    try:
        from proofs.per_run import check_trace
    except ImportError as exc:
        raise TargetUnavailable("the lemma target needs proofs.per_run.check_trace (issue 5), which is not "
                                f"available: {exc}") from None
    res = _plan(instance, options, options.get("kernel", "exact"))
    if not res.solved:
        return _verdict("lemma", False, None, f"not solved ({res.failure}): {res.error}", 1e9,
                        {"failure": res.failure})
    # proofs.per_run.check_trace(trace, instance_json) -> {"checked": {lemma: n}, "violations": [str],
    # "lemma_failures": [str]} (as built; the agreed sketch was (instance, trace) -> [{"ok": ...}])
    report = check_trace(res.trace, instance.to_json())
    if isinstance(report, dict):
        failed = list(report.get("violations", [])) + list(report.get("lemma_failures", []))
        checked = sum(report.get("checked", {}).values())
    else:
        failed = [c for c in report if not c.get("ok")]
        checked = len(report)
    branches = res.steps.get("6a", 0) + res.steps.get("6b", 0)
    summary = (f"{len(failed)} lemma check(s) fail among {checked}: {failed[0]}" if failed else
               f"all {checked} lemma hypothesis checks hold ({branches} step(s) 6)")
    # steer towards runs that exercise the lemmas at all (steps 6(a)/6(b)), most checks first
    margin = -1.0 if failed else 1.0 / (1 + checked)
    return _verdict("lemma", bool(failed), "lemma", summary, margin,
                    {"checked": checked, "failed": len(failed), "steps": res.steps},
                    plan=res.plan.to_json(res.kernel), trace=res.trace,
                    lemma_checks=report if isinstance(report, dict) else {"checks": report})


_TARGET_FUNCTIONS = {"collision": _collision, "theorem5": _theorem5, "decision": _decision,
                     "cost-bound": _cost_bound, "lemma": _lemma}


def examine(target: str, instance_json: dict, options: dict | None = None) -> dict:
    """The unit of work: plan one instance (JSON, exact) and decide the ``target`` on it.

    Pure function of picklable data — what a process pool or a Dask cluster ships to a worker.  ``options``:
    ``algorithm`` ("relaxed" | "original"), ``kernel`` (the planner's kernel for targets other than
    ``decision``, which always plans with floats).  Adds ``seconds`` to the verdict."""
    if target not in _TARGET_FUNCTIONS:
        raise ValueError(f"unknown target {target!r} (choose from {', '.join(TARGETS)})")
    options = dict(options or {})
    instance = Instance.from_json(instance_json)
    t0 = time.perf_counter()
    try:
        verdict = _TARGET_FUNCTIONS[target](instance, options)
    except TargetUnavailable:
        raise
    except Exception as exc:  # a crash on a valid instance is itself a finding: report it, with its traceback
        verdict = _verdict(target, True, "planner-crash", f"{type(exc).__name__}: {exc}", -1.0,
                           {"traceback": traceback.format_exc(limit=8)})
    verdict["seconds"] = time.perf_counter() - t0
    return verdict
