"""The min-sum assignment of remaining starts to remaining goals, kept *with its LP duals* across the run.

Why hand-written: ``scipy.optimize.linear_sum_assignment`` returns no duals, and solving the assignment LP with
HiGHS (``scipy.optimize.linprog``) at every re-solve costs seconds at m = 1000 where one augmentation costs
milliseconds.  This is the shortest augmenting path method (Jonker–Volgenant; the same one scipy implements in
C++, ``rectangular_lsap.cpp``), with the inner loop over columns vectorised in numpy, made incremental:

* potentials ``u`` (rows = agents) and ``v`` (columns = goals) stay *dual feasible* — u_i + v_j ≤ c_ij for every
  active pair — and every matched pair is tight (u_i + v_σ(i) = c_iσ(i));
* costs may only be raised (:meth:`cost_changed`; the planner's entries are lower bounds that get replaced by the
  true length, which is never smaller): a raised column keeps feasibility after v_j is lowered to its column
  minimum, and a matched pair that lost tightness is unmatched;
* removing a row and a column (an agent reached its goal) keeps feasibility; rows left unmatched are augmented,
  one shortest path each, from the current potentials.

The duals are what the optimality certificate (:mod:`amapf_verify.certify.optimality`) checks — never trusted
here: the certifier checks them against rigorous enclosures of the lengths.
"""

from __future__ import annotations

import numpy as np


class Infeasible(Exception):
    """A row cannot be matched: every remaining column is at infinite cost."""

    def __init__(self, row):
        super().__init__(f"row {row} has no finite-cost column")
        self.row = row


class IncrementalAssignment:
    """Min-sum assignment on ``cost`` (an m × m array owned by the caller, read live) over active rows/columns.

    ``tol`` (absolute) is how far above tight a matched pair may be and still count as tight — float rounding of
    the potential updates, nothing more."""

    def __init__(self, cost: np.ndarray, rows, cols, tol: float):
        self.cost = cost
        m = cost.shape[0]
        self.tol = tol
        self.active_row = np.zeros(m, dtype=bool)
        self.active_col = np.zeros(cost.shape[1], dtype=bool)
        self.active_row[list(rows)] = True
        self.active_col[list(cols)] = True
        self.u = np.zeros(m)
        self.v = np.zeros(cost.shape[1])
        self.col4row = np.full(m, -1, dtype=np.int64)
        self.row4col = np.full(cost.shape[1], -1, dtype=np.int64)
        self.augmentations = 0
        cols_ = np.nonzero(self.active_col)[0]
        rows_ = np.nonzero(self.active_row)[0]
        if len(cols_) and len(rows_):
            # column reduction (JV's start): v_j = min_i c_ij keeps feasibility with u = 0 (every row and column
            # active, the usual start: the matrix itself, not an m × m copy)
            whole = len(rows_) == cost.shape[0] and len(cols_) == cost.shape[1]
            sub = cost if whole else cost[np.ix_(rows_, cols_)]
            vmin = sub.min(axis=0)
            self.v[cols_] = np.where(np.isfinite(vmin), vmin, 0.0)
            # and each column's minimum row takes it when still free (tight: u_i = 0, v_j = c_ij)
            for k, i in enumerate(rows_[sub.argmin(axis=0)]):
                if np.isfinite(vmin[k]) and self.col4row[i] < 0:
                    self.col4row[i] = cols_[k]
                    self.row4col[cols_[k]] = i

    # ----- changes from the planner --------------------------------------------------------------------------
    def remove(self, row: int, col: int) -> None:
        """Agent ``row`` took goal ``col``: both leave; their former partners (if any) become unmatched."""
        c = self.col4row[row]
        if c >= 0:
            self.row4col[c] = -1
        r = self.row4col[col]
        if r >= 0:
            self.col4row[r] = -1
        self.col4row[row] = -1
        self.row4col[col] = -1
        self.active_row[row] = False
        self.active_col[col] = False

    def cost_changed(self, cols) -> None:
        """Entries of these columns were raised (or recomputed): restore feasibility and tightness."""
        rows_ = np.nonzero(self.active_row)[0]
        if not len(rows_):
            return
        for j in cols:
            j = int(j)
            if not self.active_col[j]:
                continue
            red = self.cost[rows_, j] - self.u[rows_]
            low = red.min()
            if np.isfinite(low) and low < self.v[j]:
                self.v[j] = low  # float noise can lower a recomputed entry by an ulp: stay feasible
            i = self.row4col[j]
            if i >= 0 and not (self.cost[i, j] - self.u[i] - self.v[j] <= self.tol):
                self.row4col[j] = -1
                self.col4row[i] = -1

    def unmatch(self, row: int) -> None:
        c = self.col4row[row]
        if c >= 0:
            self.row4col[c] = -1
            self.col4row[row] = -1

    # ----- solving ---------------------------------------------------------------------------------------------
    def free_rows(self):
        return [int(i) for i in np.nonzero(self.active_row & (self.col4row < 0))[0]]

    def solve(self) -> dict:
        """Augment every unmatched active row; returns the matching {row: col}."""
        for i in self.free_rows():
            self._augment(i)
        rows_ = np.nonzero(self.active_row)[0]
        return {int(i): int(self.col4row[i]) for i in rows_}

    def _augment(self, i0: int) -> None:
        """One shortest augmenting path from the unmatched row i0 in the reduced costs c − u − v (Dijkstra over
        columns; scipy's ``augmenting_path`` with its inner loop as numpy), then the potential update that keeps
        feasibility and makes the new matching tight."""
        cost, u, v = self.cost, self.u, self.v
        cols = np.nonzero(self.active_col)[0]
        n = len(cols)
        dist = np.full(n, np.inf)
        path = np.full(n, -1, dtype=np.int64)
        scanned_col = np.zeros(n, dtype=bool)
        scanned_rows = []
        free_col = self.row4col[cols] < 0
        vc = v[cols]
        i = i0
        min_val = 0.0
        while True:
            scanned_rows.append(i)
            r = min_val + (cost[i, cols] - u[i] - vc)
            better = ~scanned_col & (r < dist)
            dist[better] = r[better]
            path[better] = i
            cand = np.where(scanned_col, np.inf, dist)
            k = int(np.argmin(cand))
            lowest = cand[k]
            if not np.isfinite(lowest):
                raise Infeasible(i0)
            ties = np.nonzero((cand == lowest) & free_col)[0]
            if len(ties):
                k = int(ties[0])  # prefer a free column among equals (as scipy does)
            min_val = lowest
            scanned_col[k] = True
            if free_col[k]:
                sink = k
                break
            i = int(self.row4col[cols[k]])
        # potentials: rows scanned gain, columns scanned lose, by how much shorter their path was than min_val
        u[i0] += min_val
        for r_ in scanned_rows[1:]:
            u[r_] += min_val - dist[np.searchsorted(cols, self.col4row[r_])]
        sc = np.nonzero(scanned_col)[0]
        v[cols[sc]] -= min_val - dist[sc]
        # flip the path
        k = sink
        while True:
            r_ = int(path[k])
            j = int(cols[k])
            self.row4col[j] = r_
            prev = int(self.col4row[r_])
            self.col4row[r_] = j
            if r_ == i0:
                break
            k = int(np.searchsorted(cols, prev))
        self.augmentations += 1

    # ----- the certificate's numbers ---------------------------------------------------------------------------
    def duals(self):
        rows_ = np.nonzero(self.active_row)[0]
        cols_ = np.nonzero(self.active_col)[0]
        return rows_, self.u[rows_].copy(), cols_, self.v[cols_].copy()
