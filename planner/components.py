"""Connected components of the free space F, and the requirement that each holds as many starts as goals.

Agents cannot leave the component of F they start in, so an instance is solvable only when every component holds
as many goals as starts; the planner then assigns within components (a pair in different components has no
geodesic, infinite length, and the min-sum assignment never takes it when a finite one exists).

Components are read off the tangent graph of F (:class:`planner.geodesics.TangentGraph`): two terminals are in
one component of F iff the graph joins them.  The graph's edges are admitted by the float accelerator, which may
admit a curve that is not in F but never rejects one that is (:mod:`planner.freespace`), so a component found
here is never split wrongly: an unbalanced component reported is truly unbalanced.  (Two components that the
accelerator joins across a gap below its slack are examined as one; the exact test of each path the assignment
takes then rejects that edge, and the planner reports the missing path.)
"""

from __future__ import annotations

import numpy as np
from scipy.sparse.csgraph import connected_components

from .errors import PlannerError


class UnbalancedComponent(PlannerError):
    """A connected component of the free space holds more starts than goals, or fewer (exit code 1)."""

    def __init__(self, message, components):
        super().__init__(message)
        #: every unbalanced component: {"component": c, "starts": [...], "goals": [...]}
        self.components = components


def terminal_components(graph) -> list:
    """The components of F that hold a terminal, in order of their smallest start (then goal): a list of
    ``{"component": c, "starts": [agent, ...], "goals": [goal, ...]}`` with instance indices."""
    _, labels = connected_components(graph.T, directed=True, connection="weak")
    nS = graph.nS
    by_label: dict = {}
    for pos in range(graph.nT):
        entry = by_label.setdefault(int(labels[pos]), {"starts": [], "goals": []})
        if pos < nS:
            entry["starts"].append(int(graph.starts[pos]))
        else:
            entry["goals"].append(int(graph.goals[pos - nS]))
    groups = sorted(by_label.values(), key=lambda e: (min(e["starts"], default=np.inf),
                                                     min(e["goals"], default=np.inf)))
    return [{"component": c, **e} for c, e in enumerate(groups)]


def _names(kind, idx):
    shown = ", ".join(map(str, idx[:6])) + (", …" if len(idx) > 6 else "")
    return f"{kind} {shown}" if idx else f"no {kind}"


def check_balanced(graph) -> list:
    """The terminal components (:func:`terminal_components`); raise :class:`UnbalancedComponent` naming every
    component whose start and goal counts differ."""
    comps = terminal_components(graph)
    bad = [c for c in comps if len(c["starts"]) != len(c["goals"])]
    if bad:
        parts = [f"component {c['component']} has {len(c['starts'])} start(s) and {len(c['goals'])} goal(s) "
                 f"({_names('starts', c['starts'])}; {_names('goals', c['goals'])})" for c in bad]
        raise UnbalancedComponent(f"the free space has {len(comps)} connected components holding agents, and "
                                  f"agents cannot leave theirs: " + "; ".join(parts), bad)
    return comps
