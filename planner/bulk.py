"""Bulk float tests of candidate edges against the obstacles and the filled goals: a uniform grid of *blockers*.

A blocker is a segment (an obstacle edge) or a point (a filled goal) with a bound b: a candidate piece closer than b
to it is out of F.  The grid registers each blocker in every cell its bounding box, widened by b, meets — or, for a
long slanted edge whose box would cover many cells, only in the cells along a grid walk of it
(:meth:`BlockerGrid._registrations`); a candidate
segment is cut into pieces no longer than a cell, each piece meets at most the 2 × 2 block of cells at its lower-left
cell (whose blockers are listed once per block), and the distances of the (piece, blocker) pairs found there are
computed with numpy — millions of pairs per second, where shapely's STRtree
``dwithin`` pays one GEOS distance per envelope hit of a long segment (measured 3–5× slower on the warehouse
benchmark).  The pieces of a segment are tested in order from its start and a segment is dropped as soon as one of
its pieces is blocked, so a blocked edge costs a few pieces, not its whole length; pieces that can only meet empty
blocks (a Chebyshev distance transform of the blocks tells how many in a row) are skipped untested.
Hand-written because no library offers vectorised segment–segment distances with an early exit per segment.

Exactness: the grid only prunes.  A pair is called blocked when its computed distance is below b − slack, where the
slack (≥ 1e-9 × the instance's scale) exceeds the rounding error of these few double operations on coordinates of
that scale (≈ 1e-15 × scale) by orders of magnitude; the distance used is an upper bound of the true one (the least
endpoint-to-segment distance, 0 only for a crossing whose four orientations clear their own error bound), so
"blocked" is always true of the exact geometry.  What the grid admits is decided by the exact test
(:meth:`planner.freespace.FreeSpace.piece_in_free_space`).
"""

from __future__ import annotations

import math

import numpy as np

#: most (piece, blocker) pairs measured in one numpy batch (memory ~ 200 bytes each)
PAIR_BATCH = 1 << 21
#: pieces of each live segment tested in the first round of the march (doubling each round, up to MAX_ROUND)
FIRST_ROUND = 1
MAX_ROUND = 64
#: cell side in units of the mean spacing of the blockers (sqrt(area / count))
CELL_FACTOR = 0.5
#: relative error bound (× scale²) of a float orientation on coordinates of size ≤ scale
ORIENT_ERROR = 1e-12


def point_segment_distance(P, A, B):
    """Float distance from points P to segments [A, B] (row-wise; A = B allowed)."""
    d = B - A
    L = np.einsum("ij,ij->i", d, d)
    w = P - A
    t = np.clip(np.divide(np.einsum("ij,ij->i", w, d), L, out=np.zeros_like(L), where=L > 0), 0.0, 1.0)
    return np.hypot(*(w - t[:, None] * d).T)


def segment_distance_upper(P0, P1, Q0, Q1, scale):
    """Row-wise float distance between segments [P0, P1] and [Q0, Q1], never below the true distance beyond
    rounding: 0 only for a robust proper crossing (all four orientations larger than their error bound), else the
    least endpoint-to-segment distance (which bounds the distance from above)."""
    dist = np.minimum(np.minimum(point_segment_distance(P0, Q0, Q1), point_segment_distance(P1, Q0, Q1)),
                      np.minimum(point_segment_distance(Q0, P0, P1), point_segment_distance(Q1, P0, P1)))
    dp, dq = P1 - P0, Q1 - Q0

    def orient(o, d, x):
        return d[:, 0] * (x[:, 1] - o[:, 1]) - d[:, 1] * (x[:, 0] - o[:, 0])

    eps = ORIENT_ERROR * scale * scale
    o1, o2 = orient(P0, dp, Q0), orient(P0, dp, Q1)
    o3, o4 = orient(Q0, dq, P0), orient(Q0, dq, P1)
    crossing = ((np.abs(o1) > eps) & (np.abs(o2) > eps) & (np.abs(o3) > eps) & (np.abs(o4) > eps)
                & ((o1 > 0) != (o2 > 0)) & ((o3 > 0) != (o4 > 0)))
    dist[crossing] = 0.0
    return dist


class BlockerGrid:
    """Blockers (segments [A_k, B_k], points when A_k = B_k) with bounds b_k and owner ids, on a uniform grid."""

    def __init__(self, A, B, bound, owner=None, *, scale, cell=None):
        A = np.asarray(A, dtype=float).reshape(-1, 2)
        B = np.asarray(B, dtype=float).reshape(-1, 2)
        self.A, self.B = A, B
        self.n = len(A)
        self.bound = np.broadcast_to(np.asarray(bound, dtype=float), (self.n,)).copy()
        self.owner = (np.full(self.n, -1, dtype=np.int64) if owner is None
                      else np.asarray(owner, dtype=np.int64).reshape(self.n))
        self.scale = float(scale)
        if self.n == 0:
            return
        lo = np.minimum(A, B) - self.bound[:, None]
        hi = np.maximum(A, B) + self.bound[:, None]
        self.box = (lo[:, 0].copy(), lo[:, 1].copy(), hi[:, 0].copy(), hi[:, 1].copy())
        self.origin = lo.min(axis=0)
        extent = hi.max(axis=0) - self.origin
        if cell is None:
            # about one blocker per cell, never finer than the widest bound (so a blocker meets few cells)
            cell = max(2 * float(self.bound.max()),
                       CELL_FACTOR * float(np.sqrt(max(extent[0] * extent[1], 1e-300) / self.n)), 1e-9 * self.scale)
        self.cell = float(cell)
        self.shape = (np.floor(extent / self.cell).astype(np.int64) + 1)
        item, cid = self._registrations(A, B, lo, hi)
        order = np.argsort(cid, kind="stable")
        self.cell_items = item[order]
        self.cell_start = np.searchsorted(cid[order], np.arange(self.shape[0] * self.shape[1] + 1))
        # the blockers of each 2 × 2 block of cells (by its lower-left cell), without repeats: a piece (≤ one cell
        # long) meets only cells of the block at its box's lower-left cell, so one lookup finds all its blockers
        # (and a few of cells it misses, which the box and distance tests measure like the others)
        nx, ny = int(self.shape[0]), int(self.shape[1])
        cx, cy = cid % nx, cid // nx
        keys = [item]
        bids = [cid]
        for dx, dy in ((1, 0), (0, 1), (1, 1)):
            ok = (cx >= dx) & (cy >= dy)
            keys.append(item[ok])
            bids.append((cy[ok] - dy) * nx + (cx[ok] - dx))
        key = np.unique(np.concatenate(bids) * self.n + np.concatenate(keys))
        self.block_items = key % self.n
        self.block_start = np.searchsorted(key // self.n, np.arange(nx * ny + 1))
        # [ix, iy]: the Chebyshev distance (in cells) from the cell to the nearest block with blockers (blocks
        # named by their lower-left cell; ≥ 1 where the cell's own block is empty), for skipping void pieces
        from scipy.ndimage import distance_transform_cdt

        empty = (self.block_start[1:] == self.block_start[:-1]).reshape(ny, nx).T
        self.block_clear = (distance_transform_cdt(empty, metric="chessboard") if empty.any() and not empty.all()
                            else np.full((nx, ny), 0 if not empty.any() else nx + ny, dtype=np.int64))
        self.n_pieces_skippable = bool(empty.any())

    def _registrations(self, A, B, lo, hi):
        """(blocker, cell id) pairs: every cell a point within the blocker's bound of it can lie in.

        A blocker whose widened bounding box covers few cells is registered in all of them.  A long slanted one
        (whose box would fill the grid) is registered along a grid walk instead: it is cut into pieces no longer
        than a cell, and each piece is registered in the cells its bounding box meets and a ring of k =
        ⌊b / cell⌋ + 1 cells round them (k = 1 with the default cell ≥ 2b).  Conservative: a point within b of
        the blocker is within b of a piece, so less than k cells (by k·cell − b ≥ cell / 2, far more than the
        rounding of the pieces' ends) outside that piece's box — in the ring."""
        c_lo, c_hi = self._cells(lo), self._cells(hi)
        span = c_hi - c_lo + 1
        counts = span[:, 0] * span[:, 1]
        n_pieces = np.maximum(1, np.ceil(np.hypot(*(B - A).T) / self.cell)).astype(np.int64)
        ring = int(math.floor(float(self.bound.max()) / self.cell)) + 1
        width = 2 + 2 * ring  # a piece's box meets ≤ 2 × 2 cells; with the ring ≤ width × width
        # the walk registers a band about `width` cells wide along a staircase of span_x + span_y cells
        walk = counts > width * (span[:, 0] + span[:, 1])
        box = np.nonzero(~walk)[0]
        item = np.repeat(box, counts[box])
        local = np.arange(counts[box].sum()) - np.repeat(np.cumsum(counts[box]) - counts[box], counts[box])
        ix = c_lo[item, 0] + local % span[item, 0]
        iy = c_lo[item, 1] + local // span[item, 0]
        items, cids = [item], [iy * self.shape[0] + ix]
        self.walked = int(walk.sum())
        if self.walked:
            w = np.nonzero(walk)[0]
            seg = np.repeat(w, n_pieces[w])
            j = np.arange(n_pieces[w].sum()) - np.repeat(np.cumsum(n_pieces[w]) - n_pieces[w], n_pieces[w])
            D = B[seg] - A[seg]
            P0 = A[seg] + (j / n_pieces[seg])[:, None] * D
            P1 = A[seg] + ((j + 1) / n_pieces[seg])[:, None] * D
            p_lo = self._cells(np.minimum(P0, P1)) - ring
            p_hi = self._cells(np.maximum(P0, P1)) + ring
            for dx in range(width):
                for dy in range(width):
                    ix, iy = p_lo[:, 0] + dx, p_lo[:, 1] + dy
                    ok = (ix <= p_hi[:, 0]) & (iy <= p_hi[:, 1]) & (ix >= 0) & (iy >= 0)
                    ok &= (ix < self.shape[0]) & (iy < self.shape[1])
                    items.append(seg[ok])
                    cids.append(iy[ok] * self.shape[0] + ix[ok])
        item, cid = np.concatenate(items), np.concatenate(cids)
        if self.walked:  # the pieces' rings overlap: one registration per (blocker, cell)
            key = np.unique(cid * self.n + item)
            item, cid = key % self.n, key // self.n
        return item, cid

    def _cells(self, P):
        return np.clip(np.floor((P - self.origin) / self.cell).astype(np.int64), 0, self.shape - 1)

    def _pairs(self, lo):
        """(piece, blocker) candidate pairs: the blockers of the 2 × 2 block of cells at the lower-left cell ``lo``
        of each piece's box (a piece is at most one cell long, so its box meets no other cell)."""
        c = self._cells(lo)
        block = c[:, 1] * self.shape[0] + c[:, 0]
        a, b = self.block_start[block], self.block_start[block + 1]
        counts = b - a
        piece = np.repeat(np.arange(len(lo)), counts)
        pos = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts - a, counts)
        return piece, self.block_items[pos]

    def _blocked_pieces(self, P0, P1, slack, own):
        """Mask over pieces: some blocker (other than the piece's own) is provably closer than its bound."""
        out = np.zeros(len(P0), dtype=bool)
        if not len(P0):
            return out
        # batches small enough that the pair arrays stay within PAIR_BATCH (about 8 pairs per piece expected)
        step = max(1, PAIR_BATCH // 8)
        for lo in range(0, len(P0), step):
            sl = slice(lo, lo + step)
            p0, p1 = P0[sl], P1[sl]
            plo, phi = np.minimum(p0, p1), np.maximum(p0, p1)
            piece, item = self._pairs(plo)
            if not len(piece):
                continue
            if own is not None:
                keep = self.owner[item] != own[sl][piece]
                piece, item = piece[keep], item[keep]
            # boxes first: most pairs sharing a cell are farther apart than the bound along x or y
            sk = slack[sl][piece]
            bx0, by0, bx1, by1 = self.box
            near = np.nonzero((plo[piece, 0] < bx1[item] - sk) & (phi[piece, 0] > bx0[item] + sk)
                              & (plo[piece, 1] < by1[item] - sk) & (phi[piece, 1] > by0[item] + sk))[0]
            piece, item, sk = piece[near], item[near], sk[near]
            d = segment_distance_upper(p0[piece], p1[piece], self.A[item], self.B[item], self.scale)
            out[lo + piece[d < self.bound[item] - sk]] = True
        return out

    def blocked(self, A, B, slack, own=None) -> np.ndarray:
        """Mask over segments [A_i, B_i] (points when equal): some piece of it is provably closer than a blocker's
        bound minus ``slack[i]`` to that blocker; ``own[i]`` ≥ 0 exempts the blockers owned by it."""
        A = np.asarray(A, dtype=float).reshape(-1, 2)
        B = np.asarray(B, dtype=float).reshape(-1, 2)
        k = len(A)
        out = np.zeros(k, dtype=bool)
        if self.n == 0 or k == 0:
            return out
        slack = np.broadcast_to(np.asarray(slack, dtype=float), (k,))
        own = None if own is None else np.broadcast_to(np.asarray(own, dtype=np.int64), (k,))
        D = B - A
        n_pieces = np.maximum(1, np.ceil(np.hypot(*D.T) / self.cell)).astype(np.int64)
        live = np.arange(k)
        nxt = np.zeros(k, dtype=np.int64)  # each segment's next piece
        step = FIRST_ROUND
        while len(live):
            # skip the pieces that surely meet no blocker: from a piece start whose cell has every block within
            # Chebyshev distance q − 1 empty, the next q − 2 pieces (each ≤ one cell, ± a cell for rounding) only
            # use blocks within q − 1 — pieces without pairs, whose test is void
            if len(live) and self.n_pieces_skippable:
                jl = nxt[live]
                S = A[live] + (jl / n_pieces[live])[:, None] * D[live]
                c = self._cells(S)
                skip = np.maximum(self.block_clear[c[:, 0], c[:, 1]] - 2, 0)
                nxt[live] = jl + skip
                live = live[n_pieces[live] > nxt[live]]
                if not len(live):
                    break
            # the next few pieces of every live segment (more each round: the survivors are mostly admitted
            # edges, tested to their end)
            first = nxt[live]
            per = np.minimum(n_pieces[live] - first, step)
            seg = np.repeat(live, per)
            j = np.repeat(first, per) + np.arange(per.sum()) - np.repeat(np.cumsum(per) - per, per)
            ns, As, Ds = n_pieces[seg], A[seg], D[seg]
            P0 = As + (j / ns)[:, None] * Ds
            P1 = As + ((j + 1) / ns)[:, None] * Ds
            last = np.nonzero(j + 1 == ns)[0]
            P1[last] = B[seg[last]]
            hit = self._blocked_pieces(P0, P1, slack[seg], None if own is None else own[seg])
            out[seg[hit]] = True
            nxt[live] = first + per
            step = min(2 * step, MAX_ROUND)
            live = live[~out[live] & (n_pieces[live] > nxt[live])]
        return out


class DeepRaster:
    """Square cells of side h each of which lies wholly closer than a bound to the obstacles: a cell whose centre is
    in the obstacle region when h/√2 is below the bound (minus slack and the rounding of the float region).  A
    segment with a sample point in such a cell is out of F — decided by one array lookup per sample, so the many
    candidate edges that run into a building are dropped before any distance is computed.  The samples march from
    the segment's start and stop at the first deep one (an early exit per segment, as in
    :meth:`BlockerGrid.blocked`); each step is as long as the sample's cell allows — its distance to the nearest
    deep cell (scipy's Euclidean distance transform, in cells, less √2 for the cells' extent), at least one cell —
    so a long edge through open space costs a few samples (sphere tracing).  The raster only prunes: a sample that
    misses a deep cell proves nothing, and the step length only decides how many deep cells are seen."""

    def __init__(self, origin, cell, deep):
        from scipy.ndimage import distance_transform_edt

        self.origin = np.asarray(origin, dtype=float)
        self.cell = float(cell)
        self.deep = np.asarray(deep, dtype=bool)  # indexed [ix, iy]
        self.shape = np.array(self.deep.shape, dtype=np.int64)
        if self.deep.any():
            clear = distance_transform_edt(~self.deep) - math.sqrt(2)
            self.step = (np.maximum(clear, 1.0) * self.cell).ravel()
        else:
            self.step = None

    @classmethod
    def of_region(cls, shapes, lo, hi, bound, max_cells=1 << 22):
        """The raster of the union of shapely polygons over the box [lo, hi], for the bound (already reduced by
        the slack); None when it would need more than max_cells cells."""
        import shapely

        cell = bound * math.sqrt(2) * (1 - 1e-9)
        lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
        if not len(shapes) or cell <= 0:
            return None
        shape = np.ceil((hi - lo) / cell).astype(np.int64)
        if np.any(shape <= 0) or shape[0] * shape[1] > max_cells:
            return None
        xs = lo[0] + (np.arange(shape[0]) + 0.5) * cell
        ys = lo[1] + (np.arange(shape[1]) + 0.5) * cell
        X, Y = np.meshgrid(xs, ys, indexing="ij")
        region = shapely.union_all(shapes)
        shapely.prepare(region)
        deep = shapely.contains_xy(region, X.ravel(), Y.ravel()).reshape(X.shape)
        return cls(lo, cell, deep)

    def hits(self, A, B, where=False):
        """Mask over segments [A_i, B_i]: some sample point lies in a deep cell (with ``where``, also the arc
        length along the segment of that sample, NaN where none)."""
        A = np.asarray(A, dtype=float).reshape(-1, 2)
        B = np.asarray(B, dtype=float).reshape(-1, 2)
        k = len(A)
        out = np.zeros(k, dtype=bool)
        found = np.full(k, np.nan)
        if not k or self.step is None:
            return (out, found) if where else out
        ax, ay, dx, dy = A[:, 0], A[:, 1], B[:, 0] - A[:, 0], B[:, 1] - A[:, 1]
        L = np.hypot(dx, dy)
        inv = 1.0 / self.cell
        ox, oy = self.origin
        nx, ny = int(self.shape[0]), int(self.shape[1])
        flat = self.deep.ravel()
        live = np.arange(k)
        pos = np.zeros(k)  # arc length of each segment's next sample
        while len(live):
            t = np.divide(pos[live], L[live], out=np.zeros(len(live)), where=L[live] > 0)
            ix = np.floor((ax[live] + t * dx[live] - ox) * inv).astype(np.int64)
            iy = np.floor((ay[live] + t * dy[live] - oy) * inv).astype(np.int64)
            valid = (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny)
            c = np.where(valid, ix * ny + iy, 0)
            hit = flat[c] & valid
            out[live[hit]] = True
            found[live[hit]] = pos[live[hit]]
            at_end = pos[live] >= L[live]
            pos[live] = np.minimum(pos[live] + np.where(valid, self.step[c], self.cell), L[live])
            live = live[~hit & ~at_end]
        return (out, found) if where else out
