"""``certify(instance, plan)``: the independent exact certifier of a plan (issue 4).

Reads only the instance and the plan's geometry — never the planner, never a move's ``info``.  Checks, each in
its own module: continuity (:mod:`.motion`), obstacle and bounds clearance (:mod:`.clearance`), sequential agent
gaps (:mod:`.sequential`), timed agent gaps (:mod:`.timed`), goal occupancy (:mod:`.goals`).
"""

from __future__ import annotations

import numpy as np

from ..model.plan import Wait
from ..numbers import get_kernel
from .certificate import Certificate, Minimum, Violation, gap_violation, merge_duplicates
from .clearance import Obstacles, check_clearance
from ..numbers.filtered import judge
from .filter import points_ia
from .goals import check_goals
from ..geometry.pieces import Segment
from .motion import check_continuity, check_structure, kpoint, move_pieces
from .sequential import check_move_against_standing


#: violations located (closest-approach point) per certificate; the rest keep move/piece/size only
MAX_LOCATED = 200


def _locate(K, instance, plan, violations) -> None:
    """Attach the closest-approach point to each contact violation (see :mod:`.witness`): in a sequential plan
    against standing agents and obstacles; in a timed plan against obstacles, with the time interval the centre is
    there (timed agent gaps are located by the timed check itself)."""
    from .witness import locate

    timed = plan.kind == "timed"
    for v in [v for v in violations if v.gap is not None and not (timed and v.check == "agent_gap")][:MAX_LOCATED]:
        where = locate(K, instance, plan, v)
        if where is not None:
            v.point, v.parameter = where["point"], where["parameter"]
            if timed:
                v.time = _time_at(K, plan.moves[v.move], v.piece, where["parameter"])


def _time_at(K, move, piece: int, parameter: float) -> list:
    """[t, t] when a piece's closest approach is at ``parameter`` (constant speed on the piece); a wait's span."""
    t0, t1 = K.to_float(K.num(move.times[piece])), K.to_float(K.num(move.times[piece + 1]))
    if isinstance(move.path.pieces[piece], Wait):
        return [t0, t1]
    t = t0 + parameter * (t1 - t0)
    return [t, t]


def certify(instance, plan, kernel="exact", progress=None, tolerance=None) -> Certificate:
    """Certify ``plan`` for ``instance``; raises MalformedInput when the plan does not fit the instance.
    ``progress(done, total)``, if given, is called after every move (the CLI shows it on a terminal).

    ``tolerance`` (a number 0 < TOL < 1, units of r): certify the weaker claim "within TOL·r" instead — agents
    ≥ (2 − TOL)·r apart, ≥ (1 − TOL)·r from obstacles and bounds, no piece more than TOL·r ahead of the speed
    bound — exactly as strictly as the plain claim.  ``check --tolerance`` reports it as its own verdict."""
    K = get_kernel(kernel)
    check_structure(instance, plan)
    r = K.num(instance.radius)
    slack = None if tolerance is None else K.num(tolerance) * r
    two_r = 2 * r if slack is None else 2 * r - slack
    clear_r = r if slack is None else r - slack
    agent_bound, obstacle_bound = two_r * two_r, clear_r * clear_r
    starts = [kpoint(K, p) for p in instance.starts]
    goals = [kpoint(K, p) for p in instance.goals]
    obs = Obstacles(K, instance)
    violations: list = []
    agent_min, clear_min = Minimum(K), Minimum(K)
    counts = {"moves": len(plan.moves), "pieces": 0, "exact_evaluations": 0}

    moved = [False] * len(starts)
    positions = list(starts)
    pos_x, pos_y = points_ia(K, starts)  # kept up to date: one agent's entry changes per move
    all_pieces = []  # (move index, pieces, usable) for the timed check
    clear_items = []  # (move index, agent, piece index, piece) for the clearance check
    for i, mv in enumerate(plan.moves):
        pieces = move_pieces(K, mv)
        counts["pieces"] += len(pieces)
        if moved[mv.agent]:
            violations.append(Violation("moved_twice", f"agent {mv.agent} moves a second time in move {i}",
                                        move=i, agent=mv.agent))
        usable = check_continuity(K, i, mv, pieces, positions[mv.agent], goals[mv.goal], violations,
                                  labeled=plan.agents == "labeled")
        if plan.kind == "sequential":
            others = np.arange(len(starts)) != mv.agent
            counts["exact_evaluations"] += check_move_against_standing(
                K, i, mv.agent, pieces, usable, np.nonzero(others)[0], positions, agent_bound, two_r, agent_min,
                violations, standing_ia=(pos_x.take(others), pos_y.take(others)))
        clear_items += [(i, mv.agent, k, p) for k, p in enumerate(pieces) if usable[k]]
        all_pieces.append((i, pieces, usable))
        moved[mv.agent] = True
        if progress is not None:
            progress(i + 1, len(plan.moves))
        if pieces:
            positions[mv.agent] = pieces[-1].end
            ex, ey = points_ia(K, [pieces[-1].end])
            pos_x.lo[mv.agent], pos_x.hi[mv.agent] = ex.lo[0], ex.hi[0]
            pos_y.lo[mv.agent], pos_y.hi[mv.agent] = ey.lo[0], ey.hi[0]

    idle = [a for a in range(len(starts)) if not moved[a]]
    # an agent that never moves must itself stand clear of the obstacles (a point piece)
    clear_items += [(None, a, None, Segment(starts[a], starts[a])) for a in idle]
    counts["exact_evaluations"] += check_clearance(K, obs, clear_items, obstacle_bound, clear_r, clear_min,
                                                   violations)
    if plan.kind == "sequential":
        counts["exact_evaluations"] += _idle_pairs(K, idle, starts, agent_bound, two_r, agent_min, violations)
    else:
        from .speed import check_speed
        from .timed import check_timed

        counts["exact_evaluations"] += check_timed(K, plan, starts, all_pieces, agent_bound, two_r, agent_min,
                                                   violations)
        counts["exact_evaluations"] += check_speed(K, plan, all_pieces, r, violations, slack)
    check_goals(K, goals, positions, violations, labeled=plan.agents == "labeled")
    violations = merge_duplicates(violations)
    _locate(K, instance, plan, violations)
    return Certificate(kernel=K.name, kind=plan.kind, radius_text=K.to_str(r), violations=violations,
                       min_agent_gap=agent_min.to_json(two_r), min_clearance=clear_min.to_json(clear_r), counts=counts)


def _idle_pairs(K, idle, starts, bound, required, minimum, out) -> int:
    """Agents that never move stand together the whole time: every such pair must be ≥ 2r apart (pairs with a
    moving agent are covered by that agent's path, which starts and ends where it stands)."""
    if len(idle) < 2:
        return 0
    from .filter import points_ia

    px, py = points_ia(K, [starts[a] for a in idle])
    return _pairwise_points(K, idle, [starts[a] for a in idle], px, py, bound, required, minimum, out)


def _pairwise_points(K, agents, pts, px, py, bound, required, minimum, out) -> int:
    X = px.like(px.lo[:, None], px.hi[:, None]) - px.like(px.lo[None, :], px.hi[None, :])
    Y = py.like(py.lo[:, None], py.hi[:, None]) - py.like(py.lo[None, :], py.hi[None, :])
    enc = X.square() + Y.square()
    n = len(pts)
    upper = np.triu(np.ones((n, n), dtype=bool), 1)
    enc.lo = np.where(upper, enc.lo, np.inf)  # each unordered pair once
    enc.hi = np.where(upper, enc.hi, np.inf)

    def exact_sq(i, j):
        dx, dy = pts[i][0] - pts[j][0], pts[i][1] - pts[j][1]
        return dx * dx + dy * dy

    def where(i, j):
        return {"agent": agents[i], "other_agent": agents[j]}

    def violated(i, j, sq):
        out.append(gap_violation(K, "agent_gap", lambda d: f"standing agents {agents[i]} and {agents[j]} are {d} "
                                 "apart", where(i, j), sq, required))

    return judge(K, enc, bound, exact_sq, violated, minimum, where)
