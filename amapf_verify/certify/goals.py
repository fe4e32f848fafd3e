"""Goal occupancy (the problem statement of section 3): at the end every goal holds exactly one agent, each
centre exactly on it.  Agents that never move stay at their starts and count where they stand."""

from __future__ import annotations

import numpy as np

from .certificate import Violation
from .filter import points_ia
from ..geometry.predicates import points_equal


def check_goals(K, goals, final_positions, out, labeled: bool = False) -> None:
    """``goals``: kernel points; ``final_positions``: kernel point per agent.  Only pairs whose coordinate
    enclosures overlap are compared exactly.  ``labeled``: goal g must hold agent g."""
    holders = [[] for _ in goals]
    if goals and final_positions:
        gx, gy = points_ia(K, goals)
        px, py = points_ia(K, final_positions)
        overlap = ((px.lo[:, None] <= gx.hi[None, :]) & (px.hi[:, None] >= gx.lo[None, :])
                   & (py.lo[:, None] <= gy.hi[None, :]) & (py.hi[:, None] >= gy.lo[None, :]))
        for agent, g in zip(*np.nonzero(overlap)):
            if points_equal(K, final_positions[agent], goals[g]):
                holders[int(g)].append(int(agent))
    for g, agents in enumerate(holders):
        if labeled and len(agents) == 1 and agents[0] != g:
            out.append(Violation("goals", f"goal {g} is occupied by agent {agents[0]} at the end (a labeled plan "
                                 f"needs agent {g} there)", agent=agents[0]))
        elif len(agents) != 1:
            what = "no agent" if not agents else f"{len(agents)} agents ({', '.join(map(str, agents))})"
            out.append(Violation("goals", f"goal {g} is occupied by {what} at the end (needs exactly one)",
                                 agent=agents[0] if agents else None))
