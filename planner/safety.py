"""The planner's own check of a sequential plan before it is written (``amapf-verify plan`` refuses to write a plan
that fails it): every move against every standing agent (≥ 2r) and the obstacles and walls (≥ r), with the
kernel's exact predicates after a float batch filter.  The independent certifier (``amapf-verify check``) is
separate and never imports the planner; this is the producer's guard, not the certificate."""

from __future__ import annotations

import numpy as np

from amapf_verify import geometry as G
from amapf_verify.numbers import get_kernel

from .freespace import FreeSpace
from .paths import arc, segment


def _pieces(K, path):
    """The plan path's pieces with their float shadows."""
    return [arc(K, p.center, p.start, p.end, p.ccw, K.sqrt(p.radius_sq)) if isinstance(p, G.Arc)
            else segment(K, p.start, p.end) for p in path.pieces_in(K)]


def check_moves(instance, plan, kernel="exact", limit: int = 20) -> list[str]:
    """Violations (at most ``limit``) of a sequential plan whose numbers live in ``kernel``; [] when safe."""
    K = get_kernel(kernel)
    fs = FreeSpace(K, instance)
    starts = [(K.num(x), K.num(y)) for x, y in instance.starts]
    goals = fs.goals
    starts_f = np.array([[float(x), float(y)] for x, y in instance.starts]).reshape(-1, 2)
    moved, used = set(), set()
    out = []
    two_r = 2 * fs.rf
    for k, mv in enumerate(plan.moves):
        if len(out) >= limit:
            break
        where = f"move {k} (agent {mv.agent} → goal {mv.goal})"
        if not (0 <= mv.agent < instance.m and 0 <= mv.goal < instance.m):
            out.append(f"{where}: agent or goal index out of range")
            continue
        if mv.agent in moved or mv.goal in used:
            out.append(f"{where}: agent moved twice or goal filled twice")
        if not G.points_equal(K, mv.path.start, starts[mv.agent]):
            out.append(f"{where}: the path does not start at the agent's start")
        if not G.points_equal(K, mv.path.end, goals[mv.goal]):
            out.append(f"{where}: the path does not end at its goal")
        standing = [a for a in range(instance.m) if a not in moved and a != mv.agent]
        sf = starts_f[standing]
        for p_idx, pc in enumerate(_pieces(K, mv.path)):
            why = fs.piece_in_free_space(pc)
            if why is not None:
                out.append(f"{where}, piece {p_idx}: {why}")
            if standing:
                d = pc.shadow.float_distance(sf)
                for s in np.nonzero(d <= two_r + fs.margin)[0]:
                    a = standing[s]
                    if G.compare_sq(K, G.sq_dist_point_piece(K, starts[a], pc), fs.four_r_sq_check) < 0:
                        out.append(f"{where}, piece {p_idx}: closer than 2r to the standing agent {a}")
        moved.add(mv.agent)
        used.add(mv.goal)
        fs.fill(mv.goal)
    if len(moved) != instance.m and len(out) < limit:
        out.append(f"the plan moves {len(moved)} of {instance.m} agents")
    return out
