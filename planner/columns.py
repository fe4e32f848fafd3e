"""Geodesic columns on demand: Dijkstra towards one goal with a length ``limit``, and what the planner keeps of it.

A column (all remaining starts → one goal) is computed in the tangent graph of the current F with scipy's
``dijkstra(limit=…)``: starts within the limit get their length, the others only the certified lower bound
"longer than the limit" (the tangent graph holds every geodesic of F — the accelerator only prunes what is
outside F — so a start it does not reach within the limit is farther in F too).  Of the shortest-path tree only
the nodes on the reached starts' paths are kept (:class:`PathTree`, a few kB instead of 4 bytes per graph
node), which is what lets a later step decide, for one start, whether the newly filled discs touched its path.

With an engine (``plan(..., engine=)``: ``processes`` or ``dask``, amapf_verify.engines) the batches of a large
request run on its workers (:func:`columns_task`); the graph's matrix is shipped once per graph version.  The
numbers are the same wherever a column is computed: Dijkstra per goal is deterministic and independent of the
other goals of its call.

This is the planner's one minimal geodesics addition (``planner/geodesics.py`` is the graph's owner): it uses
only ``TangentGraph.T`` / ``nS`` / ``float_point`` / ``circle_of`` and the graph's circle arrays.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse.csgraph import dijkstra

#: memory budget (bytes) of one Dijkstra call's rows (distances and predecessors, 12 bytes per node and goal):
#: scipy fills a whole row per goal whatever the limit, so the call is bound by writing them — rows that stay in
#: the cache are 1.5–2× faster than 64 MB blocks (m = 1000, 319k nodes); a call's rows are independent of its
#: other goals, so the block changes no number
DIJKSTRA_BLOCK_BYTES = 16 << 20


def tree_arrays(pred_row, start_nodes, goal_node):
    """The nodes on the reached starts' paths in one shortest-path tree (``pred_row``: predecessors towards
    ``goal_node``) and each one's parent: what a :class:`PathTree` keeps."""
    on = np.zeros(len(pred_row), dtype=bool)
    cur = np.asarray(start_nodes, dtype=np.int64)
    cur = cur[(pred_row[cur] >= 0)]
    while len(cur):  # each node has one parent: the front never grows (repeats are harmless, no sort needed)
        on[cur] = True
        nxt = pred_row[cur]
        nxt = nxt[nxt >= 0]
        cur = nxt[~on[nxt]]
    on[int(goal_node)] = True
    nodes = np.nonzero(on)[0].astype(np.int32)
    return nodes, pred_row[nodes].astype(np.int32)


class PathTree:
    """The part of a shortest-path tree towards one goal that the reached starts' paths use."""

    __slots__ = ("graph", "goal_node", "nodes", "parent")

    def __init__(self, graph, goal_node, nodes, parent):
        self.graph, self.goal_node = graph, int(goal_node)
        self.nodes, self.parent = nodes, parent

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


def column_batch(T, nS, start_rows, goal_cols, limit=np.inf):
    """Dijkstra backwards (``T``: the graph's transposed CSR matrix) from each goal column (node nS + column):
    the lengths from the starts (len(start_rows) × len(goal_cols); inf beyond ``limit``) and, per column, the
    :func:`tree_arrays` of its shortest-path tree.  The columns are independent: any split of ``goal_cols``
    gives the same numbers (what lets an engine compute them elsewhere)."""
    out = np.full((len(start_rows), len(goal_cols)), np.inf)
    trees = []
    if not len(goal_cols):
        return out, trees
    s_nodes = np.asarray(start_rows, dtype=np.int64)
    N = T.shape[0]
    block = max(1, DIJKSTRA_BLOCK_BYTES // (12 * max(N, 1)))
    for lo in range(0, len(goal_cols), block):
        cols = np.asarray(goal_cols[lo:lo + block], dtype=np.int64)
        dist, pred = dijkstra(T, directed=True, indices=nS + cols, return_predecessors=True, limit=limit)
        if len(s_nodes):
            out[:, lo:lo + len(cols)] = dist[:, s_nodes].T
        for k, c in enumerate(cols):
            trees.append(tree_arrays(pred[k], s_nodes, nS + c))
        del dist, pred
    return out, trees


def columns(graph, start_rows, goal_cols, limit=np.inf):
    """Lengths (len(start_rows) × len(goal_cols); inf where not reached within ``limit``) and one
    :class:`PathTree` per goal column, from Dijkstra run backwards (the graph's transposed matrix) from each goal."""
    out, arrays = column_batch(graph.T, graph.nS, start_rows, goal_cols, limit)
    return out, [PathTree(graph, graph.nS + int(c), *a) for c, a in zip(goal_cols, arrays)]


# ----- the columns on an engine (amapf_verify.engines: the planner is handed one, never imports it) -----------
#: the task that computes batches of columns on a worker, named by text (the engine imports it there)
COLUMNS_TASK = "planner.columns:columns_task"


def graph_arrays(graph) -> dict:
    """What a worker needs of a graph version: its transposed CSR matrix (shipped once per version)."""
    T = graph.T
    return {"data": T.data.astype(np.float64, copy=False), "indices": T.indices, "indptr": T.indptr,
            "shape": np.asarray(T.shape, dtype=np.int64), "nS": np.asarray([graph.nS], dtype=np.int64)}


def columns_task(payload, arrays) -> list:
    """Engine task: the columns of ``payload["batches"]`` ([{"cols", "limit"}], limit a float or "inf") from the
    starts ``payload["starts"]`` in the shipped graph.  Each column comes back as its reached starts (positions in
    ``starts``), their lengths (floats: JSON writes the shortest repr, which reads back the same double) and its
    :func:`tree_arrays`."""
    from scipy.sparse import csr_matrix

    shape = tuple(int(x) for x in arrays["shape"])
    T = csr_matrix((arrays["data"], arrays["indices"], arrays["indptr"]), shape=shape, copy=False)
    nS = int(arrays["nS"][0])
    starts = np.asarray(payload["starts"], dtype=np.int64)
    out = []
    for batch in payload["batches"]:
        limit = float(batch["limit"])
        lengths, trees = column_batch(T, nS, starts, batch["cols"], limit)
        cols = []
        for k, (nodes, parent) in enumerate(trees):
            reached = np.nonzero(np.isfinite(lengths[:, k]))[0]
            cols.append({"reached": reached.tolist(), "lengths": lengths[reached, k].tolist(),
                         "nodes": nodes.tolist(), "parent": parent.tolist()})
        out.append(cols)
    return out


def decode_columns(result, n_starts) -> "tuple[np.ndarray, list]":
    """One batch of :func:`columns_task`'s result back to :func:`column_batch`'s (lengths, tree arrays)."""
    out = np.full((n_starts, len(result)), np.inf)
    trees = []
    for k, col in enumerate(result):
        out[np.asarray(col["reached"], dtype=np.int64), k] = np.asarray(col["lengths"], dtype=np.float64)
        trees.append((np.asarray(col["nodes"], dtype=np.int32), np.asarray(col["parent"], dtype=np.int32)))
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
