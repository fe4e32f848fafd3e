"""Sequential agent gaps: while one agent moves, every other agent stands; every point of the mover's path must be
at distance ≥ 2r from every standing centre (eq. 2 of the paper for one moving and m − 1 standing discs)."""

from __future__ import annotations

from ..geometry.distances import sq_dist_point_piece
from ..numbers.filtered import judge
from .certificate import gap_violation
from .filter import PieceBatch, points_ia, sq_dist_to_points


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
    enclosure = sq_dist_to_points(batch, px, py)

    def exact_sq(i, j):
        return sq_dist_point_piece(K, positions[standing[j]], batch.pieces[i])

    def where(i, j):
        return {"move": move_index, "agent": agent, "piece": keep[i], "other_agent": int(standing[j])}

    def violated(i, j, sq):
        out.append(gap_violation(K, "agent_gap", lambda d: f"agent {agent} comes within {d} of standing agent "
                                 f"{int(standing[j])}", where(i, j), sq, required))

    return judge(K, enclosure, bound, exact_sq, violated, minimum, where)
