"""Sequential agent gaps: while one agent moves, every other agent stands; every point of the mover's path must be
at distance ≥ 2r from every standing centre (eq. 2 of the paper for one moving and m − 1 standing discs)."""

from __future__ import annotations

import math

import numpy as np

from ..geometry.distances import sq_dist_point_piece
from ..numbers.filtered import judge
from .certificate import Minimum, gap_violation
from .filter import PieceBatch, points_ia, sq_dist_to_points, within_reach

#: standing agents farther than √PRUNE_FACTOR · 2r from the box of a move are not measured: they can neither
#: violate nor hold the minimum once some gap within that reach is known (otherwise the move is measured against all)
PRUNE_FACTOR = 16


def check_move_against_standing(K, move_index, agent, pieces, usable, standing, positions, bound, required,
                                minimum, out, standing_ia=None):
    """``standing``: the standing agents' indices, ``positions[b]`` their centres; ``standing_ia``: the centres'
    (xs, ys) interval arrays when the caller keeps them up to date (else computed here).  ``usable[k]`` is False
    for pieces already reported malformed (an arc whose end is off its circle): they are skipped.  Returns the
    number of exact evaluations."""
    keep = [k for k in range(len(pieces)) if usable[k]]
    if not keep or not len(standing):
        return 0
    batch = PieceBatch(K, [pieces[k] for k in keep])
    px, py = standing_ia if standing_ia is not None else points_ia(K, [positions[b] for b in standing])

    measured = {}  # (piece, standing agent) → exact squared distance, kept if the move is measured again

    def measure(cols):
        """Judge the move against the standing agents ``standing[cols]``: (their minimum, violations)."""
        found, violations = Minimum(K), []
        found.hi = minimum.hi  # a candidate above the minimum so far is not worth an exact evaluation
        enclosure = sq_dist_to_points(batch, px.take(cols), py.take(cols))

        def exact_sq(i, j):
            key = (i, int(standing[cols[j]]))
            if key not in measured:
                measured[key] = sq_dist_point_piece(K, positions[key[1]], batch.pieces[i])
            return measured[key]

        def where(i, j):
            return {"move": move_index, "agent": agent, "piece": keep[i], "other_agent": int(standing[cols[j]])}

        def violated(i, j, sq):
            violations.append(gap_violation(K, "agent_gap", lambda d: f"agent {agent} comes within {d} of standing "
                                            f"agent {int(standing[cols[j]])}", where(i, j), sq, required))

        judge(K, enclosure, bound, exact_sq, violated, found, where)
        return found, violations

    b_hi = K.interval(bound)[1] if K.exact else float(bound)
    reach = math.nextafter(math.sqrt(PRUNE_FACTOR * b_hi), math.inf)  # ≥ √PRUNE_FACTOR · 2r
    found, violations = measure(np.nonzero(within_reach(px, py, batch.box(), reach))[0])
    if not found.hi <= math.nextafter(reach * reach, -math.inf):  # no gap surely within reach: measure them all
        found, violations = measure(np.arange(len(standing)))
    out.extend(violations)
    if found.sq is not None:
        minimum.offer(found.sq, found.where)
    return len(measured)
