"""One sweep run — the unit of work a worker does: plan (the chosen algorithm and kernel) → certify the plan with
the independent certifier (exact) → re-check every recorded planner decision exactly → per-run lemma checks.

:func:`run_one` takes a task (plain JSON: ``{"id", "params", "instance", "algorithm", "kernel",
"allow_below_bound"}``) and returns one flat results row (plain JSON).  A stage that crashes makes the row's
status ``"error"`` with the message and where — a crash is never reported as a plan that failed or a claim that
was refuted.  Below the algorithm's separation / clearance requirement the run is made only with
``allow_below_bound`` (the planner's own requirement check is then skipped, ``planner.plan(check=False)``);
otherwise the row says ``"below bound, not run"``.
"""

from __future__ import annotations

import time
import traceback
from collections import Counter
from pathlib import Path

#: the planner phases timed inside ``plan`` (PlanResult.phases), reported as columns
PLANNER_PHASES = ("requirements", "geodesics", "assignment", "standalone_blocker", "constructions")

STATUSES = ("verified", "not verified", "unsolved", "below bound, not run", "error", "lost")


def _where(exc: BaseException) -> str:
    frames = traceback.extract_tb(exc.__traceback__)
    if not frames:
        return ""
    return f"{Path(frames[-1].filename).name}:{frames[-1].lineno}"


def empty_row(task: dict) -> dict:
    """The row's columns with nothing measured yet (every row has every column, in this order)."""
    params = task.get("params", {})
    row = {"id": task["id"], "source": params.get("source", ""), "name": params.get("name", ""),
           "m": params.get("m"), "separation": params.get("separation", ""),
           "separation_value": params.get("separation_value"), "clearance": params.get("clearance", ""),
           "obstacles": params.get("obstacles"), "seed": params.get("seed"),
           "algorithm": task.get("algorithm"), "kernel": task.get("kernel"),
           "status": None, "valid": None, "below_bound": None, "requirement_violations": None, "ran": False,
           "solved": None, "failure": None, "certified": None, "decisions_confirmed": None,
           "lemma_checks_ok": None, "verified": None,
           "cost": None, "lower_bound": None, "cost_gap": None, "cost_gap_per_mr": None, "within_cost_bound": None,
           "steps_5": None, "steps_6a": None, "steps_6b": None,
           "filled_goal_arcs": None, "wrapping_moves": None, "wrapping_moves_6": None, "wrapping_moves_6b": None,
           "corner_arcs": None,
           "theorem5_verdict": None, "theorem5_iteration": None,
           "violations": None, "violation_kinds": None, "decision_disagreements": None, "lemma_checked": None, "lemma_violations": None,
           "t_validate": None, "t_plan": None, "t_certify": None, "t_recheck": None, "t_lemma_checks": None,
           "t_theorem5_check": None, "t_total": None}
    for phase in PLANNER_PHASES:
        row[f"t_plan_{phase}"] = None
    row["error"] = None
    return row


def run_one(task: dict) -> dict:
    """Run one task (see the module docstring); returns its results row."""
    row = empty_row(task)
    import planner  # noqa: F401  (imported before the clock starts: a fresh worker's first run is not slower)
    import proofs.per_run  # noqa: F401

    from .. import certify  # noqa: F401

    t_start = time.perf_counter()
    try:
        _run(task, row)
    except Exception as exc:  # a crash inside a part: this run's verdict is "error", with what and where
        row["status"] = "error"
        row["error"] = f"{type(exc).__name__}: {exc}"[:500] + f" ({_where(exc)})"
    row["t_total"] = round(time.perf_counter() - t_start, 6)
    return row


def _timed(row: dict, column: str, fn):
    t0 = time.perf_counter()
    try:
        return fn()
    finally:
        row[column] = round(time.perf_counter() - t0, 6)


def _run(task: dict, row: dict) -> None:
    import planner
    from planner.algorithm import CLEARANCE, SEPARATION

    from ..certify import certify, recheck_trace
    from ..model import Instance, snap_to_exact
    from ..model.validation import validate

    instance = Instance.from_json(task["instance"], f"task {task['id']}")
    algorithm, kernel = task["algorithm"], task["kernel"]
    if row["m"] is None:
        row["m"] = instance.m
    if row["obstacles"] is None:
        row["obstacles"] = len(instance.obstacles)

    # the algorithm's requirements, decided exactly (the planner is then told not to decide them again)
    valid = _timed(row, "t_validate", lambda: validate(instance, separation=SEPARATION[algorithm],
                                                       clearance=CLEARANCE, kernel="exact"))
    row["valid"] = bool(valid.valid)
    row["below_bound"] = not valid.valid
    row["requirement_violations"] = len(valid.violations)
    if not valid.valid and not task.get("allow_below_bound"):
        row["status"] = "below bound, not run"
        return
    row["ran"] = True

    try:
        res = _timed(row, "t_plan", lambda: planner.plan(instance, algorithm, kernel, trace=True, check=False,
                                                         progress=False, raise_errors=True))
    except planner.NoStandaloneGoal as exc:
        _no_standalone_goal(row, exc)
        return
    except planner.PlannerError as exc:  # the free space does not connect a start to its goals
        row["solved"], row["failure"], row["status"] = False, "stuck", "unsolved"
        row["error"] = str(exc)[:500]
        return
    row["solved"] = bool(res.solved)
    row["failure"] = res.failure
    steps = res.steps or {}
    row["steps_5"], row["steps_6a"], row["steps_6b"] = (int(steps.get(k, 0)) for k in ("5", "6a", "6b"))
    for phase in PLANNER_PHASES:
        if phase in (res.phases or {}):
            row[f"t_plan_{phase}"] = round(float(res.phases[phase]), 6)
    if res.lower_bound is not None:
        row["lower_bound"] = float(res.lower_bound)
    if not res.solved:
        row["status"] = "unsolved"
        row["error"] = None if res.error is None else str(res.error)[:500]
        return
    # path lengths hold π (arcs): the planner reports cost and lower bound as floats; the gap is informative
    # here (the search's cost-bound target decides Theorem 6's bound with rigorous balls)
    row["cost"] = float(res.cost)
    row["cost_gap"] = row["cost"] - row["lower_bound"]
    row["cost_gap_per_mr"] = row["cost_gap"] / (instance.m * float(instance.radius))
    row["within_cost_bound"] = res.cost_bound_ok

    plan = snap_to_exact(res.plan, instance) if res.plan.kernel == "float" else res.plan
    cert = _timed(row, "t_certify", lambda: certify(instance, plan, kernel="exact"))
    row["certified"] = bool(cert.certified)
    row["violations"] = len(cert.violations)
    kinds = Counter(v.check for v in cert.violations)
    row["violation_kinds"] = ";".join(f"{k}:{n}" for k, n in sorted(kinds.items()))
    wraps = filled_goal_wraps(instance, plan, [mv.info.get("branch") for mv in res.plan.moves])
    row.update(wraps)
    report = _timed(row, "t_recheck", lambda: recheck_trace(instance, res.trace, kernel="exact"))
    row["decisions_confirmed"] = bool(report.agrees)
    row["decision_disagreements"] = len(report.disagreements)
    lemmas = _timed(row, "t_lemma_checks", lambda: _lemma_checks(instance, res.trace))
    row["lemma_checked"], row["lemma_violations"] = lemmas
    row["lemma_checks_ok"] = lemmas[1] == 0
    row["verified"] = row["certified"] and row["decisions_confirmed"] and row["lemma_checks_ok"]
    row["status"] = "verified" if row["verified"] else "not verified"


def filled_goal_wraps(instance, plan, branches=None) -> dict:
    """How often the plan turns round a *filled* goal: arcs of radius 2r centred on a goal filled by an earlier
    move (decided exactly: the centre equals the goal, the arc's first point is at squared distance 4r² from it),
    the moves with at least one, and among them the step-6 moves and the "6b" moves (last-exit: the junction P
    inside B(τ, 2r), the Lemma 5 case) by ``branches`` (the planner's per-move branch, in move order); and the
    arcs of radius r round anything else (``corner_arcs``: the planner's other arcs turn round obstacle corners).
    Informative columns (they test no claim)."""
    from ..model.plan import Arc
    from ..numbers import get_kernel

    import numpy as np

    K = get_kernel("exact")
    goals = [(K.num(g[0]), K.num(g[1])) for g in instance.goals]
    goals_f = np.array([[K.to_float(x), K.to_float(y)] for x, y in goals], dtype=float).reshape(-1, 2)
    r_sq = K.num(instance.radius) ** 2
    four_r_sq = 4 * r_sq
    filled: set = set()
    arcs = moves = moves_6 = moves_6b = corners = 0
    for k, mv in enumerate(plan.moves):
        cur, n = (K.num(mv.path.start[0]), K.num(mv.path.start[1])), 0
        for pc in mv.path.pieces:
            to = (K.num(pc.to[0]), K.num(pc.to[1]))
            if isinstance(pc, Arc):
                c = (K.num(pc.center[0]), K.num(pc.center[1]))
                # floats only pick the candidate goals (a centre equal to a goal is within rounding of it);
                # equality and the radius are decided exactly
                near = np.nonzero(np.abs(goals_f - [K.to_float(c[0]), K.to_float(c[1])]).max(axis=1) < 1e-6)[0]
                rho_sq = (cur[0] - c[0]) ** 2 + (cur[1] - c[1]) ** 2
                if any(int(g) in filled and K.sign(c[0] - goals[g][0]) == 0 and K.sign(c[1] - goals[g][1]) == 0
                       for g in near) and K.sign(rho_sq - four_r_sq) == 0:
                    n += 1
                elif K.sign(rho_sq - r_sq) == 0:
                    corners += 1
            cur = to
        branch = branches[k] if branches is not None and k < len(branches) else None
        arcs += n
        moves += n > 0
        moves_6 += n > 0 and branch in ("6a", "6b")
        moves_6b += n > 0 and branch == "6b"
        filled.add(mv.goal)
    return {"filled_goal_arcs": arcs, "wrapping_moves": moves, "wrapping_moves_6": moves_6,
            "wrapping_moves_6b": moves_6b, "corner_arcs": corners}


def _no_standalone_goal(row: dict, exc) -> None:
    """The planner found no standalone goal for its optimal assignment; certify it on the planner's state (every
    possibly optimal assignment examined, lengths exact or arb balls: ``amapf_verify.certify.theorem5``) — at
    iteration 0 a certified verdict is a counterexample to Theorem 5 for the instance itself."""
    from planner.theorem5_state import planner_state_costs

    from ..certify.theorem5 import examine

    p = exc.planner
    row["solved"], row["failure"], row["status"] = False, "no_standalone_goal", "unsolved"
    row["error"] = str(exc)[:500]
    steps = p.steps if p is not None else {}
    row["steps_5"], row["steps_6a"], row["steps_6b"] = (int(steps.get(k, 0)) for k in ("5", "6a", "6b"))
    if p is not None and p.lower_bound is not None:
        row["lower_bound"] = float(p.lower_bound)
    row["theorem5_iteration"] = int((exc.state or {}).get("iteration", 0))
    if p is not None:
        goals, paths, costs = planner_state_costs(p)
        row["theorem5_verdict"] = _timed(row, "t_theorem5_check",
                                         lambda: examine(goals, p.inst.radius, paths, costs)["verdict"])


def _lemma_checks(instance, trace) -> tuple:
    """(checks made, violations + lemma failures) of ``proofs.per_run.check_trace`` on the run's trace."""
    from proofs.per_run import check_trace

    result = check_trace(trace, instance.to_json())
    checked = sum(int(v) for v in (result.get("checked") or {}).values())
    bad = len(result.get("violations") or []) + len(result.get("lemma_failures") or [])
    return checked, bad
