"""The motion being certified: a plan's moves as kernel-number pieces, and their continuity (issue 4, first bullet).

A piece is a :class:`Seg` (straight, from ``a`` to ``b``) or an :class:`ArcP` (round ``c`` from ``a`` to ``b``,
counter-clockwise when ``ccw``, radius² ``rho_sq = |a − c|²``).  Only the instance and the geometry of the plan
are read; a move's ``info`` annotations are never looked at.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import MalformedInput
from ..model.plan import Arc


@dataclass(frozen=True)
class Seg:
    a: tuple
    b: tuple


@dataclass(frozen=True)
class ArcP:
    c: tuple
    a: tuple
    b: tuple
    ccw: bool
    rho_sq: object


def sq(K, p, q):
    """|p − q|²."""
    dx, dy = p[0] - q[0], p[1] - q[1]
    return dx * dx + dy * dy


def same_point(K, p, q) -> bool:
    return K.sign(p[0] - q[0]) == 0 and K.sign(p[1] - q[1]) == 0


def kpoint(K, p) -> tuple:
    return (K.num(p[0]), K.num(p[1]))


def move_pieces(K, move) -> list:
    """The pieces of one move in kernel K (start of piece k+1 = end of piece k by construction of the format)."""
    pieces, cur = [], kpoint(K, move.path.start)
    for pc in move.path.pieces:
        to = kpoint(K, pc.to)
        if isinstance(pc, Arc):
            c = kpoint(K, pc.center)
            pieces.append(ArcP(c, cur, to, bool(pc.ccw), sq(K, cur, c)))
        else:
            pieces.append(Seg(cur, to))
        cur = to
    return pieces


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


def check_continuity(K, move_index, move, pieces, current, goal_point, out) -> list:
    """Continuity of one move (violations, not malformations): it starts where its agent stands, every arc ends on
    its own circle (|to − c|² = |from − c|² exactly), and it ends on the goal it names.  Pieces join by the
    format's construction.  Returns ``usable[k]``: False for an off-circle arc, whose motion is undefined."""
    from .certificate import Violation

    agent = move.agent

    def off(p, q) -> dict:  # how far: a rounding-sized offset reads as such (fields of Violation)
        d = K.sqrt(sq(K, p, q))
        return {"distance": K.to_str(d), "distance_float": K.to_float(d)}

    first = pieces[0].a if pieces else kpoint(K, move.path.start)
    if not same_point(K, first, current):
        far = off(first, current)
        out.append(Violation("continuity", f"move {move_index} starts {far['distance_float']:.3g} away from where "
                             f"agent {agent} stands", move=move_index, agent=agent, piece=0, **far))
    usable = []
    for k, p in enumerate(pieces):
        ok = not isinstance(p, ArcP) or K.cmp(sq(K, p.b, p.c), p.rho_sq) == 0
        if not ok:
            shift = K.sqrt(sq(K, p.b, p.c)) - K.sqrt(p.rho_sq)
            shift = shift if K.sign(shift) >= 0 else -shift
            out.append(Violation("arc_off_circle", f"arc {k} of move {move_index} ends {K.to_float(shift):.3g} off "
                                 "its circle (|to − center| ≠ |from − center|)", move=move_index, agent=agent,
                                 piece=k, distance=K.to_str(shift), distance_float=K.to_float(shift)))
        usable.append(ok)
    end = pieces[-1].b if pieces else kpoint(K, move.path.start)
    if not same_point(K, end, goal_point):
        far = off(end, goal_point)
        out.append(Violation("wrong_goal", f"move {move_index} ends {far['distance_float']:.3g} away from its goal "
                             f"{move.goal}", move=move_index, agent=agent, **far))
    return usable
