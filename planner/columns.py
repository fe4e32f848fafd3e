"""Geodesic columns on demand: Dijkstra towards one goal with a length ``limit``, and what the planner keeps of it.

A column (all remaining starts → one goal) is computed in the tangent graph of the current F with scipy's
``dijkstra(limit=…)``: starts within the limit get their length, the others only the certified lower bound
"longer than the limit" (the tangent graph holds every geodesic of F — the accelerator only prunes what is
outside F — so a start it does not reach within the limit is farther in F too).  Of the shortest-path tree only
the nodes on the reached starts' paths are kept (:class:`PathTree`, a few kB instead of 4 bytes per graph
node), which is what lets a later step decide, for one start, whether the newly filled discs touched its path.

This is the planner's one minimal geodesics addition (``planner/geodesics.py`` is the graph's owner): it uses
only ``TangentGraph.T`` / ``nS`` / ``float_point`` / ``circle_of`` and the graph's circle arrays.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse.csgraph import dijkstra

#: memory budget (bytes) of one block of Dijkstra rows
DIJKSTRA_BLOCK_BYTES = 64 << 20


class PathTree:
    """The part of a shortest-path tree towards one goal that the reached starts' paths use."""

    __slots__ = ("graph", "goal_node", "nodes", "parent")

    def __init__(self, graph, goal_node, pred_row, start_nodes):
        self.graph, self.goal_node = graph, int(goal_node)
        on = np.zeros(len(pred_row), dtype=bool)
        cur = np.asarray(start_nodes, dtype=np.int64)
        cur = cur[(pred_row[cur] >= 0)]
        while len(cur):
            on[cur] = True
            nxt = pred_row[cur]
            nxt = nxt[nxt >= 0]
            cur = np.unique(nxt[~on[nxt]])
        on[self.goal_node] = True
        self.nodes = np.nonzero(on)[0].astype(np.int32)
        self.parent = pred_row[self.nodes].astype(np.int32)

    @property
    def nbytes(self) -> int:
        return self.nodes.nbytes + self.parent.nbytes

    def sequence(self, start_node) -> "list | None":
        """Node sequence start → goal, or None if the start is not in the tree."""
        seq = [int(start_node)]
        nodes, parent = self.nodes, self.parent
        while seq[-1] != self.goal_node:
            k = int(np.searchsorted(nodes, seq[-1]))
            if k >= len(nodes) or nodes[k] != seq[-1] or parent[k] < 0:
                return None
            seq.append(int(parent[k]))
        return seq


def columns(graph, start_rows, goal_cols, limit=np.inf):
    """Lengths (len(start_rows) × len(goal_cols); inf where not reached within ``limit``) and one
    :class:`PathTree` per goal column, from Dijkstra run backwards (the graph's transposed matrix) from each goal."""
    out = np.full((len(start_rows), len(goal_cols)), np.inf)
    trees = []
    if not len(goal_cols):
        return out, trees
    s_nodes = np.asarray(start_rows, dtype=np.int64)
    block = max(1, DIJKSTRA_BLOCK_BYTES // (12 * max(graph.N, 1)))
    for lo in range(0, len(goal_cols), block):
        cols = np.asarray(goal_cols[lo:lo + block], dtype=np.int64)
        dist, pred = dijkstra(graph.T, directed=True, indices=graph.nS + cols, return_predecessors=True,
                              limit=limit)
        if len(s_nodes):
            out[:, lo:lo + len(cols)] = dist[:, s_nodes].T
        for k, c in enumerate(cols):
            trees.append(PathTree(graph, graph.nS + c, pred[k], s_nodes))
    return out, trees


def path_clear_of(graph, seq, centres, bound) -> bool:
    """Float test, conservative: every edge of the node sequence stays farther than ``bound`` from every centre
    (segments by their distance; arcs by the distance to their whole circle, which is never more).  The planner
    passes bound = 2r + margin, the margin far above the rounding of these few double operations, so True
    means the path is certainly still in F after those discs were filled."""
    if not len(centres):
        return True
    pts = np.array([graph.float_point(n) for n in seq], dtype=float)
    circ = np.array([graph.circle_of(n) for n in seq])
    A, B = pts[:-1], pts[1:]
    arc = (circ[:-1] >= 0) & (circ[:-1] == circ[1:])
    d = B - A
    L = np.einsum("ij,ij->i", d, d)
    for c in np.asarray(centres, dtype=float).reshape(-1, 2):
        w = c[None, :] - A
        t = np.clip(np.divide(np.einsum("ij,ij->i", w, d), L, out=np.zeros_like(L), where=L > 0), 0, 1)
        dist = np.hypot(*(w - t[:, None] * d).T)
        if arc.any():
            cc = circ[:-1][arc]
            dist[arc] = np.abs(np.hypot(*(graph.C[cc] - c).T) - graph.R[cc])
        if (dist <= bound).any():
            return False
    return True
