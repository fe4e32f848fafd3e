"""The motion being certified: a plan's moves as kernel-number pieces, and their continuity (issue 4, first bullet).

A piece is the geometry's :class:`~amapf_verify.geometry.pieces.Segment` or
:class:`~amapf_verify.geometry.pieces.Arc` (radius² ``radius_sq = |start − center|²``), converted from the plan's
JSON record by :meth:`amapf_verify.model.plan.Path.pieces_in`.  Only the instance and the geometry of the plan are
read; a move's ``info`` annotations are never looked at.
"""

from __future__ import annotations

from ..errors import MalformedInput
from ..geometry.pieces import Arc
from ..geometry.predicates import points_equal, squared_distance
from ..model.plan import Wait


def kpoint(K, p) -> tuple:
    return (K.num(p[0]), K.num(p[1]))


def move_pieces(K, move) -> list:
    """The pieces of one move in kernel K (start of piece k+1 = end of piece k by construction of the format).  A
    wait is the segment from the current point to its own point: of length zero when it is where it should be
    (:func:`check_continuity` reports it when it is not)."""
    return move.path.pieces_in(K)


def check_structure(instance, plan, where: str = "plan") -> None:
    """Malformed input (exit 2): what makes the plan meaningless rather than unsafe — an agent or goal index out
    of range, a radius different from the instance's, decreasing times.  Everything else is a violation."""
    m = len(instance.starts)
    if plan.radius != instance.radius:
        from ..numbers.reading import shown
        from ..numbers import get_kernel

        def text(x):
            return shown(x) if hasattr(x, "denominator") else get_kernel("exact").to_str(x)

        from ..model.snap import DEFAULT_TOLERANCE

        hint = ""
        E = get_kernel("exact")
        r_plan, r_inst = E.num(plan.radius), E.num(instance.radius)
        if float(plan.radius) == float(instance.radius):  # a float planner wrote the double nearest 1/3, say
            hint = (" — it is the double nearest to it, a float planner's rounding: check --snap reads it as the "
                    "instance radius")
        elif E.cmp(abs(r_plan - r_inst), E.num(DEFAULT_TOLERANCE) * r_inst) <= 0:  # 0.333333: 6 digits printed
            hint = (f" — within {DEFAULT_TOLERANCE} r of it, as printed with few digits: check --snap reads it as "
                    "the instance radius")
        raise MalformedInput(f"plan radius {text(plan.radius)} differs from the instance radius "
                             f"{text(instance.radius)}{hint}", f"{where}: radius")
    for i, mv in enumerate(plan.moves):
        if mv.agent >= m:
            raise MalformedInput(f"agent {mv.agent} out of range (the instance has {m} agents)",
                                 f"{where}: moves[{i}].agent")
        if mv.goal >= len(instance.goals):
            raise MalformedInput(f"goal {mv.goal} out of range (the instance has {len(instance.goals)} goals)",
                                 f"{where}: moves[{i}].goal")
        if plan.kind == "timed":
            ts = mv.times
            for k in range(len(ts) - 1):
                if ts[k + 1] < ts[k]:
                    raise MalformedInput(f"times must be non-decreasing (times[{k + 1}] < times[{k}])",
                                         f"{where}: moves[{i}].times")


def check_continuity(K, move_index, move, pieces, current, goal_point, out, labeled: bool = False) -> list:
    """Continuity of one move (violations, not malformations): it starts where its agent stands, every arc ends on
    its own circle (|to − c|² = |from − c|² exactly), every wait is where the agent is, and it ends on the goal it
    names (in a labeled plan agent i's goal is goal i).  Pieces join by the
    format's construction.  Returns ``usable[k]``: False for an off-circle arc, whose motion is undefined."""
    from .certificate import Violation

    agent = move.agent

    def off(p, q) -> dict:  # how far: a rounding-sized offset reads as such (fields of Violation)
        d = K.sqrt(squared_distance(K, p, q))
        return {"distance": K.to_str(d), "distance_float": K.to_float(d)}

    first = pieces[0].start if pieces else kpoint(K, move.path.start)
    if not points_equal(K, first, current):
        far = off(first, current)
        out.append(Violation("continuity", f"move {move_index} starts {far['distance_float']:.3g} away from where "
                             f"agent {agent} stands", move=move_index, agent=agent, piece=0, **far))
    usable = []
    for k, (p, raw) in enumerate(zip(pieces, move.path.pieces)):
        ok = not isinstance(p, Arc) or K.cmp(squared_distance(K, p.end, p.center), p.radius_sq) == 0
        if not ok:
            shift = K.sqrt(squared_distance(K, p.end, p.center)) - K.sqrt(p.radius_sq)
            shift = shift if K.sign(shift) >= 0 else -shift
            out.append(Violation("arc_off_circle", f"arc {k} of move {move_index} ends {K.to_float(shift):.3g} off "
                                 "its circle (|to − center| ≠ |from − center|)", move=move_index, agent=agent,
                                 piece=k, distance=K.to_str(shift), distance_float=K.to_float(shift)))
        if isinstance(raw, Wait) and not points_equal(K, p.start, p.end):
            ok = False
            out.append(Violation("continuity", f"wait {k} of move {move_index} is at ({K.to_float(p.end[0]):.17g}, "
                                 f"{K.to_float(p.end[1]):.17g}), not where agent {agent} is", move=move_index,
                                 agent=agent, piece=k))
        usable.append(ok)
    if labeled and move.goal != agent:
        out.append(Violation("label", f"move {move_index} takes agent {agent} to goal {move.goal}; in a labeled "
                             f"plan agent {agent} must end at goal {agent}", move=move_index, agent=agent))
    end = pieces[-1].end if pieces else kpoint(K, move.path.start)
    if not points_equal(K, end, goal_point):
        far = off(end, goal_point)
        out.append(Violation("wrong_goal", f"move {move_index} ends {far['distance_float']:.3g} away from its goal "
                             f"{move.goal}", move=move_index, agent=agent, **far))
    return usable
