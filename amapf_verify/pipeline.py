"""The main job as a pipeline of stages, each calling the real API of the part that does the work.

Per instance: validate (exact, separation 2√3·r, clearance √5·r) → plan with the relaxed algorithm under the float
and the exact kernel → certify the exact plan with the independent certifier → re-check every recorded planner
decision exactly (the exact trace must agree with itself, the float trace's disagreements are the *kernel
disagreements*) → the per-run lemma checks (Lemmas 1–4 on the actual points).  Then the universal lemma proofs
(``prove all``) and a short seeded adversarial search near 2√3.

Every part is imported plainly, where its stage runs (the SMT solvers, hypothesis and matplotlib are extras that
the commands require up front).  A stage that crashes reports ``"error"`` with the message; the other stages still
run and the report says what happened — a report never claims what was not checked.

The outcome is the report model (a JSON-ready dict, ``report.json``) plus in-memory artifacts (instances, plans,
traces) that the figures are drawn from.
"""

from __future__ import annotations

import time
import traceback
from pathlib import Path

from .errors import MalformedInput
from .progress import Progress
from .model import Instance, Plan, load_instance, snap_to_exact
from .model.constants import CLEARANCE, LAST_EXIT_SEPARATION, LEMMA2_SHARP_SEPARATION, RELAXED_SEPARATION
from .report.record import (REPORT_FORMAT, UNIVERSAL_LEMMAS, InstanceArtifacts, comparable, instance_certified,
                            proof_record, report_certified)
from .report.values import get, number, to_json_value, versions

#: the constant whose sharp value is reported for each lemma, and its value in the paper
PAPER_VALUE = {"lemma1": CLEARANCE, "lemma2": RELAXED_SEPARATION, "lemma4": RELAXED_SEPARATION,
               "lemma5": LAST_EXIT_SEPARATION}  # lemma 5 is the toolkit's: its own stated value
#: the candidate sharp value of that constant (derived by hand, see :func:`sharp_constant`; checked by the prover)
SHARP_CANDIDATE = {"lemma1": ("clearance", CLEARANCE), "lemma2": ("sep", LEMMA2_SHARP_SEPARATION),
                   "lemma4": ("sep", RELAXED_SEPARATION), "lemma5": ("sep", LAST_EXIT_SEPARATION)}
#: how far below the candidate the prover must find an exact counterexample (bisection: ``prove --sharp``)
SHARP_MARGIN = "1/10"  # 1/100 works too but, on a loaded machine, the solvers may time out there

#: default seed and size of the demo's adversarial search (examples, not seconds: the report must be reproducible)
DEFAULT_SEED = 0
DEFAULT_SEARCH_EXAMPLES = 240




#: (stage label, traceback text) of every stage that crashed in this process — the CLI writes them to a log file
#: (they are not part of the report model, which stays byte-identical between runs)
CRASHES: list = []


def run_stage(fn, progress: Progress, label: str) -> dict:
    """Run one stage; its record gets a ``status`` and the time it took under ``seconds``."""
    progress(label)
    t0 = time.perf_counter()
    try:
        record = fn()
    except MalformedInput:
        raise
    except Exception as exc:  # a crash inside a part is this stage's verdict, reported with where it happened
        frame = traceback.extract_tb(exc.__traceback__)[-1]
        where = f"{Path(frame.filename).name}:{frame.lineno}"
        record = {"status": "error", "message": f"{type(exc).__name__}: {exc}"[:500], "where": where}
        CRASHES.append((label, "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))))
    record["seconds"] = round(time.perf_counter() - t0, 3)
    if record["status"] not in ("ok", "certified"):
        progress(f"  {label}: {record['status']}" + (f" — {record['message']}" if record.get("message") else ""))
    return record


# ----- the suite ---------------------------------------------------------------------------------------------
def embedded_suite() -> list:
    """``[(name, Instance)]`` of the embedded instances, in the planner's order."""
    from .model import embedded

    return [(name, embedded.load(name)) for name in embedded.names()]


def folder_suite(path: "str | Path") -> list:
    """``[(name, Instance)]`` of every ``*.json`` instance file in a folder (sorted by file name), or one file."""
    p = Path(path)
    if p.is_file():
        files = [p]
    elif p.is_dir():
        files = sorted(q for q in p.glob("*.json") if q.is_file())
        if not files:
            raise MalformedInput("no instance files (*.json) in the suite folder", str(p))
    else:
        raise MalformedInput("suite not found (give a folder of instance JSON files)", str(p))
    from .model.reading import read_instance  # every file checked up front, as validate checks it (exit 2 before work)

    return [(f.stem, read_instance(str(f))) for f in files]


# ----- stages for one instance -------------------------------------------------------------------------------
def _validate(instance: Instance) -> dict:
    from .model.validation import validate

    result = validate(instance, separation=RELAXED_SEPARATION, kernel="exact")
    valid = bool(get(result, "valid"))
    violations = to_json_value(get(result, "violations", []) or [])
    return {"status": "ok" if valid else "failed", "valid": valid, "violations": violations,
            "separation": RELAXED_SEPARATION, "clearance": CLEARANCE, "kernel": "exact"}


def _steps(steps) -> dict:
    steps = steps or {}
    return {k: int(steps.get(k, 0)) for k in ("5", "6a", "6b")}


def _cost_bound(cost, lower_bound, m: int, radius) -> dict:
    """Theorem 6's bound cost ≤ lower bound + 4·m·r (the lower bound: the first optimal assignment's cost).

    Path lengths hold π (arcs), so the planner hands them over as floats; the margin 4mr − (cost − lb) is
    reported with the kernel it was compared in.
    """
    from .numbers import get_kernel

    c, lb = number(cost), number(lower_bound)
    if c is None or lb is None:
        return {"excess": None, "bound": number(4 * m * radius), "within_bound": None}
    exactly = not isinstance(cost, float) and not isinstance(lower_bound, float)
    if exactly:
        K = get_kernel("exact")
        excess = K.num(c["exact"]) - K.num(lb["exact"])
        within = K.cmp(excess, K.num(4 * m) * K.num(radius)) <= 0
        return {"excess": number(excess), "bound": number(4 * m * radius), "within_bound": within,
                "compared_in": "exact"}
    excess = c["float"] - lb["float"]
    bound = float(4 * m * radius)
    return {"excess": number(float(excess)), "bound": number(4 * m * radius), "within_bound": excess <= bound,
            "compared_in": "float"}


def _cost_bound_enclosed(plan, trace, m: int, radius) -> "dict | None":
    """Theorem 6's bound decided by rigorous enclosures: the plan's cost and the lower bound (the first optimal
    assignment's paths, from the trace) as arb balls of the exact path lengths; None without a plan and trace.

    cost − lower bound is ≥ 0 by construction (every moved path is at least its geodesic; the assignment is
    optimal), so its enclosure is shown clamped at 0: a float difference of −1.4·10⁻¹⁴ is rounding, never printed.
    """
    from flint import arb

    from .geometry.lengths import bounds
    from .model.plan import path_length_ball
    from .numbers.arb import to_arb

    try:
        first = trace["iterations"][0]["assignment"]
        paths = trace["paths"]
    except (KeyError, IndexError, TypeError):
        return None
    cost = arb(0)
    for mv in plan.moves:
        cost += mv.path.length_ball()
    lb = arb(0)
    for entry in first:
        p = entry["path"]
        lb += path_length_ball(paths[p] if isinstance(p, int) else p, "trace")
    excess = cost - lb
    bound = arb(4 * m) * to_arb(radius)
    lo, hi = bounds(excess)
    within = True if excess <= bound else False if excess > bound else None  # arb: True only when certain
    c_lo, c_hi = bounds(cost)
    l_lo, l_hi = bounds(lb)
    return {"cost": {"exact": f"in [{c_lo:.17g}, {c_hi:.17g}]", "float": float(cost.mid())},
            "lower_bound": {"exact": f"in [{l_lo:.17g}, {l_hi:.17g}]", "float": float(lb.mid())},
            "cost_enclosure": [c_lo, c_hi], "lower_bound_enclosure": [l_lo, l_hi],
            "excess": {"exact": f"in [{max(lo, 0.0):.17g}, {hi:.17g}]", "float": max(float(excess.mid()), 0.0)},
            "excess_enclosure": [max(lo, 0.0), hi], "bound": number(4 * m * radius), "within_bound": within,
            "compared_in": "arb enclosures of the exact path lengths"}


def _plan(instance: Instance, kernel: str, artifacts: InstanceArtifacts) -> dict:
    from planner import plan

    result = plan(instance, algorithm="relaxed", kernel=kernel)
    solved = bool(get(result, "solved"))
    rec = {"status": "ok" if solved else "failed", "solved": solved, "kernel": kernel, "algorithm": "relaxed",
           "steps": _steps(get(result, "steps")), "cost": number(get(result, "cost")),
           "lower_bound": number(get(result, "lower_bound"))}
    enclosed = None
    if solved and get(result, "plan") is not None and get(result, "trace") is not None:
        enclosed = _cost_bound_enclosed(get(result, "plan"), get(result, "trace"), instance.m, instance.radius)
    rec.update(enclosed or _cost_bound(get(result, "cost"), get(result, "lower_bound"), instance.m, instance.radius))
    if solved and rec["within_bound"] is False:
        rec["status"] = "failed"
    error = get(result, "error")
    if error:
        rec["error"] = str(error)
    if get(result, "float_margin") is not None:
        rec["float_margin"] = to_json_value(get(result, "float_margin"))
        artifacts.float_margin = rec["float_margin"]
    if get(result, "plan") is not None:
        artifacts.plans[kernel] = get(result, "plan")
    if get(result, "trace") is not None:
        artifacts.traces[kernel] = get(result, "trace")
    if get(result, "counterexample") is not None:  # no standalone goal: the paper's Theorem 5 fails here
        artifacts.counterexample = get(result, "counterexample")
        rec["counterexample"] = True
        if get(result, "counterexample_state") is not None:
            artifacts.counterexample_state = to_json_value(get(result, "counterexample_state"))
    return rec


def _certify(instance: Instance, plan: "Plan | None", artifacts: "InstanceArtifacts | None" = None,
             key: str = "exact") -> dict:
    from .certify import certify

    if plan is None:
        return {"status": "failed", "certified": False, "message": "no plan to certify"}
    if plan.kernel == "float":  # certify what the planner writes: the float plan snapped exactly
        plan = snap_to_exact(plan, instance)
    cert = certify(instance, plan, kernel="exact")
    if artifacts is not None:
        artifacts.certificates[key] = cert
    certified = bool(get(cert, "certified"))
    violations = to_json_value(get(cert, "violations", []) or [])
    return {"status": "certified" if certified else "failed", "certified": certified, "kernel": "exact",
            "violations": len(violations), "violation_list": violations[:20],
            "min_agent_gap": minimum(get(cert, "min_agent_gap")),
            "min_clearance": minimum(get(cert, "min_clearance"))}


def _certify_float(instance: Instance, artifacts: InstanceArtifacts) -> dict:
    """The float plan certified exactly; a plan of an instance too tight for the float planner's margin that
    fails is said to need the exact kernel (status "needs the exact kernel", the reason in words), not "failed"."""
    rec = _certify(instance, artifacts.plans["float"], artifacts, "float")
    margin = artifacts.float_margin or {}
    if margin:
        rec["float_margin"] = margin
    if not rec["certified"] and margin.get("applied") is False:
        rec["status"] = "needs the exact kernel"
        rec["message"] = margin.get("reason", "the instance is too tight for the float planner's margin")
    return rec


def _schedule(instance: Instance, plan: "Plan | None", artifacts: InstanceArtifacts) -> dict:
    """The exact plan scheduled concurrently (``amapf_verify.schedule``) and the timed plan certified: the
    makespan row — sequential time Σ|γ_i|, makespan, lower bound max_i |γ_i|, their ratio."""
    from .schedule import schedule

    if plan is None:
        return {"status": "failed", "certified": False, "message": "no plan to schedule"}
    result = schedule(instance, plan, check_input=False)  # the certificate stage has judged the input already
    row = result.summary()
    artifacts.certificates["timed"] = result.certificate
    certified = bool(row["certified"])
    if certified:
        artifacts.timed_plan = result.plan
    undecided = sum(v.check == "undecided" for v in result.certificate.violations)
    # lengths are transcendental (arcs): doubles of rigorous enclosures, named *_float; the makespan is exact
    return {"status": "certified" if certified else "failed", "certified": certified,
            "sequential_time_float": row["sequential_time"], "makespan": number(row["makespan_exact"]),
            "lower_bound_float": row["lower_bound"], "ratio_float": row["ratio"], "speedup_float": row["speedup"],
            "undecided": undecided, "repairs": row["repairs"], "violations": len(result.certificate.violations),
            "min_agent_gap": minimum(result.certificate.min_agent_gap),
            # the stage's own "seconds" is its total (run_stage); the split is kept one level down
            "split": {"seconds": {"schedule": row["seconds_schedule"], "certify": row["seconds_certify"]}}}


def _exact_text_number(text, approx) -> dict:
    """An exact value handed over as text (and its double): re-read exactly so that 0 shows as 0.0, touching."""
    try:
        return number(str(text))
    except (ValueError, ArithmeticError):  # not the number grammar: keep what the certifier said
        return {"exact": str(text), "float": None if approx is None else float(approx)}


def minimum(m):
    """A certificate's minimum as ``{"exact", "float"}`` of its *gap* (distance − required: 2r for agents, r for
    obstacles; negative exactly when violated), with the distance, the bound and where it occurs beside it."""
    if m is None:
        return None
    if isinstance(m, dict) and "gap" in m:
        rec = _exact_text_number(m["gap"], m.get("gap_float"))
        if "distance" in m:
            rec["distance"] = _exact_text_number(m["distance"], m.get("distance_float"))
        if "required" in m:
            rec["required"] = str(m["required"])
        where = {k: v for k, v in m.items() if k not in ("gap", "gap_float", "distance", "distance_float", "required")}
        if where:
            rec["where"] = to_json_value(where)
        return rec
    return number(m)


def _recheck(instance: Instance, trace: "dict | None", produced_by: str,
            artifacts: "InstanceArtifacts | None" = None) -> dict:
    from .certify import recheck_trace

    if trace is None:
        return {"status": "failed", "agrees": False, "message": f"no {produced_by} trace to re-check"}
    report = recheck_trace(instance, trace, kernel="exact")
    if artifacts is not None:
        artifacts.rechecks[produced_by] = report
    disagreements = to_json_value(get(report, "disagreements", []) or [])
    agrees = bool(get(report, "agrees"))
    return {"status": "ok" if agrees else "failed", "agrees": agrees, "trace_kernel": produced_by,
            "iterations": len(trace.get("iterations", [])), "checked": to_json_value(get(report, "checked") or {}),
            "disagreements": len(disagreements), "by_decision": _count_by(disagreements, "decision"),
            "disagreement_list": disagreements[:20]}


def _count_by(items: list, key: str) -> dict:
    out: dict = {}
    for item in items:
        k = str(item.get(key, "other")) if isinstance(item, dict) else "other"
        out[k] = out.get(k, 0) + 1
    return dict(sorted(out.items()))


def _lemma_checks(instance: Instance, trace: "dict | None") -> dict:
    """Per-run lemma checks (Lemma 1 on every added segment, 2 on 6(a), 3 and 4 on 6(b)) on the actual points
    (:func:`proofs.per_run.check_trace`): a violation is a lemma hypothesis the planner broke, a lemma failure a
    conclusion that failed while its hypotheses held (the lemma itself would be false)."""
    from proofs.per_run import check_trace

    if trace is None:
        return {"status": "failed", "message": "no trace to check"}
    return _lemma_checks_from_counts(to_json_value(check_trace(trace, instance.to_json())))


def _lemma_checks_from_counts(result: dict) -> dict:
    import re

    counts = {str(k): int(v) for k, v in (result.get("checked") or {}).items()}
    violations = [str(v) for v in result.get("violations") or []]
    lemma_failures = [str(v) for v in result.get("lemma_failures") or []]
    by_lemma = {}
    for lemma, n in sorted(counts.items()):
        pattern = re.compile(rf"\b{re.escape(lemma)}\b")
        failed = sum(1 for v in violations + lemma_failures if pattern.search(v))
        by_lemma[lemma] = {"checked": n, "failed": failed}
    bad = violations + lemma_failures
    return {"status": "ok" if not bad else "failed", "checked": sum(counts.values()), "failed": len(bad),
            "by_lemma": by_lemma, "failures": bad[:20], "lemma_failures": lemma_failures[:20]}


def instance_record(instance: Instance) -> dict:
    return {"m": instance.m, "obstacles": len(instance.obstacle_shapes()), "radius": number(instance.radius),
            "bounds": instance.bounds is not None}


def check_instance(name: str, instance: Instance, kernels=("float", "exact"), progress: "Progress | None" = None):
    """Every per-instance stage; returns ``(record, artifacts)``.  ``kernels`` must include ``"exact"``."""
    progress = progress or Progress(False)
    art = InstanceArtifacts(instance)
    rec = {"name": name, **instance_record(instance)}
    rec["validation"] = run_stage(lambda: _validate(instance), progress, f"{name}: validate")
    rec["plans"] = {}
    for k in kernels:
        rec["plans"][k] = run_stage(lambda k=k: _plan(instance, k, art), progress, f"{name}: plan (relaxed, {k})")
    if rec["plans"].get("exact", {}).get("status") == "error":  # nothing downstream has a plan or a trace
        skipped = {"status": "skipped", "message": "the planner crashed on this instance"}
        for key in ("certificate", "recheck", "lemma_checks"):
            rec[key] = dict(skipped)
        rec["certified"] = False
        return rec, art
    rec["certificate"] = run_stage(lambda: _certify(instance, art.plans.get("exact"), art, "exact"), progress,
                                   f"{name}: certify the exact plan")
    rec["recheck"] = run_stage(lambda: _recheck(instance, art.traces.get("exact"), "exact", art), progress,
                               f"{name}: re-check the exact trace")
    if rec["certificate"].get("certified"):  # only a certified plan is scheduled
        rec["schedule"] = run_stage(lambda: _schedule(instance, art.plans.get("exact"), art), progress,
                                    f"{name}: schedule concurrently, certify the timed plan")
    if "float" in kernels:
        rec["float_recheck"] = run_stage(lambda: _recheck(instance, art.traces.get("float"), "float", art), progress,
                                         f"{name}: re-check the float trace exactly")
        rec["kernel_disagreements"] = rec["float_recheck"].get("disagreements")
        if "float" in art.plans:
            rec["float_certificate"] = run_stage(lambda: _certify_float(instance, art), progress,
                                                 f"{name}: certify the float plan exactly")
    rec["lemma_checks"] = run_stage(lambda: _lemma_checks(instance, art.traces.get("exact")), progress,
                                    f"{name}: per-run lemma checks")
    rec["certified"] = instance_certified(rec)
    return rec, art


def check_instance_task(task: dict) -> dict:
    """:func:`check_instance` as an engine task (:mod:`amapf_verify.engines`): ``{"name", "instance" (JSON),
    "kernels"}`` in, ``{"record", "artifacts"}`` out, all plain JSON — the record exactly as the local run
    makes it, the artifacts as the report writes them (plans, traces, certificates, re-checks)."""
    from .model import plan_output_json
    from .report.values import jsonable  # not .render: a worker needs no matplotlib

    instance = Instance.from_json(task["instance"], task["name"])
    rec, art = check_instance(task["name"], instance, kernels=tuple(task["kernels"]))
    return {"record": to_json_value(rec),
            "artifacts": {"plans": {k: plan_output_json(p, instance) for k, p in art.plans.items()},
                          "traces": {k: jsonable(t) for k, t in art.traces.items()},
                          "certificates": {k: jsonable(c) for k, c in art.certificates.items()},
                          "rechecks": {k: jsonable(r) for k, r in art.rechecks.items()},
                          "counterexample": None if art.counterexample is None else art.counterexample.to_json(),
                          "counterexample_state": jsonable(art.counterexample_state)}}


def check_suite_on(engine, suite: list, kernels, progress: "Progress | None" = None) -> tuple:
    """Every instance's :func:`check_instance` on an engine; ``(records, artifacts)`` in suite order.  A task the
    engine could not bring back (its worker lost for good) is that instance's ``error`` record, never dropped."""
    from .model import load_plan

    progress = progress or Progress(False)
    payloads = {f"{k:05d}": {"name": name, "instance": inst.to_json(), "kernels": list(kernels)}
                for k, (name, inst) in enumerate(suite)}
    outcomes = {}
    for outcome in engine.map("amapf_verify.pipeline:check_instance_task", payloads):
        outcomes[outcome.key] = outcome
        progress(f"{suite[int(outcome.key)][0]}: checked on {engine.name}"
                 + ("" if outcome.ok else f" — lost: {outcome.error}"))
    records, artifacts = [], {}
    for k, (name, inst) in enumerate(suite):
        outcome = outcomes[f"{k:05d}"]
        art = InstanceArtifacts(inst)
        if not outcome.ok:
            rec = {"name": name, **instance_record(inst),
                   "error": {"status": "error", "message": f"lost on the {engine.name} engine: {outcome.error}"},
                   "certified": False}
        else:
            rec, got = outcome.result["record"], outcome.result["artifacts"]
            art.plans = {kn: load_plan(pj) for kn, pj in got["plans"].items()}
            art.traces, art.certificates, art.rechecks = got["traces"], got["certificates"], got["rechecks"]
            if got["counterexample"] is not None:
                art.counterexample = Instance.from_json(got["counterexample"], f"{name}: counterexample")
            art.counterexample_state = got["counterexample_state"]
        records.append(rec)
        artifacts[name] = art
    return records, artifacts


# ----- global stages ---------------------------------------------------------------------------------------------
def prover():
    """``prove(lemma_name, overrides=None) -> dict``: the prover's engine over its lemmas, the same call
    ``amapf-verify prove`` makes."""
    from proofs.engine import prove
    from proofs.lemmas import LEMMAS, resolve_params

    return lambda lemma, overrides=None: to_json_value(
        prove(LEMMAS[lemma], resolve_params(LEMMAS[lemma], dict(overrides or {}))))


def _prove_one(lemma: str, sharp: bool = True) -> dict:
    prove = prover()
    result = prove(lemma)
    return proof_record(lemma, result, sharp=sharp_constant(lemma, prove, result) if sharp else None)


def sharp_constant(lemma: str, prove, at_paper_value: "dict | None" = None) -> dict:
    """Is the lemma's constant sharp?  The candidate closed form is certified and the candidate − 1/10 refuted
    with an exact counterexample, both by the prover's sound engines; then the sharp value lies in
    (candidate − 1/10, candidate] (the statements are monotone in the constant).

    The candidates are derived by hand and only *checked* here: Lemma 1 — [v, x] tangent to the unit circle at x
    with |v − x| = 2 gives |v − o|² = 1 + 4, so √5; Lemma 2 — C above the end A at height 2 gives
    |BC|² = 2² + 2², so 2√2 (the paper's own proof stops at this bound); Lemma 4 — the cap corners C, D = (3, ±√3)
    give |CD| = |AD| = 2√3 with |BD| = 2, so 2√3.  A bisection would find them unaided but costs minutes
    (``amapf-verify prove LEMMA --sharp NAME``).
    """
    name, candidate = SHARP_CANDIDATE[lemma]
    below = f"{candidate} - {SHARP_MARGIN}"
    paper = PAPER_VALUE[lemma]
    # the proof at the paper's value is the one just made when the candidate is the paper's value
    at_result = at_paper_value if at_paper_value is not None and candidate == paper else prove(lemma, {name: candidate})
    below_result = prove(lemma, {name: below})
    bracketed = at_result.get("status") == "certified" and below_result.get("status") == "refuted"
    out = {"param": name, "paper_value": paper, "closed_form": candidate,
           "closed_form_status": at_result.get("status"), "below": below, "below_status": below_result.get("status"),
           "counterexample_below": below_result.get("counterexample"), "bracketed": bracketed,
           "paper_value_sharp": bracketed and candidate == paper}
    family = _family(lemma)
    if family is not None:
        out["below_all"] = family
    proven = family is not None and family.get("status") == "proven" and at_result.get("status") == "certified"
    out["sharp_status"] = "proven for all below" if proven else "bracketed" if bracketed else "not settled"
    return out


def _family(lemma: str) -> "dict | None":
    """The counterexample family below the lemma's sharp constant, proven for every value of an interval
    (``proofs.families``): what lifts "sharp" from a bracket to every value below."""
    from proofs.families import FAMILIES as families, prove_family

    if lemma not in families:
        return None
    fam = to_json_value(prove_family(lemma))
    fam.pop("sympy", None)  # per-engine detail (and its timing) stays in `prove --sharp --json`
    fam.pop("smt", None)
    return fam


def prove_all(progress: Progress, sharp: bool = True) -> list:
    out = []
    for lemma in UNIVERSAL_LEMMAS:
        label = f"prove {lemma}" + (" and check its sharp constant" if sharp else "")
        rec = run_stage(lambda lemma=lemma: _prove_one(lemma, sharp), progress, label)
        out.append({"lemma": lemma, **rec})
    label = "prove theorem5" + (" and check its sharp separation" if sharp else "")
    out.append({"lemma": "theorem5", **run_stage(lambda: _prove_theorem5(sharp), progress, label)})
    out.append({"lemma": "last-exit", **run_stage(_prove_last_exit, progress, "prove last-exit (its lemma chain at 2√2)")})
    return out


def _prove_last_exit() -> dict:
    """The last-exit algorithm's lemma chain at its separation 2√2 (proofs/last_exit.py); its lemmas' sharp
    values are Lemma 2's and Lemma 5's (checked above)."""
    from proofs.last_exit import prove_last_exit

    result = prove_last_exit(LAST_EXIT_SEPARATION)
    result.pop("_raw", None)
    rec = proof_record("last-exit", to_json_value(result))
    rec["chain"] = [{k: p.get(k) for k in ("role", "lemma", "params", "status")} for p in result.get("chain", [])]
    return rec


def _prove_theorem5(sharp: bool) -> dict:
    """Theorem 5 by its lemma chain at 2√3 and (bnb only, no bisection: a few seconds) its sharp separation:
    certified at 4/√3 and refuted just below by the hexagram in free space, bracketed with obstacles."""
    from proofs.theorem5 import prove_theorem5, sharp_theorem5

    result = prove_theorem5(RELAXED_SEPARATION)
    result.pop("_raw", None)
    rec = proof_record("theorem5", to_json_value(result))
    rec["scopes"] = result.get("scopes")
    if sharp:
        rec["sharp"] = to_json_value(sharp_theorem5(engines=("bnb",), bisect=False))
        for key in ("below_all", "key_below_all"):  # per-engine detail (and timing) stays in `prove --sharp`
            for detail in ("sympy", "smt"):
                ((rec["sharp"].get("sharp") or {}).get("free_space") or {}).get(key, {}).pop(detail, None)
    return rec


def _replay_smt2() -> dict:
    """Every committed .smt2 file of ``prove all`` (``proofs.replay.COMMITTED``) through z3 and cvc5 as child
    processes, as ``prove --replay`` does."""
    from proofs.replay import COMMITTED as folder, SolverMissing, replay

    if not folder.is_dir():
        return {"status": "not available", "message": f"no folder {folder.name}"}
    try:
        rep = replay(folder, timeout=60.0)
    except SolverMissing as exc:
        return {"status": "not available", "message": str(exc)}
    return {"status": rep["status"], "folder": "proofs/smt2",
            "solvers": {s: ("executable" if how.startswith("executable") else "cvc5 wheel (SMT-LIB2 front end)")
                        for s, how in rep["solvers"].items()},
            "claims": {c: v["status"] for c, v in rep["claims"].items()},
            "files": [{"file": f["file"], "status": f["status"], "seconds": sum(a.get("seconds", 0.0)
                                                                                for a in f["answers"].values())}
                      for f in rep["files"]]}


def replay_stage(progress: Progress) -> dict:
    return run_stage(_replay_smt2, progress, "replay the SMT-LIB2 files (proofs/smt2) with the solver executables")


def _search(seed: int, max_examples: int, target: str = "collision", out: "str | Path | None" = None) -> dict:
    """A seeded search with a fixed number of examples and no example database (a replayed database entry would
    make two runs differ): the same seed gives the same report."""
    from .search.engine import run_search

    result = to_json_value(run_search(target, max_examples=max_examples, seed=seed, separation=RELAXED_SEPARATION,
                                      algorithm="relaxed", kernel="exact", out=None if out is None else str(out),
                                      use_database=False))
    found = [_relative_files(c, out) for c in (result.get("counterexamples") or [])]
    return {"status": "ok" if not found else "failed", "target": result.get("target", target), "seed": seed,
            "separation": result.get("separation", RELAXED_SEPARATION), "max_examples": max_examples,
            "examined": result.get("examined"), "found": len(found), "verdict": result.get("verdict"),
            "closest_margin": result.get("closest_margin"), "counterexamples": found[:10]}


def _relative_files(entry, base):
    """Counterexample file paths relative to the report folder (the report must not depend on where it lives)."""
    if base is None or not isinstance(entry, dict):
        return entry
    root = Path(base).resolve().parent

    def rel(v):
        if isinstance(v, str) and v.startswith(str(root)):
            return str(Path(v).resolve().relative_to(root)).replace("\\", "/")
        if isinstance(v, dict):
            return {k: rel(x) for k, x in v.items()}
        if isinstance(v, list):
            return [rel(x) for x in v]
        return v

    return rel(entry)


def search_stage(seed: int, max_examples: int, progress: Progress, out: "str | Path | None" = None) -> dict:
    return run_stage(lambda: _search(seed, max_examples, out=out), progress,
                     f"adversarial search near 2√3 (target collision, {max_examples} examples, seed {seed})")


# ----- the whole job ---------------------------------------------------------------------------------------------
def run_pipeline(suite=None, *, kernels=("float", "exact"), prove: bool = True, sharp: bool = True,
                 search: bool = True, search_out: "str | Path | None" = None,
                 seed: int = DEFAULT_SEED, search_examples: int = DEFAULT_SEARCH_EXAMPLES,
                 progress: "Progress | None" = None, title: str = "amapf-verify report", engine=None):
    """Run every stage; returns ``(report, artifacts)`` — the report model and ``{name: InstanceArtifacts}``.

    ``suite``: ``[(name, Instance)]``; None → the embedded instances.  ``engine``: an entered
    :class:`amapf_verify.engines.Engine` to run the per-instance checks on (default: here, one after another).
    """
    progress = progress or Progress()
    t0 = time.perf_counter()
    report: dict = {"format": REPORT_FORMAT, "title": title, "certified": False}
    suite_stage: dict = {}
    if suite is None:
        loaded: dict = {}

        def load():
            loaded["suite"] = embedded_suite()
            return {"status": "ok", "instances": [n for n, _ in loaded["suite"]]}

        suite_stage = run_stage(load, progress, "load the embedded instances")
        suite = loaded.get("suite", [])
        report["suite"] = {"source": "embedded", **suite_stage}
    else:
        report["suite"] = {"source": "given", "status": "ok", "instances": [n for n, _ in suite]}
    instances, artifacts = [], {}
    if engine is not None:
        instances, artifacts = check_suite_on(engine, suite, kernels, progress)
    for name, instance in (suite if engine is None else ()):
        rec, art = check_instance(name, instance, kernels=kernels, progress=progress)
        instances.append(rec)
        artifacts[name] = art
    report["instances"] = instances
    report["lemmas"] = prove_all(progress, sharp=sharp) if prove else []
    if prove:
        report["smt2_replay"] = replay_stage(progress)
    if not prove:  # asked not to prove: the lemma claims read "skipped", not "not available"
        report["proofs"] = {"status": "skipped"}
    report["search"] = (search_stage(seed, search_examples, progress, out=search_out) if search
                        else {"status": "skipped"})
    report["versions"] = versions()
    report["certified"] = report_certified(report, require_search=search, require_proofs=prove)
    from .report.claims import claims

    report["claims"] = claims(report)
    report["seconds"] = round(time.perf_counter() - t0, 3)
    return report, artifacts
