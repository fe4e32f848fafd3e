"""True geodesics in the free centre space F: a tangent (visibility) graph over circles and terminal points.

Shortest paths in F (section 3; F = centres ≥ r from obstacles and walls, ≥ 2r from filled goals) consist of
straight segments tangent to *wrap circles* and arcs along them: radius r round the obstacle vertices where the
obstacle region is locally convex (:func:`amapf_verify.geometry.wrap_vertices`), radius 2r round filled goals.
The graph's nodes are the starts, the goals and the tangent points
(point–circle tangents and circle–circle bitangents), each once per sense of travel round its circle a geodesic
can have there (a path arriving along a tangent must turn the way the tangent touches): a start's tangent point in
the sense of arrival, a goal's in the sense of departure, a bitangent's ends in both.  Edges: start→goal segments,
start→tangent point, tangent point→goal, bitangents (both ways, sense flipped on the way back) and arcs between
consecutive nodes of one sense on a circle (ccw nodes linked ccw, cw nodes cw).  Every candidate is first admitted
by the float accelerator (:meth:`FreeSpace.admit_segments`, in bulk, conservative: it only prunes what is clearly
outside F; a cheap cone test at wrap vertices comes first), lengths are floats for
``scipy.sparse.csgraph.dijkstra``; the path finally used is rebuilt with exact kernel coordinates
(:func:`amapf_verify.geometry.tangents_point_circle`, :func:`~amapf_verify.geometry.bitangents`) and each piece
is checked in F by :meth:`FreeSpace.piece_in_free_space` — in an exact kernel decision by decision through the
interval filter kernel and the construction's exact facts, exactly only where those cannot decide (with its
filter piece; :data:`FILTERED_F_TEST`), in the float kernel in floats.  An edge the accelerator
admitted but the F check rejects is banned and the search repeated (:class:`EdgeRejected`).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from amapf_verify import geometry as G

from amapf_verify.numbers import get_kernel
from amapf_verify.numbers.exact import MPQ as _MPQ
from amapf_verify.numbers.interval_filter import of_kernel_number

from . import libm
from .freespace import PieceFacts
from .paths import ARC_STEP, GPath, arc, segment
from .shadows import Shadows

_EXACT = get_kernel("exact")

#: float graph nodes whose bitangent radicand is this close to 0 (relative to scale²) are left out: the exact
#: kernel could find the tangent degenerate (touching circles), and a zero-length bitangent is never needed
DEGENERATE = 1e-12
#: candidate pairs generated per numpy batch (tangents, bitangents)
BATCH = 1 << 20
#: new discs per R-tree query of a rebuild's re-test (bounds its (disc, edge) pairs: memory, not verdicts)
NEAR_BLOCK = 256
#: memory budget (bytes) of one block of Dijkstra rows
DIJKSTRA_BLOCK_BYTES = 64 << 20
#: memory budget (bytes) of the shortest-path trees a graph keeps for rebuilding assigned paths
PRED_BUDGET_BYTES = 192 << 20
#: exact kernels: the assigned paths' F test decided through the interval filter and construction facts, exact only
#: where undecided (False: every decision in the planning kernel — the reference the tests compare with)
FILTERED_F_TEST = True


class EdgeRejected(Exception):
    """An accelerator-admitted edge failed the exact F check (``key`` identifies it across graph rebuilds)."""

    def __init__(self, key, reason):
        super().__init__(reason)
        self.key, self.reason = key, reason


def _perp(D):
    return np.stack([-D[..., 1], D[..., 0]], axis=-1)


class EdgeIndex:
    """An R-tree (shapely's STRtree) over the bounding boxes of a batch of straight edges with persistent ids.  It
    only finds candidates: a box query widened by the distance (and a slack) misses no edge within it."""

    def __init__(self, ids, A, B, id_hi):
        import shapely

        self.ids, self.id_hi = np.asarray(ids, np.int64), id_hi
        lo, hi = np.minimum(A, B), np.maximum(A, B)
        self.tree = shapely.STRtree(shapely.box(lo[:, 0], lo[:, 1], hi[:, 0], hi[:, 1]))

    def near(self, centres, dist):
        """(centre index, edge id) pairs whose box query hits (an edge may come with several centres)."""
        import shapely

        c = np.asarray(centres, float).reshape(-1, 2)
        hits = self.tree.query(shapely.box(c[:, 0] - dist, c[:, 1] - dist, c[:, 0] + dist, c[:, 1] + dist))
        return hits[0], self.ids[hits[1]]


class SegmentCandidates:
    """The admitted straight edges of the tangent graph, kept across the run and updated incrementally.

    F only shrinks (filled goals are added; terminals leave), so an edge admitted before stays admitted unless a
    newly filled disc rejects it: :meth:`update` re-tests against the new discs only the kept edges an R-tree
    over edges (:class:`EdgeIndex`, shapely's STRtree, one per batch of added edges) finds near them, drops the
    edges of departed terminals, and generates (and fully admits) only the edges touching the new circles.  The
    result is the same edge set a build from scratch would admit (tests/planner/test_incremental_graph.py).
    Edges are stored in *codes* that survive rebuilds: terminals as start i → i, goal g → m + g; circles by
    position (wrap vertices, then filled goals in the order they were filled); each edge has a persistent ``id``
    (increasing in the order edges are made), a tangent point the id ``2·id + end`` (:meth:`point_ids`).

    Before the accelerator, :class:`planner.shadows.Shadows` drops the candidates it proves out of F by a lookup
    per end (``shadows=False``: the unpruned path, which the tests compare against; the same edges either way).

    The verdicts of the elementary arcs between consecutive tangent points round a circle (:class:`TangentGraph`)
    are kept here too (:attr:`arc_keys`, :attr:`arc_ok`): an arc between the same two points keeps its verdict
    unless a new disc comes near its circle.
    """

    def __init__(self, fs, shadows=True):
        self.fs = fs
        self.m = fs.instance.m
        self.nV = len(fs.wrap_vertices_f)
        self.version = None  # number of filled goals accounted for
        self.tangent = {"t": np.zeros(0, np.int64), "c": np.zeros(0, np.int64), "which": np.zeros(0, np.int64),
                        "P": np.zeros((0, 2))}
        self.bitangent = {"c1": np.zeros(0, np.int64), "c2": np.zeros(0, np.int64),
                          "which": np.zeros(0, np.int64), "P1": np.zeros((0, 2)), "P2": np.zeros((0, 2))}
        self.direct = {"s": np.zeros(0, np.int64), "g": np.zeros(0, np.int64), "id": np.zeros(0, np.int64)}
        self.tangent["id"] = np.zeros(0, np.int64)
        self.bitangent["id"] = np.zeros(0, np.int64)
        self.terminals = None
        self.next_id = 0
        self.index = []  # EdgeIndex of each batch of added edges
        # elementary arc verdicts: sorted keys (point id a) · 2^32 + (point id b), verdict, circle position
        self.arc_keys = np.zeros(0, np.int64)
        self.arc_ok = np.zeros(0, bool)
        self.arc_circle = np.zeros(0, np.int64)
        #: how many kept edges the last update measured against the new discs (the rest the index ruled out)
        self.last_retested = 0
        #: the shadow profiles (planner.shadows) prune candidates before the accelerator; made at the first update
        self.use_shadows, self.shadows = shadows, None
        #: candidate edges the shadows dropped (they never reached the accelerator)
        self.shadowed = 0

    def _ids(self, n):
        ids = np.arange(self.next_id, self.next_id + n, dtype=np.int64)
        self.next_id += n
        return ids

    def point_ids(self):
        """Persistent ids of the tangent points in TangentGraph order (tangents, bitangent starts, bitangent
        ends)."""
        return np.concatenate([2 * self.tangent["id"], 2 * self.bitangent["id"], 2 * self.bitangent["id"] + 1])

    def _circles(self):
        fs = self.fs
        filled = np.asarray(fs.filled, dtype=np.int64)
        self.C = np.concatenate([fs.wrap_vertices_f, fs.goals_f[filled].reshape(-1, 2)]).reshape(-1, 2)
        self.R = np.concatenate([np.full(self.nV, fs.rf), np.full(len(filled), 2 * fs.rf)])
        self.own_goal = np.concatenate([np.full(self.nV, -1), filled]).astype(np.int64)

    def _far_from(self, A, B, centres, bound):
        """Float mask over (segment [A_k, B_k], centre k) pairs: the segment keeps > bound − slack from the centre."""
        d = B - A
        L = np.einsum("ij,ij->i", d, d)
        w = centres - A
        t = np.clip(np.divide(np.einsum("ij,ij->i", w, d), L, out=np.zeros_like(L), where=L > 0), 0, 1)
        return np.hypot(*(w - t[:, None] * d).T) > bound - self.fs.slack

    def update(self, starts, goals) -> None:
        fs, m = self.fs, self.m
        self._circles()
        if self.use_shadows:
            if self.shadows is None:
                self.shadows = Shadows(fs, self._term_points(np.arange(2 * m)))
            self.shadows.sync(self.C, self.R)
        codes = np.concatenate([np.asarray(starts, dtype=np.int64), m + np.asarray(goals, dtype=np.int64)])
        present = np.zeros(2 * m, dtype=bool)
        present[codes] = True
        nC = len(self.C)
        old_nC = 0 if self.version is None else self.nV + self.version
        if self.version is not None:
            new_goals = fs.filled[self.version:]
            centres = fs.goals_f[new_goals].reshape(-1, 2)
            bound = 2 * fs.rf
            self.last_retested = 0
            kinds = (("tangent", lambda e: (self._term_points(e["t"]), e["P"])),
                     ("bitangent", lambda e: (e["P1"], e["P2"])),
                     ("direct", lambda e: (self._term_points(e["s"]), self._term_points(m + e["g"]))))
            keeps, retested = {}, {}
            for name, _ in kinds:
                e = getattr(self, name)
                keep = np.ones(len(e["id"]), dtype=bool)
                if name == "tangent":
                    keep &= present[e["t"]]
                elif name == "direct":
                    keep &= present[e["s"]] & present[m + e["g"]]
                keeps[name], retested[name] = keep, np.zeros(len(e["id"]), dtype=bool)
            # the new discs in blocks: the (disc, edge) pairs of all of them at once outgrew 16 GiB at m = 10,000;
            # an edge is dropped by any disc, so the kept edges are the same whatever the blocks
            for lo in range(0, len(centres), NEAR_BLOCK):
                near_c, near_id = self._near_pairs(centres[lo:lo + NEAR_BLOCK], bound + 2 * fs.slack)
                near_c = near_c + lo
                for name, ends in kinds:
                    e, keep = getattr(self, name), keeps[name]
                    if len(near_id) and len(e["id"]):
                        # only the (kept edge, new disc) pairs the index found are measured (ids are sorted)
                        at = np.minimum(np.searchsorted(e["id"], near_id), len(e["id"]) - 1)
                        mine = np.nonzero(e["id"][at] == near_id)[0]
                        pos, cen = at[mine], near_c[mine]
                        live = keep[pos]
                        pos, cen = pos[live], cen[live]
                        if len(pos):
                            A, B = ends({k: v[pos] for k, v in e.items()})
                            keep[pos[~self._far_from(A, B, centres[cen], bound)]] = False
                            retested[name][pos] = True
            for name, _ in kinds:
                e = getattr(self, name)
                self.last_retested += int(retested[name].sum())
                setattr(self, name, {k: v[keeps[name]] for k, v in e.items()})
            # arc verdicts on circles a new disc comes near are re-tested by the next graph (dropped here)
            if len(centres) and len(self.arc_keys):
                # per circle first (circles × new centres), then per arc: no arcs × centres temporaries
                near_c = np.zeros(nC, dtype=bool)
                for lo in range(0, len(centres), 64):
                    c = centres[lo:lo + 64]
                    d = np.hypot(self.C[:, None, 0] - c[None, :, 0], self.C[:, None, 1] - c[None, :, 1])
                    near_c |= np.any(d <= (self.R + bound + fs.margin)[:, None], axis=1)
                stay = ~near_c[self.arc_circle]
                self.arc_keys, self.arc_ok, self.arc_circle = (
                    self.arc_keys[stay], self.arc_ok[stay], self.arc_circle[stay])
        else:
            s_codes = np.asarray(starts, dtype=np.int64)
            g_codes = np.asarray(goals, dtype=np.int64)
            if len(s_codes) and len(g_codes):
                # the m² start → goal pairs in blocks of rows (BATCH pairs): at m = 10,000 one block of all of them
                # held 13 GB of temporaries; each pair's verdict is its own, so the kept pairs (in row order) are
                # the same
                kept_s, kept_g = [], []
                rows = max(1, BATCH // len(g_codes))
                for lo in range(0, len(s_codes), rows):
                    si, gi = np.meshgrid(s_codes[lo:lo + rows], g_codes, indexing="ij")
                    si, gi = si.ravel(), gi.ravel()
                    A, B = self._term_points(si), self._term_points(m + gi)
                    ok = np.zeros(len(si), dtype=bool)
                    idx = self._unshadowed_direct(np.arange(len(si)), si, gi, A, B)
                    ok[idx[fs.admit_segments(A[idx], B[idx])]] = True
                    kept_s.append(si[ok])
                    kept_g.append(gi[ok])
                si, gi = np.concatenate(kept_s), np.concatenate(kept_g)
                self.direct = {"s": si, "g": gi, "id": self._ids(len(si))}
        new_c = np.arange(old_nC, nC)
        if len(new_c):
            self._add_tangents(codes, new_c)
            self._add_bitangents(new_c)
        self._index_new_edges()
        self.version = len(fs.filled)

    def _index_new_edges(self):
        """An R-tree over the edges made since the last one (their ids), for :meth:`_near_ids`."""
        lo = self.index[-1].id_hi if self.index else 0
        parts = []
        for e, ends in ((self.tangent, lambda x: (self._term_points(x["t"]), x["P"])),
                        (self.bitangent, lambda x: (x["P1"], x["P2"])),
                        (self.direct, lambda x: (self._term_points(x["s"]), self._term_points(self.m + x["g"])))):
            sel = e["id"] >= lo
            if sel.any():
                A, B = ends({k: v[sel] for k, v in e.items()})
                parts.append((e["id"][sel], A, B))
        if parts:
            self.index.append(EdgeIndex(np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts]),
                                        np.concatenate([p[2] for p in parts]), self.next_id))

    def _near_pairs(self, centres, dist):
        """(centre index, edge id) pairs: the kept edges whose bounding box comes within ``dist`` of a centre."""
        found = [ix.near(centres, dist) for ix in self.index] if len(centres) else []
        if not found:
            return np.zeros(0, np.int64), np.zeros(0, np.int64)
        return np.concatenate([f[0] for f in found]), np.concatenate([f[1] for f in found])

    def _term_points(self, codes):
        fs, m = self.fs, self.m
        inst = fs.instance
        if not hasattr(self, "_tp"):
            self._tp = np.array([[float(x), float(y)] for x, y in list(inst.starts) + list(inst.goals)]).reshape(-1, 2)
        return self._tp[codes]

    def _cone_clear(self, n, circles):
        """Float mask over points c + R·n (n unit normals) on the given circles (positions): False when the point
        is provably closer than r − slack to one of the two obstacle edges bounding the wrap vertex's cone — the
        cheap first test of a tangent point (a point of a vertex circle is in F only where the circle leaves the
        vertex's normal cone).  With the unit edge direction ê (edge length ≥ r), n·ê = t > 0 puts the projection
        of the point on the edge and its distance at r·sqrt(1 − t²), below r − slack once t > κ; goal circles and
        edges shorter than r are never pruned here."""
        fs = self.fs
        if not hasattr(self, "_cone"):
            E = fs.wrap_edges_f.reshape(-1, 2, 2)
            L = np.hypot(E[..., 0], E[..., 1])
            U = np.where((L >= fs.rf * (1 + 1e-9))[..., None], E / np.maximum(L, 1e-300)[..., None], 0.0)
            # r·sqrt(1 − κ²) < r − 2·slack (the second slack covers the rounding of n and of the products)
            kappa = math.sqrt(1 - (1 - 2 * fs.slack / fs.rf) ** 2) * (1 + 1e-6) if fs.rf > 2 * fs.slack else 2.0
            self._cone = (U, kappa)
        U, kappa = self._cone
        ok = np.ones(len(n), dtype=bool)
        wrap = np.nonzero(circles < self.nV)[0]
        if len(wrap):
            c = circles[wrap]
            nw = n[wrap]
            for k in (0, 1):
                t = nw[:, 0] * U[c, k, 0] + nw[:, 1] * U[c, k, 1]
                ok[wrap[t > kappa]] = False
        return ok

    # ----- shadows: candidates surely out of F, dropped before the accelerator (planner.shadows) ---------------
    def _drop(self, idx, out):
        self.shadowed += int(out.sum())
        return idx[~out]

    def _unshadowed_direct(self, idx, s_codes, g_codes, A, B):
        """idx less the start → goal segments A → B the shadows prove out of F (from either end)."""
        if self.shadows is None:
            return idx
        D = B - A
        L = np.hypot(D[:, 0], D[:, 1])
        return self._drop(idx, self.shadows.from_points(s_codes, D, L)
                          | self.shadows.from_points(self.m + g_codes, -D, L))

    def _add_tangents(self, codes, circles):
        fs = self.fs
        T = self._term_points(codes)
        C, R = self.C[circles], self.R[circles]
        parts = {k: [v] for k, v in self.tangent.items()}
        step = max(1, BATCH // max(1, len(circles)))
        sh = self.shadows
        for lo in range(0, len(T), step):
            D = T[lo:lo + step, None, :] - C[None, :, :]
            d2 = np.einsum("ijk,ijk->ij", D, D)
            valid = d2 > (R[None, :] ** 2) * (1 + 1e-12)
            # which = 0: the tangent point P = base + off, normal at arg(T − C) + γ (γ = arccos(R / d)), reached from
            # T along arg(C − T) − arcsin(R / d) and left towards T turning cw; which = 1 mirrored (ccw).  The
            # shadows are looked up on the (terminal, circle) table, before any tangent point is made
            if sh is not None:
                d = np.sqrt(d2)
                th = np.arctan2(D[..., 1], D[..., 0])
                gam = np.arccos(np.minimum(R[None, :] / d, 1.0))
                L = np.sqrt(np.maximum(d2 - R[None, :] ** 2, 0.0))
                safe = valid & (d > R[None, :] * (1 + 1e-6))  # γ well conditioned (else nothing is pruned)
                tc = codes[lo:lo + step, None]
                live = []
                for which, sgn, sense in ((0, 1.0, 1), (1, -1.0, 0)):
                    # the terminal's end first (one profile row per row of the table: cache-friendly)
                    out = safe & (L > sh.point_bound(tc, th + (math.pi - sgn * 0.5 * math.pi) + sgn * gam))
                    r_, c_ = np.nonzero(safe & ~out)
                    hit = L[r_, c_] > sh.circle_bound(circles[c_], sense, th[r_, c_] + sgn * gam[r_, c_])
                    out[r_[hit], c_[hit]] = True
                    self.shadowed += int(out.sum())
                    live.append(~out)
                ti, ci = np.nonzero(valid & (live[0] | live[1]))
                live = [w[ti, ci] for w in live]
            else:
                ti, ci = np.nonzero(valid)
                live = [np.ones(len(ti), bool)] * 2
            if not len(ti):
                continue
            Dv, d2v, Rv = D[ti, ci], d2[ti, ci], R[ci]
            ti = ti + lo
            base = C[ci] + (Rv ** 2 / d2v)[:, None] * Dv
            off = (Rv * np.sqrt(d2v - Rv ** 2) / d2v)[:, None] * _perp(Dv)
            for which, P in ((0, base + off), (1, base - off)):
                cc = circles[ci]
                nrm = (P - C[ci]) / Rv[:, None]
                idx = np.nonzero(live[which] & self._cone_clear(nrm, cc))[0]
                idx = idx[fs.admit_points(P[idx], own_goal=self.own_goal[cc[idx]])]
                idx = idx[fs.admit_segments(T[ti[idx]], P[idx])]
                parts["t"].append(codes[ti[idx]])
                parts["c"].append(cc[idx])
                parts["which"].append(np.full(len(idx), which, np.int64))
                parts["P"].append(P[idx])
                parts["id"].append(self._ids(len(idx)))
        self.tangent = {k: np.concatenate(v) for k, v in parts.items()}

    def _add_bitangents(self, new_c):
        """Bitangents of each new circle with every circle before it (old and new), in batches of pairs."""
        fs = self.fs
        scale_sq = fs.scale * fs.scale
        C, R = self.C, self.R
        parts = {k: [v] for k, v in self.bitangent.items()}
        new_c = np.asarray(new_c, dtype=np.int64)
        sh = self.shadows
        # pairs (i, j), i < j, j new: consecutive runs of j with their count of partners j
        per_j = np.maximum(1, BATCH // max(1, int(new_c.max()) if len(new_c) else 1))
        for lo in range(0, len(new_c), per_j):
            js = new_c[lo:lo + per_j]
            jj = np.repeat(js, js)
            ii = np.arange(len(jj)) - np.repeat(np.cumsum(js) - js, js)
            if not len(ii):
                continue
            D = C[jj] - C[ii]
            d2 = np.einsum("ij,ij->i", D, D)
            if sh is not None:
                dist, th = np.sqrt(d2), np.arctan2(D[:, 1], D[:, 0])
            for kind_idx, s2 in ((0, 1.0), (1, -1.0)):
                k = R[ii] - R[jj] if kind_idx == 0 else R[ii] + R[jj]
                rest = d2 - k * k
                sel = np.nonzero(rest > DEGENERATE * scale_sq)[0]
                # sign 0: the normal n = along + off at arg(D) + β (β = arccos(k / d)), leaving circle i cw and
                # circle j (normal s2·n) ccw for an outer bitangent, cw for an inner one; sign 1 mirrored
                if sh is not None:
                    beta = np.arccos(np.clip(k[sel] / dist[sel], -1.0, 1.0))
                    L = np.sqrt(rest[sel])
                    live = []
                    for sgn_idx, sgn in ((0, 1.0), (1, -1.0)):
                        phi = th[sel] + sgn * beta
                        sense_j = sgn_idx if kind_idx == 0 else 1 - sgn_idx
                        # circle j's end first (j is constant along a run of pairs: cache-friendly), then i's
                        ok = L <= sh.circle_bound(jj[sel], sense_j, phi + kind_idx * math.pi)
                        at = np.nonzero(ok)[0]
                        ok[at[L[at] > sh.circle_bound(ii[sel][at], 1 - sgn_idx, phi[at])]] = False
                        self.shadowed += int((~ok).sum())
                        live.append(ok)
                    keep = live[0] | live[1]
                    sel, live = sel[keep], [w[keep] for w in live]
                else:
                    live = [np.ones(len(sel), bool)] * 2
                i_, j_, Ds, d2s, ks, rs = ii[sel], jj[sel], D[sel], d2[sel], k[sel], rest[sel]
                along = (ks / d2s)[:, None] * Ds
                off = (np.sqrt(rs) / d2s)[:, None] * _perp(Ds)
                for sgn_idx, n in enumerate((along + off, along - off)):
                    which = 2 * kind_idx + sgn_idx  # position in geometry.bitangents' list
                    t1 = C[i_] + R[i_][:, None] * n
                    t2 = C[j_] + (s2 * R[j_])[:, None] * n
                    idx = np.nonzero(live[sgn_idx] & self._cone_clear(n, i_) & self._cone_clear(s2 * n, j_))[0]
                    idx = idx[fs.admit_points(t1[idx], own_goal=self.own_goal[i_[idx]])]
                    idx = idx[fs.admit_points(t2[idx], own_goal=self.own_goal[j_[idx]])]
                    idx = idx[fs.admit_segments(t1[idx], t2[idx])]
                    parts["c1"].append(i_[idx])
                    parts["c2"].append(j_[idx])
                    parts["which"].append(np.full(len(idx), which, np.int64))
                    parts["P1"].append(t1[idx])
                    parts["P2"].append(t2[idx])
                    parts["id"].append(self._ids(len(idx)))
        self.bitangent = {k: np.concatenate(v) for k, v in parts.items()}


class TangentGraph:
    """The tangent graph of F between the given starts and goals (instance indices) — one domain version."""

    def __init__(self, fs, starts, goals, banned=frozenset(), candidates=None, point_cache=None):
        K = self.K = fs.K
        self.fs = fs
        inst = fs.instance
        self.starts, self.goals = list(starts), list(goals)
        nS, nG = len(self.starts), len(self.goals)
        m = inst.m
        term = np.array([[float(x), float(y)] for x, y in
                         [inst.starts[i] for i in self.starts] + [inst.goals[g] for g in self.goals]]).reshape(-1, 2)
        self.term = term
        nT = nS + nG
        nV = len(fs.wrap_vertices_f)
        self.nV = nV
        cand = candidates if candidates is not None else SegmentCandidates(fs)
        cand.update(self.starts, self.goals)
        self.C, self.R, self.own_goal = cand.C, cand.R, cand.own_goal
        # terminal code (start i → i, goal g → m + g) → position in this graph
        tpos = np.full(2 * m, -1, dtype=np.int64)
        tpos[np.asarray(self.starts, dtype=int)] = np.arange(nS)
        tpos[m + np.asarray(self.goals, dtype=int)] = nS + np.arange(nG)

        # ----- tangent points: one per tangent edge (kind 0), two per bitangent (kind 1) -------------------
        tt, bt, dd = cand.tangent, cand.bitangent, cand.direct
        nTT, nBT = len(tt["c"]), len(bt["c1"])
        t_idx = tpos[tt["t"]]
        self.P = np.concatenate([tt["P"], bt["P1"], bt["P2"]]).reshape(-1, 2)
        self.Pc = np.concatenate([tt["c"], bt["c1"], bt["c2"]]).astype(np.int64)
        zeros_t, zeros_b = np.zeros(nTT, dtype=np.int64), np.zeros(nBT, dtype=np.int64)
        self.Prec = np.concatenate([
            np.stack([zeros_t, t_idx, tt["c"], tt["which"], zeros_t], 1),
            np.stack([zeros_b + 1, bt["c1"], bt["c2"], bt["which"], zeros_b], 1),
            np.stack([zeros_b + 1, bt["c1"], bt["c2"], bt["which"], zeros_b + 1], 1)]).reshape(-1, 5).astype(np.int64)
        nP = len(self.P)
        self.nT, self.nS, self.nP = nT, nS, nP
        # ----- nodes: a tangent point once per sense of travel a geodesic can have there ---------------------
        # (0 ccw, 1 cw): a start's tangent point only in the sense of arrival, a goal's only in the sense of
        # departure, a bitangent's end in both (one sense leaves along it, the other arrives); the other sense of a
        # terminal's point would only pass along the circle, and the arc chains skip it
        sense_a = np.zeros(nP, dtype=np.int64)  # the sense of a terminal tangent point
        if nTT:
            p_idx = np.arange(nTT)
            A, B = term[t_idx], self.P[p_idx]
            rad = B - self.C[self.Pc[p_idx]]
            is_start = t_idx < nS
            # start → tangent point: arrive turning ccw iff (T − c) × (T − s) > 0; tangent point → goal: leave
            # turning ccw iff (T − c) × (g − T) > 0
            cr = rad[:, 0] * (B - A)[:, 1] - rad[:, 1] * (B - A)[:, 0]
            sense_a[:nTT] = np.where(is_start, cr <= 0, -cr <= 0)
        has = np.zeros((nP, 2), dtype=bool)
        has[np.arange(nTT), sense_a[:nTT]] = True
        has[nTT:] = True
        node_of = np.full((nP, 2), -1, dtype=np.int64)
        node_of[has] = nT + np.arange(int(has.sum()))
        pp, ss = np.nonzero(has)
        self.node_p = np.concatenate([np.full(nT, -1, dtype=np.int64), pp])
        self.node_s = np.concatenate([np.full(nT, -1, dtype=np.int64), ss])
        self.node_of = node_of
        self.N = nT + len(pp)

        us, vs, ws, kinds = [], [], [], []  # kinds: 0 segment, 1 arc

        def add(u, v, w, kind):
            us.append(np.asarray(u, dtype=np.int64))
            vs.append(np.asarray(v, dtype=np.int64))
            ws.append(np.asarray(w, dtype=float))
            kinds.append(np.full(len(u), kind, dtype=np.int8))

        # ----- segments ------------------------------------------------------------------------------------
        if len(dd["s"]):
            si, gi = tpos[dd["s"]], tpos[m + dd["g"]]
            add(si, gi, np.hypot(*(term[gi] - term[si]).T), 0)
        if nTT:
            length = np.hypot(*(B - A).T)
            node = node_of[p_idx, sense_a[:nTT]]
            add(t_idx[is_start], node[is_start], length[is_start], 0)
            add(node[~is_start], t_idx[~is_start], length[~is_start], 0)
        if nBT:
            p1, p2 = nTT + np.arange(nBT), nTT + nBT + np.arange(nBT)
            A, B = self.P[p1], self.P[p2]
            d = B - A
            r1 = A - self.C[self.Pc[p1]]
            r2 = B - self.C[self.Pc[p2]]
            o1 = ((r1[:, 0] * d[:, 1] - r1[:, 1] * d[:, 0]) <= 0).astype(np.int64)  # sense leaving t1 (0 ccw)
            o2 = ((r2[:, 0] * d[:, 1] - r2[:, 1] * d[:, 0]) <= 0).astype(np.int64)  # sense arriving at t2
            length = np.hypot(*d.T)
            add(node_of[p1, o1], node_of[p2, o2], length, 0)
            add(node_of[p2, 1 - o2], node_of[p1, 1 - o1], length, 0)  # the way back, senses flipped
        # ----- arcs between consecutive nodes of a sense on a circle -----------------------------------------
        self.arcs_tested = 0  # elementary arcs measured (not known from an earlier graph)
        if nP:
            ang = libm.arctan2(*(self.P - self.C[self.Pc]).T[::-1])
            # coincident points (two tangents touching a circle at one point) in the order of their recipes, so
            # that an updated graph and one built from scratch link them alike
            rec = self.Prec
            order = np.lexsort((rec[:, 4], rec[:, 3], rec[:, 2], rec[:, 1], rec[:, 0], ang, self.Pc))
            c_sorted = self.Pc[order]
            first = np.r_[True, c_sorted[1:] != c_sorted[:-1]]
            last = np.r_[c_sorted[1:] != c_sorted[:-1], True]
            group_start = np.maximum.accumulate(np.where(first, np.arange(nP), 0))
            group_end = np.minimum.accumulate(np.where(last, np.arange(nP), nP)[::-1])[::-1] + 1
            nxt_pos = np.where(last, group_start, np.arange(nP) + 1)
            # elementary arcs: from each point to the next round its circle (ccw), tested once as chords
            elem_ok = np.zeros(nP, dtype=bool)
            multi = ~(first & last)  # circles holding at least two points
            pos = np.nonzero(multi)[0]
            pid = cand.point_ids()
            keys = pid[order[pos]] * (1 << 32) + pid[order[nxt_pos[pos]]]
            # an elementary arc between the same two points as in an earlier graph keeps its verdict (the
            # candidates dropped the verdicts of circles a new disc came near)
            at = np.minimum(np.searchsorted(cand.arc_keys, keys), max(len(cand.arc_keys) - 1, 0))
            cached = (cand.arc_keys[at] == keys) if len(cand.arc_keys) else np.zeros(len(keys), bool)
            elem_ok[pos[cached]] = cand.arc_ok[at[cached]]
            self.arcs_tested = int((~cached).sum())
            todo = pos[~cached]
            if len(todo):
                pa, pb = order[todo], order[nxt_pos[todo]]
                sw = np.mod(ang[pb] - ang[pa], 2 * math.pi)
                c = self.Pc[pa]
                steps = np.maximum(1, np.ceil(sw / ARC_STEP)).astype(np.int64)
                which = np.repeat(np.arange(len(pa)), steps)
                local = np.arange(steps.sum()) - np.repeat(np.cumsum(steps) - steps, steps)
                th0 = ang[pa][which] + sw[which] * local / steps[which]
                th1 = ang[pa][which] + sw[which] * (local + 1) / steps[which]
                rad = self.R[c][which][:, None]
                cen = self.C[c][which]
                Q0 = cen + rad * np.stack([np.cos(th0), np.sin(th0)], axis=1)
                Q1 = cen + rad * np.stack([np.cos(th1), np.sin(th1)], axis=1)
                sag = (self.R[c] * (1 - np.cos(sw / steps / 2)))[which]
                chord_ok = fs.admit_segments(Q0, Q1, extra_slack=sag, own_goal=self.own_goal[c][which])
                ok = np.ones(len(pa), dtype=bool)
                np.logical_and.at(ok, which, chord_ok)
                elem_ok[todo] = ok
            srt = np.argsort(keys)
            cand.arc_keys, cand.arc_ok, cand.arc_circle = keys[srt], elem_ok[pos][srt], self.Pc[order[pos]][srt]
            blocked_before = np.r_[0, np.cumsum(~elem_ok)]  # blocked elementary arcs at sorted positions < k

            def clear(i, j):  # every elementary arc from sorted position i ccw to position j is admitted
                direct = blocked_before[j] - blocked_before[i]
                wrapped = (blocked_before[group_end[i]] - blocked_before[i]
                           + blocked_before[j] - blocked_before[group_start[i]])
                return np.where(j > i, direct, wrapped) == 0

            for sense in (0, 1):
                # the nodes of this sense in ccw order round each circle, linked cyclically
                sel = np.nonzero(has[order, sense])[0]
                if not len(sel):
                    continue
                cs = c_sorted[sel]
                f = np.r_[True, cs[1:] != cs[:-1]]
                la = np.r_[cs[1:] != cs[:-1], True]
                gs = np.maximum.accumulate(np.where(f, np.arange(len(sel)), 0))
                nx = np.where(la, gs, np.arange(len(sel)) + 1)
                mm = ~(f & la)
                i, j = sel[mm], sel[nx[mm]]
                okc = clear(i, j)
                i, j = i[okc], j[okc]
                pa, pb = order[i], order[j]
                c = self.Pc[pa]
                length = np.maximum(self.R[c] * np.mod(ang[pb] - ang[pa], 2 * math.pi), 1e-300)
                if sense == 0:
                    add(node_of[pa, 0], node_of[pb, 0], length, 1)  # ccw: pa → pb
                else:
                    add(node_of[pb, 1], node_of[pa, 1], length, 1)  # cw: the other way
        if us:
            u, v, w = np.concatenate(us), np.concatenate(vs), np.concatenate(ws)
            kind = np.concatenate(kinds)
        else:
            u = v = np.zeros(0, dtype=int)
            w = np.zeros(0)
            kind = np.zeros(0, dtype=np.int8)
        w = np.maximum(w, 1e-300)
        if banned:  # the few banned edges by their ends' node indices (one key per node, not per edge)
            at = self.nodes_of({k for edge in banned for k in edge})
            bad = np.array([x * self.N + y for a, b in banned for x in at.get(a, ()) for y in at.get(b, ())],
                           dtype=np.int64)
            keep = ~np.isin(u.astype(np.int64) * self.N + v, bad)
            u, v, w, kind = u[keep], v[keep], w[keep], kind[keep]
        self.edges = (u, v, w, kind)
        self.n_edges = len(u)
        # Dijkstra runs from the goals backwards: the transposed graph
        self.T = csr_matrix((w, (v, u)), shape=(self.N, self.N))
        self._points = {} if point_cache is None else point_cache  # point key -> exact point
        self._pred, self._pred_bytes = {}, 0  # goal position -> shortest-path tree (predecessors towards it)

    # ----- identities that survive rebuilds ------------------------------------------------------------------
    def circle_key(self, c):
        return ("v", int(c)) if c < self.nV else ("g", int(self.own_goal[c]))

    def terminal_key(self, t):
        return ("s", self.starts[t]) if t < self.nS else ("g", self.goals[t - self.nS])

    def node_key(self, n):
        n = int(n)
        if n < self.nT:
            return ("T",) + self.terminal_key(n)
        p, sense = int(self.node_p[n]), int(self.node_s[n])
        kind, a, b, which, end = (int(x) for x in self.Prec[p])
        if kind == 0:
            return ("PT", self.terminal_key(a), self.circle_key(b), which, sense)
        return ("BT", self.circle_key(a), self.circle_key(b), which, end, sense)

    def nodes_of(self, keys) -> dict:
        """Node key (:meth:`node_key`) -> the node indices of this graph with that key, for the given keys; keys
        naming no node of this graph are left out.  Vectorised over the nodes (used for the few banned edges)."""
        nT = self.nT
        rec, sense = self.Prec[self.node_p[nT:]], self.node_s[nT:]
        found = {}
        for key in set(keys):
            if key[0] == "T":
                hits = self._terminal_positions(key[1:])
            else:
                if key[0] == "PT":  # ("PT", terminal, circle, which, sense)
                    kind, a, b, which, end, s = 0, self._terminal_positions(key[1]), self._circle_positions(key[2]), \
                        key[3], None, key[4]
                else:  # ("BT", circle, circle, which, end, sense)
                    kind, a, b, which, end, s = 1, self._circle_positions(key[1]), self._circle_positions(key[2]), \
                        key[3], key[4], key[5]
                hit = ((rec[:, 0] == kind) & np.isin(rec[:, 1], a) & np.isin(rec[:, 2], b) & (rec[:, 3] == which)
                       & (sense == s))
                if end is not None:
                    hit &= rec[:, 4] == end
                hits = (nT + np.nonzero(hit)[0]).tolist()
            if len(hits):
                found[key] = [int(n) for n in hits]
        return found

    def _terminal_positions(self, tk) -> list:
        """Inverse of :meth:`terminal_key` (a list: empty when the terminal is not in this graph)."""
        kind, i = tk
        where, offset = (self.starts, 0) if kind == "s" else (self.goals, self.nS)
        return [offset + k for k, x in enumerate(where) if x == i]

    def _circle_positions(self, ck) -> np.ndarray:
        """Inverse of :meth:`circle_key`."""
        kind, i = ck
        if kind == "v":
            return np.array([i] if 0 <= i < self.nV else [], dtype=np.int64)
        return self.nV + np.nonzero(self.own_goal[self.nV:] == i)[0]

    def point_key(self, n):
        """The node's point, independent of the sense of travel and of the graph version."""
        key = self.node_key(n)
        return key if n < self.nT else key[:-1]

    # ----- shortest paths --------------------------------------------------------------------------------------
    def lengths(self, start_rows, goal_cols, limit=np.inf) -> np.ndarray:
        """Geodesic lengths (floats, inf when unreachable) from the starts to the goals (positions in the lists
        given at construction) as a len(start_rows) × len(goal_cols) matrix; with a ``limit``, lengths above it
        are inf (Dijkstra stops there — a start it did not reach is farther than the limit in F)."""
        out = np.full((len(start_rows), len(goal_cols)), np.inf)
        if not len(start_rows) or not len(goal_cols):
            return out
        block = max(1, DIJKSTRA_BLOCK_BYTES // (12 * max(self.N, 1)))
        s_nodes = np.asarray(start_rows, dtype=int)
        for lo in range(0, len(goal_cols), block):
            cols = np.asarray(goal_cols[lo:lo + block], dtype=int)
            dist, pred = dijkstra(self.T, directed=True, indices=self.nS + cols, return_predecessors=True,
                                  limit=limit)
            out[:, lo:lo + len(cols)] = dist[:, s_nodes].T
            # keep the shortest-path trees (to rebuild the assigned paths without running Dijkstra again)
            for k, c in enumerate(cols):
                if self._pred_bytes + 4 * self.N > PRED_BUDGET_BYTES:
                    break
                self._pred[int(c)] = pred[k].astype(np.int32)
                self._pred_bytes += 4 * self.N
        return out

    def from_starts(self, start_rows, goal_cols, limit=np.inf) -> np.ndarray:
        """:meth:`lengths` computed forwards, one Dijkstra per start (stopping at ``limit``): the way to find each
        start's nearest goals without a column per goal.  No shortest-path trees are kept."""
        out = np.full((len(start_rows), len(goal_cols)), np.inf)
        if not len(start_rows) or not len(goal_cols):
            return out
        if not hasattr(self, "_forward"):
            self._forward = self.T.T.tocsr()
        block = max(1, DIJKSTRA_BLOCK_BYTES // (8 * max(self.N, 1)))
        g_nodes = self.nS + np.asarray(goal_cols, dtype=int)
        for lo in range(0, len(start_rows), block):
            rows = np.asarray(start_rows[lo:lo + block], dtype=int)
            dist = dijkstra(self._forward, directed=True, indices=rows, limit=limit)
            out[lo:lo + len(rows)] = dist[:, g_nodes]
        return out

    def tree(self, g_col):
        """The kept shortest-path tree towards goal position g_col (predecessors), or None."""
        return self._pred.get(int(g_col))

    def edges_meeting(self, centres) -> np.ndarray:
        """Sorted keys u·N + v of the graph's edges u → v that may come within 2r (+ margin) of one of the
        ``centres`` — conservatively: segments by their float distance, arcs by the distance to their circle."""
        fs = self.fs
        u, v, _, kind = self.edges
        if not len(u) or not len(centres):
            return np.zeros(0, dtype=np.int64)
        pts = np.concatenate([self.term, self.P[self.node_p[self.nT:]]]) if self.nP else self.term
        A, B = pts[u], pts[v]
        d = B - A
        L = np.einsum("ij,ij->i", d, d)
        arc = kind == 1
        cu = np.where(arc, self.Pc[np.maximum(self.node_p[u], 0)] if self.nP else 0, 0)
        bound = 2 * fs.rf + fs.margin
        hit = np.zeros(len(u), dtype=bool)
        for c in np.asarray(centres, dtype=float).reshape(-1, 2):
            # cheap box test first: only edges whose bounding box comes within the bound
            lo, hi = np.minimum(A, B), np.maximum(A, B)
            near = np.all((lo - bound <= c) & (c <= hi + bound), axis=1)
            near |= arc  # arcs bulge out of their chord's box: always measured
            idx = np.nonzero(near)[0]
            if not len(idx):
                continue
            w = c[None, :] - A[idx]
            dd, LL = d[idx], L[idx]
            t = np.clip(np.divide(np.einsum("ij,ij->i", w, dd), LL, out=np.zeros_like(LL), where=LL > 0), 0, 1)
            dist = np.hypot(*(w - t[:, None] * dd).T)
            a_ = arc[idx]
            if a_.any():
                cc = cu[idx][a_]
                dist[a_] = np.abs(np.hypot(*(self.C[cc] - c).T) - self.R[cc])
            hit[idx] |= dist < bound
        return np.sort(u[hit].astype(np.int64) * self.N + v[hit])

    def tree_meets(self, pred, start_rows, hit_keys) -> np.ndarray:
        """For each start (position), whether its path in the shortest-path tree ``pred`` uses one of the edges
        ``hit_keys`` (:meth:`edges_meeting`).  A path that does not is still a shortest path after those discs
        are filled (F only shrank and the path stayed in it), so its length need not be recomputed."""
        N = self.N
        if not len(hit_keys):
            return np.zeros(len(start_rows), dtype=bool)
        par = pred.astype(np.int64)
        has = par >= 0
        hu, hv = hit_keys // N, hit_keys % N
        aff = np.zeros(N, dtype=bool)
        aff[hu[par[hu] == hv]] = True  # the node's tree edge is one of the hit edges
        anc = np.where(has, par, np.arange(N))
        for _ in range(64):  # pointer jumping: a node is affected if an edge on its way to the root is
            aff = aff | aff[anc]
            nxt = anc[anc]
            if np.array_equal(nxt, anc):
                break
            anc = nxt
        return aff[np.asarray(start_rows, dtype=np.int64)]

    def node_sequence(self, s_row, g_col, length):
        """Node sequence of a shortest path start → goal (positions in the construction lists)."""
        g_node = self.nS + g_col
        pred = self._pred.get(int(g_col))
        if pred is None:
            limit = length * (1 + 1e-9) + 1e-9 if np.isfinite(length) else np.inf
            _, pred = dijkstra(self.T, directed=True, indices=g_node, return_predecessors=True, limit=limit)
        seq = [s_row]
        while seq[-1] != g_node:
            nxt = pred[seq[-1]]
            if nxt < 0:
                raise RuntimeError("geodesic reconstruction failed: no predecessor")
            seq.append(int(nxt))
        return seq

    # ----- exact reconstruction --------------------------------------------------------------------------------
    def exact_point(self, n):
        """The node's point in the planning kernel, from its recipe (geometry constructions)."""
        K, fs, inst = self.K, self.fs, self.fs.instance
        n = int(n)
        if n < self.nT:
            q = inst.starts[self.starts[n]] if n < self.nS else inst.goals[self.goals[n - self.nS]]
            return (K.num(q[0]), K.num(q[1]))
        p = int(self.node_p[n])
        pkey = self.point_key(n)
        if pkey in self._points:
            return self._points[pkey]
        kind, a, b, which, end = (int(x) for x in self.Prec[p])
        if kind == 0:
            t = self.exact_point(a)
            c, rho = self.exact_circle(b)
            pt = G.tangents_point_circle(K, t, c, rho)[which]
        elif K.exact:
            # both ends of the one bitangent asked for (geometry.bitangents makes all four, eight points)
            ends = _one_bitangent(K, *self.exact_circle(a), *self.exact_circle(b), which)
            for e_, q in enumerate(ends):
                key = pkey[:-1] + (e_,)
                if key not in self._points:
                    self._check_recipe(q, p if e_ == end else self._other_end(p, e_), key)
                    self._points[key] = q
            return self._points[pkey]
        else:
            c1, r1 = self.exact_circle(a)
            c2, r2 = self.exact_circle(b)
            kind_name = "outer" if which < 2 else "inner"
            bt = [b for b in G.bitangents(K, c1, r1, c2, r2) if b[2] == kind_name]
            if len(bt) != 2:  # the float side leaves out near-degenerate pairs, so this is a broken invariant
                raise RuntimeError("bitangents degenerate in the exact kernel but not in floats")
            pt = bt[which % 2][end]
        self._check_recipe(pt, p, pkey)
        self._points[pkey] = pt
        return pt

    def _other_end(self, p, end):
        """The position of the tangent point at end ``end`` of the bitangent whose end point p is."""
        if getattr(self, "_nBT", None) is None:  # positions: tangents, then bitangent starts, then their ends
            self._nBT = (self.nP - int(np.count_nonzero(self.Prec[:, 0] == 0))) // 2
        return p - self._nBT if end == 0 else p + self._nBT

    def _check_recipe(self, pt, p, pkey):
        """The exact point agrees with the float one of graph position p (a broken recipe is a bug, not a case)."""
        K = self.K
        if K.exact:  # the enclosures' midpoints (a correctly rounded double would cost an arb evaluation each)
            approx = (sum(K.interval(pt[0])) / 2, sum(K.interval(pt[1])) / 2)
        else:
            approx = (K.to_float(pt[0]), K.to_float(pt[1]))
        atol = 1e-6 * self.fs.scale
        if not (abs(approx[0] - self.P[p][0]) <= atol and abs(approx[1] - self.P[p][1]) <= atol):
            raise RuntimeError(f"tangent point recipe mismatch {pkey}: exact {approx} vs float {self.P[p]}")

    def exact_circle(self, c):
        fs = self.fs
        if c < self.nV:
            return fs.wrap_vertices[c], fs.r
        return fs.goals[int(self.own_goal[c])], 2 * fs.r

    def float_point(self, n):
        return self.term[n] if n < self.nT else self.P[self.node_p[n]]

    def circle_of(self, n):
        return -1 if n < self.nT else int(self.Pc[self.node_p[n]])

    def exact_path(self, seq, agent, goal) -> GPath:
        """The path of a node sequence with exact pieces, each checked in F (EdgeRejected if not): exactly in the
        float kernel's way for the float kernel; for exact kernels decision by decision through the interval
        filter, construction facts and exact fallbacks (:meth:`FreeSpace.piece_in_free_space` with a filter piece)."""
        K, fs = self.K, self.fs
        filtered = K.exact and FILTERED_F_TEST
        pieces, fpieces = [], []
        for u, v in zip(seq[:-1], seq[1:]):
            cu, cv = self.circle_of(u), self.circle_of(v)
            pu, pv = self.exact_point(u), self.exact_point(v)
            fu, fv = self.float_point(u), self.float_point(v)
            if filtered:
                iu, iv_ = self.filter_point(u), self.filter_point(v)
                if fs.decide_filtered(lambda nv, pq: G.points_equal(nv.K, *pq), (iu, iv_), (pu, pv)):
                    continue
            elif G.points_equal(K, pu, pv):
                continue
            if cu >= 0 and cu == cv:
                c, rho = self.exact_circle(cu)
                ccw = self.node_s[u] == 0
                piece = arc(K, c, pu, pv, ccw, rho, self.C[cu], fu, fv, self.R[cu])
            else:
                piece = segment(K, pu, pv, fu, fv)
            key = (self.point_key(u), self.point_key(v), type(piece).__name__, getattr(piece, "ccw", None))
            fpiece, facts = self._filter_piece(u, v, iu, iv_, piece) if filtered else (None, None)
            why = fs.piece_in_free_space(piece, key, fpiece, facts)
            if why is not None:
                raise EdgeRejected((self.node_key(u), self.node_key(v)), why)
            pieces.append(piece)
            if filtered:
                fpieces.append(fpiece)
        merged, fmerged = [], []
        for k, pc in enumerate(pieces):
            last = merged[-1] if merged else None
            if (isinstance(pc, G.Arc) and isinstance(last, G.Arc) and last.ccw == pc.ccw
                    and G.points_equal(K, last.center, pc.center)):
                ls, ps = last.shadow, pc.shadow
                merged[-1] = arc(K, last.center, last.start, pc.end, pc.ccw, pc.radius, ls.cf, ls.sf, ps.ef, ps.rhof)
                if filtered:
                    fl, fp = fmerged[-1], fpieces[k]
                    fmerged[-1] = G.Arc(fl.center, fl.start, fp.end, fp.ccw, fp.radius_sq, fp.radius,
                                        merged[-1].shadow)
            else:
                merged.append(pc)
                if filtered:
                    fmerged.append(fpieces[k])
        start = self.exact_point(seq[0])
        return GPath(start, merged, agent, goal, fmerged if filtered else None)

    # ----- the interval filter's view (exact kernels) ------------------------------------------------------------
    def filter_point(self, n):
        """The node's point in the interval filter kernel: a terminal's rationals, a tangent point's enclosures (of
        its exact point)."""
        n = int(n)
        if n < self.nT:
            q = self.fs.instance.starts[self.starts[n]] if n < self.nS else self.fs.instance.goals[
                self.goals[n - self.nS]]
            return (_rational(q[0]), _rational(q[1]))
        key = ("interval filter",) + self.point_key(n)  # kept beside the exact points, by the same point key
        pt = self._points.get(key)
        if pt is None:
            x, y = self.exact_point(n)
            pt = self._points[key] = (of_kernel_number(self.K, x), of_kernel_number(self.K, y))
        return pt

    def filter_circle(self, c):
        """Centre (rationals) and squared radius (r² or 4r², rational) of circle position c."""
        nq = self.fs._filter_numbers()
        if c < self.nV:
            x, y = self.fs.wrap_vertices[c]
            return (_rational_of(self.K, x), _rational_of(self.K, y)), nq.r_sq
        return nq.goals[int(self.own_goal[c])], nq.four_r_sq

    def _ortho(self, n):
        """For a node whose point ends an outer bitangent of two equal circles (two vertex circles or two goal
        circles): the other circle's centre (the point's radius is then perpendicular to the centres' line)."""
        if n < self.nT:
            return None
        kind, a, b, which, end = (int(x) for x in self.Prec[int(self.node_p[n])])
        if kind != 1 or which >= 2 or (a < self.nV) != (b < self.nV):
            return None
        return self.filter_circle(b if end == 0 else a)[0]

    def _tangent_at(self, n, other):
        """The circle (centre, squared radius) the segment from node n to node ``other`` is tangent to at n by
        construction — n's point is a tangent point whose recipe's other end is ``other`` — or (None, None)."""
        if n < self.nT:
            return None, None
        kind, a, b, which, end = (int(x) for x in self.Prec[int(self.node_p[n])])
        if kind == 0:
            ok = other == a  # the tangent from terminal a touches circle b at n's point
        else:
            ok = other >= self.nT and tuple(int(x) for x in self.Prec[int(self.node_p[other])]) == (1, a, b, which,
                                                                                                     1 - end)
        if not ok:
            return None, None
        return self.filter_circle(self.circle_of(n))

    def _filter_piece(self, u, v, iu, iv_, piece):
        """The piece in the interval filter kernel (sharing the exact piece's float shadow) and its construction
        facts (:class:`~planner.freespace.PieceFacts`)."""
        ortho = (self._ortho(u), self._ortho(v))
        if isinstance(piece, G.Arc):
            centre, rho_sq = self.filter_circle(self.circle_of(u))
            fpiece = G.Arc(centre, iu, iv_, piece.ccw, radius_sq=rho_sq, radius=_rational_of(self.K, piece.radius),
                           shadow=piece.shadow)
            return fpiece, PieceFacts(arc_centre=centre, radius_sq=rho_sq, ortho=ortho)
        (c0, s0), (c1, s1) = self._tangent_at(u, v), self._tangent_at(v, u)
        return G.Segment(iu, iv_, piece.shadow), PieceFacts(tangent_centre=(c0, c1), tangent_radius_sq=(s0, s1),
                                                             ortho=ortho)


def _rational(x):
    """An instance number (exactly given) as an mpq."""
    return _EXACT.num(x)


def _rational_of(K, x):
    """A rational planning-kernel number as an mpq."""
    return x if isinstance(x, _MPQ) else _EXACT.num(K.to_str(x))


def _one_bitangent(K, c1, rho1, c2, rho2, which):
    """The two ends of bitangent number ``which`` (0, 1 outer; 2, 3 inner) of :func:`amapf_verify.geometry.bitangents`,
    by the very same kernel operations on the same numbers (so the same exact expressions and the same text in the
    plan), without making the other three."""
    from amapf_verify.geometry.predicates import dot, perp, vadd, vscale, vsub

    D = vsub(c2, c1)
    d_sq = dot(D, D)
    if K.sign(d_sq) == 0:
        raise RuntimeError("bitangents of concentric circles asked for")
    if which < 2:
        k, sign2 = rho1 - rho2, 1
    else:
        k, sign2 = rho1 + rho2, -1
    rest = d_sq - k * k
    if K.sign(rest) <= 0:  # the float side leaves out near-degenerate pairs, so this is a broken invariant
        raise RuntimeError("bitangents degenerate in the exact kernel but not in floats")
    along = vscale(k / d_sq, D)
    off = vscale(K.sqrt(rest) / d_sq, perp(D))
    n = vadd(along, off) if which % 2 == 0 else vsub(along, off)
    return vadd(c1, vscale(rho1, n)), vadd(c2, vscale(sign2 * rho2, n))
