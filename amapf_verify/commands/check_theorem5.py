"""``amapf-verify check-theorem5 INSTANCE [--json] [-o FILE]`` — does some optimal assignment have no standalone goal?

Decides the paper's Theorem 5 on one instance as given (no goal filled yet), whatever its separation, without
planning: exit 1 with the certified counterexample (an optimal assignment in which every goal is within 2r of
another assigned path), 0 when every optimal assignment has a standalone goal (named), 3 when undecided (ties the
length enclosures cannot separate), 2 for malformed input.  Free space: every geodesic is a segment and every
length exact.  With obstacles the geodesics are the planner's (exact tangent-graph paths), their lengths enclosed
by arb balls.  The decision itself is :mod:`amapf_verify.certify.theorem5`; see docs/proofs.md.
"""

from __future__ import annotations

import json

from ..errors import EXIT_FAILED, EXIT_OK, EXIT_UNKNOWN
from ..jsonio import write_json
from . import add_json_argument

EXIT = {"no-standalone-goal": EXIT_FAILED, "standalone": EXIT_OK, "undecided": EXIT_UNKNOWN}


def add_arguments(parser) -> None:
    parser.add_argument("instance", metavar="INSTANCE", help="instance JSON file, or embedded:NAME")
    parser.add_argument("-o", "--output", metavar="FILE", help="also write the verdict JSON (with the counterexample)")
    add_json_argument(parser)


def planner_state_costs(p):
    """(goals, paths, costs) for every remaining start × remaining goal of a planner state (``planner._Planner``
    after any number of iterations: filled goals are obstacles of its F).  Paths are the planner's exact
    geodesics; lengths exact for straight paths, else arb balls (:func:`amapf_verify.search.targets.path_length_ball`)."""
    from planner.algorithm import _path_json
    from planner.geodesics import EdgeRejected

    from ..certify.theorem5 import PairCost
    from ..numbers import get_kernel
    from ..search.targets import path_length_ball

    K = get_kernel("exact")
    for _ in range(50):  # an edge the exact F check rejects is banned and the graph rebuilt (as the planner does)
        p.refresh_lengths()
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
        except EdgeRejected as exc:
            p.banned.add(exc.key)
            p.graph, p.stale = None, None
            p.path_cache.clear()
    raise RuntimeError("the planner kept rejecting tangent-graph edges")


def _cost(K, path, ball_of, PairCost):
    from ..model.plan import exact_pair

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
    from ..certify.theorem5 import check_free_space, examine, is_free_space

    if is_free_space(instance):
        res = check_free_space(instance)
        res["geodesics"] = "segments (free space), exact lengths"
        return res
    from planner.algorithm import _Planner

    p = _Planner(instance, "relaxed", "exact", False, False)
    goals, paths, costs = planner_state_costs(p)
    res = examine(goals, instance.radius, paths, costs)
    res["geodesics"] = "planner tangent-graph geodesics (exact paths), lengths exact or arb balls"
    return res


def run(args) -> int:
    from ..certify.theorem5 import summary_line
    from .plan import _load

    instance = _load(args.instance)
    res = check_instance(instance)
    res["instance"] = instance.to_json() if res["verdict"] == "no-standalone-goal" else instance.name
    res["scope"] = "the instance as given (no goal filled)"
    if args.output:
        write_json(args.output, res)
    if args.json:
        print(json.dumps(res, sort_keys=True))
    else:
        print(f"check-theorem5: {summary_line(res)}")
    return EXIT[res["verdict"]]
