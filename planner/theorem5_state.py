"""Theorem 5 on a planner state: every remaining start × goal geodesic with its length, then the decision of
:mod:`amapf_verify.certify.theorem5` (every optimal assignment examined, standalone decided exactly).

Used by ``check-theorem5`` (the instance as given), ``plan --allow-below-bound`` (the state where no goal was
standalone, possibly after some moves) and the search's ``theorem5`` target.  Free space needs no planner: every
geodesic is a segment.  With obstacles the geodesics are the planner's exact tangent-graph paths (that they are
shortest is the planner's construction, not re-proved here).
"""

from __future__ import annotations


def planner_state_costs(p):
    """(goals, paths, costs) for every remaining start × remaining goal of a planner state (``planner._Planner``
    after any number of iterations: filled goals are obstacles of its F).  Paths are the planner's exact
    geodesics; lengths exact for straight paths, else arb balls (:func:`amapf_verify.model.plan.path_length_ball`)."""
    from planner.algorithm import _path_json
    from planner.geodesics import EdgeRejected

    from amapf_verify.certify.theorem5 import PairCost
    from amapf_verify.numbers import get_kernel
    from amapf_verify.model.plan import path_length_ball

    K = get_kernel("exact")
    for _ in range(50):  # an edge the exact F check rejects is banned and the graph rebuilt (as the planner does)
        missing = [g for g in p.rem_goals if not all(p.exact[s, g] for s in p.rem_starts)]
        p.compute_columns(missing)
        try:
            paths, costs = [], []
            for a in p.rem_starts:
                prow, crow = [], []
                for g in p.rem_goals:
                    if not p.D[a, g] < float("inf"):
                        prow.append(None)
                        crow.append(None)
                        continue
                    path = _path_json(K, p.path_for(a, g))
                    prow.append(path)
                    crow.append(_cost(K, path, path_length_ball, PairCost))
                paths.append(prow)
                costs.append(crow)
            return [p.fs.goals[g] for g in p.rem_goals], paths, costs
        except EdgeRejected as exc:  # only the columns whose tree used the edge are recomputed
            p.reject_edge(exc.key)
    raise RuntimeError("the planner kept rejecting tangent-graph edges")


def _cost(K, path, ball_of, PairCost):
    from amapf_verify.model.plan import exact_pair

    if all("line" in pc for pc in path["pieces"]):  # straight pieces: the length is a sum of exact square roots
        cur = exact_pair(path["start"], "path.start")
        total = None
        for pc in path["pieces"]:
            nxt = exact_pair(pc["line"], "line")
            d = K.sqrt((K.num(nxt[0]) - K.num(cur[0])) ** 2 + (K.num(nxt[1]) - K.num(cur[1])) ** 2)
            total = d if total is None else total + d
            cur = nxt
        return PairCost(exact=total if total is not None else K.num(0))
    return PairCost(ball=ball_of(path))


def check_instance(instance) -> dict:
    """The verdict for an instance before any move (free space exactly; with obstacles via planner geodesics)."""
    from amapf_verify.certify.theorem5 import check_free_space, examine, is_free_space
    from amapf_verify.errors import MalformedInput

    if instance.m == 0:
        raise MalformedInput("the instance has no agents: Theorem 5 is about a non-empty assignment", "instance")

    if is_free_space(instance):
        res = check_free_space(instance)
        res["geodesics"] = "segments (free space), exact lengths"
        return res
    from planner.algorithm import _Planner
    from planner.errors import PlannerError

    p = _Planner(instance, "relaxed", "exact", False, False)
    try:
        from planner.components import check_balanced

        check_balanced(p._graph())  # every component of F must hold as many goals as starts
        goals, paths, costs = planner_state_costs(p)
    except PlannerError as exc:  # no assignment reaches every goal: Theorem 5 is about nothing here
        return {"format": "amapf-verify-theorem5-check/1", "verdict": "undecided", "assignments": [],
                "reason": f"no assignment of every goal exists: {exc}"}
    res = examine(goals, instance.radius, paths, costs)
    res["geodesics"] = "planner tangent-graph geodesics (exact paths), lengths exact or arb balls"
    return res
