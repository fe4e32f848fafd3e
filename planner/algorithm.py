"""The two AMAPF-LA algorithms of the paper (section 4): ``original`` (4.1, Solovey et al.) and ``relaxed`` (4.2),
and ``last-exit`` (issue 18: the original step 6 at separation 2√2, proofs/last_exit.py).

Each iteration (paper steps 1–6):

1. geodesics from every remaining start to every remaining goal in the current F (:mod:`.geodesics`);
2. a min-sum assignment Γ (``scipy.optimize.linear_sum_assignment`` on float lengths);
3. a *standalone goal* τ (eq. 6): every point x of every other assigned path has |x − τ| ≥ 2r — decided exactly;
   when several are standalone the one with the smallest goal index is taken;
4. the *last blocker* of γ_j (eq. 7/8): over all remaining starts including s_j, the start whose open 2r-disc γ_j
   leaves last (the exit point γ_j(t) is on that start's 2r-circle); ties at the same exit point go to the
   smallest index other than j (choosing j would move agent j past a start that blocks it), the others recorded;
5. no blocker other than s_j: agent j moves along γ_j (step 5);
6. otherwise the blocker i moves: [s_i, γ_j(t)] + γ_j after t (original step 6 and relaxed 6(a), taken when
   |γ_j(t) − τ| ≥ 2r), or [s_i, γ_j(t′)] + γ_j after t′ with |γ_j(t′) − τ| = 2r (relaxed 6(b), eq. 9; every
   point of γ_j at distance 2r from τ is computed — Lemma 3 says there is one — and the last is taken);
   ``last-exit`` always joins at γ_j(t), and records the move as "6b" when |γ_j(t) − τ| < 2r (where ``relaxed``
   would take 6(b)), with the entry point E of γ_j into B(τ, 2r) that its cost bound uses (Lemma 5).

τ is then filled (B_2r(τ) leaves F).  After step 5 nothing is recomputed (τ was standalone, so the other paths
stay in F and the rest of Γ stays optimal); after step 6 only the goals whose geodesic to some start may meet a
newly filled disc are recomputed (the ellipse test: a path within 2r of τ is at least |s − τ| + |τ − g| − 4r
long), then the assignment is solved again.
"""

from __future__ import annotations

import sys
import time
import dataclasses
from dataclasses import dataclass, field

import numpy as np

from amapf_verify import geometry as G
from amapf_verify.model import Move, Plan
from amapf_verify.model.constants import CLEARANCE, SEPARATION  # noqa: F401  (part of this module's API)
from amapf_verify.numbers import get_kernel

from .assignment import IncrementalAssignment, Infeasible
from .columns import COLUMNS_TASK, PathTree, columns, decode_columns, graph_arrays, path_clear_of
from .components import check_balanced
from .errors import NoStandaloneGoal, PlannerError, RequirementViolation
from .freespace import FreeSpace
from .geodesics import EdgeRejected, SegmentCandidates, TangentGraph
from .paths import GPath, segment, tail_from

ALGORITHMS = ("relaxed", "original", "last-exit")
#: separation requirement (in units of r) of each algorithm (SEPARATION); clearance is √5 r for all three
#: (CLEARANCE): the paper's constants and last-exit's, amapf_verify.model.constants
#: the cost guarantee cost ≤ OPT + COST_CONSTANT·m·r of each algorithm (Theorem 6; last-exit: Theorem 6′)
COST_CONSTANT = {"original": 4, "relaxed": 4, "last-exit": 4}
TRACE_FORMAT = "amapf-verify-trace/1"
COUNTEREXAMPLE_FORMAT = "amapf-verify-counterexample/1"
#: the first computation of a column reaches its FIRST_NEAREST nearest starts (Euclidean) times FIRST_SLACK, + 4r
FIRST_NEAREST = 8
FIRST_SLACK = 1.5
#: the float lengths and limits are recorded in the certificate lowered by this (relative to the instance scale):
#: far above the rounding of a float Dijkstra sum, far below any difference the assignment decides on
CERTIFICATE_MARGIN = 1e-10
#: pairs per block of an assignment certificate's pass over the lengths (cache-sized temporaries)
CERTIFICATE_BLOCK = 1 << 16
#: columns are computed this many at a time (one Dijkstra call, its limit the batch's largest)
COLUMN_BATCH = 32
#: with an engine, a request of at least this many batches runs on it (fewer: here — shipping the graph and the
#: round trip cost more than a few Dijkstra runs); tasks of ENGINE_TASK_BATCHES batches each
ENGINE_MIN_BATCHES = 4
ENGINE_TASK_BATCHES = 2


def tree_budget_bytes() -> int:
    """Memory for the kept shortest-path trees: an eighth of what the machine has available now (Linux
    /proc/meminfo; 192 MB where that cannot be read)."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024 // 8
    except OSError:
        pass
    return 192 << 20


def _fl(x) -> str:
    """A float as its shortest round-trip decimal (the certificate's numbers are whatever is written: the
    certifier checks them as the rationals they spell)."""
    return repr(float(x))


@dataclass
class PlanResult:
    solved: bool
    plan: "Plan | None"
    trace: "dict | None"
    cost: "float | None"
    lower_bound: "float | None"
    steps: dict
    seconds: float
    error: "str | None" = None
    #: why it failed: "requirements" | "no_standalone_goal" | "stuck" (None when solved)
    failure: "str | None" = None
    #: the instance on which the algorithm failed (the original instance; the full state is ``counterexample_state``)
    counterexample: object = None
    counterexample_state: "dict | None" = None
    #: seconds per phase: requirements, geodesics, assignment, standalone_blocker, constructions
    phases: dict = field(default_factory=dict)
    moves: list = field(default_factory=list)  # the GPaths moved, in order (kernel numbers)
    #: work done: columns computed / recomputed, graph builds, assignment rounds, dual widenings, … (_Planner)
    counters: dict = field(default_factory=dict)
    kernel: str = "exact"
    algorithm: str = "relaxed"
    #: float kernel: the margin kept from every bound (:func:`float_margin`; None for exact kernels)
    float_margin: "dict | None" = None

    @property
    def cost_bound_ok(self) -> "bool | None":
        """cost ≤ lower_bound + c m r (Theorem 6, c = COST_CONSTANT[algorithm]: 4 for all three), None when
        unsolved."""
        if not self.solved:
            return None
        c = COST_CONSTANT.get(self.algorithm, 4)
        return self.cost <= self.lower_bound + c * len(self.moves) * self._radius + 1e-9 * max(1.0, self.cost)

    _radius: float = 1.0

    def summary(self) -> dict:
        return {"solved": self.solved, "cost": self.cost, "lower_bound": self.lower_bound, "steps": self.steps,
                "seconds": round(self.seconds, 6), "cost_bound_ok": self.cost_bound_ok}


def check_requirements(instance, algorithm: str) -> None:
    """Raise :class:`RequirementViolation` unless the instance meets the algorithm's requirements (exactly)."""
    from amapf_verify.model.validation import validate

    res = validate(instance, separation=SEPARATION[algorithm], clearance=CLEARANCE, kernel="exact")
    if not res.valid:
        first = res.violations[0].message()
        more = f" (and {len(res.violations) - 1} more)" if len(res.violations) > 1 else ""
        raise RequirementViolation(f"the instance violates the {algorithm} algorithm's requirements: {first}{more}",
                                   res.violations)


class _Recomputed(Exception):
    """A column had to be computed again while the assigned paths were built: solve the assignment again."""


#: the float kernel's rounding bound, relative to the instance scale (the largest coordinate): every float the
#: planner compares is a short chain (tangent points: a square root, a few products and sums; distances: the
#: same) of operations on coordinates at most the scale, each adding a relative error ≤ 2⁻⁵³; 2⁻⁴⁰ leaves a
#: factor 2¹³ over one rounding.  The exact certifier is the proof: a float plan is written only if it certifies.
FLOAT_ROUNDING = 2.0 ** -40


def float_margin(instance, algorithm: str, check: bool = True) -> dict:
    """The float planner's rigorous margin (issue 19.4): plan the instance at the radius r' = r + 2B, B =
    FLOAT_ROUNDING · scale, with the float contact tolerance B, so that every contact the float planner accepts
    at r' − B (up to a rounding below B) is ≥ r + B − B' > r exactly — corners, walls and filled goals wrapped at
    r', standing agents passed at 2r'.  Possible only where the instance's slack allows it: the requirements must
    still hold at r' (decided exactly).  Returns ``{"applied": True, "radius": r', "tolerance": B, "delta":
    2B/r}`` or ``{"applied": False, "reason": ...}`` for an instance too tight for any margin (plan it with the
    exact kernel)."""
    from .freespace import instance_scale

    E = get_kernel("exact")
    bound = FLOAT_ROUNDING * instance_scale(instance)
    r = E.num(instance.radius)
    wider = r + E.num(2 * bound)  # a double is an exact rational
    delta = 2 * bound / float(instance.radius)
    if check:
        try:
            check_requirements(dataclasses.replace(instance, radius=wider), algorithm)
        except RequirementViolation:
            return {"applied": False, "delta": delta,
                    "reason": f"the instance is tight: it does not meet the {algorithm} algorithm's requirements "
                              f"at r·(1 + {delta:.2g}), so the float planner can keep no margin from its bounds; "
                              "its float plan may touch them by rounding — plan it with the exact kernel"}
    return {"applied": True, "radius": wider, "tolerance": bound, "delta": delta}


class _Planner:
    def __init__(self, instance, algorithm, kernel, record_trace, progress, incremental=True,
                 float_tolerance: "float | None" = None, engine=None):
        self.incremental = incremental
        # an amapf_verify.engines.Engine (processes / dask) for the columns; None or local: in this process
        self.engine = engine if engine is not None and getattr(engine, "name", "local") != "local" else None
        self._shipped = None  # (graph, engine handle) of the graph version the engine's workers hold
        self.t_created = time.perf_counter()
        self.inst = instance
        self.algorithm = algorithm
        self.K = K = get_kernel(kernel)
        self.fs = FreeSpace(K, instance, float_tolerance)
        self.record_trace = record_trace
        self.progress = progress
        m = instance.m
        self.m = m
        self.starts = [(K.num(x), K.num(y)) for x, y in instance.starts]
        self.starts_f = np.array([[float(x), float(y)] for x, y in instance.starts]).reshape(-1, 2)
        self.goals_f = self.fs.goals_f
        self.rf = self.fs.rf
        self.rem_starts = list(range(m))
        self.rem_goals = list(range(m))
        self.graph = None
        self.candidates = None
        self.point_cache = {}  # exact tangent points, shared by every graph version
        self.graph_filled = -1
        self.banned = set()
        self.tree_budget = tree_budget_bytes()
        self._reset_lengths()
        self.moves = []
        self.plan_moves = []
        self.steps = {"5": 0, "6a": 0, "6b": 0}
        self.phases = {"geodesics": 0.0, "graph_builds": 0.0, "assignment": 0.0, "paths": 0.0,
                       "standalone_blocker": 0.0, "constructions": 0.0}
        self.counters = {"columns_computed": 0, "columns_recomputed": 0, "graph_builds": 0, "assignment_rounds": 0,
                         "dual_widenings": 0, "stale_pairs_verified": 0, "augmentations": 0, "trees_dropped": 0,
                         "edges_rejected": 0}
        self.trace_paths = []
        self.iterations = []
        self.certificates = []
        self.lower_bound = None

    def _reset_lengths(self):
        """Every pair back to its Euclidean lower bound (start of the run, or the reference mode's every step)."""
        m = self.m
        # D[s, g]: a lower bound of the geodesic length in the current F; the true length when exact_at[s, g] is
        # the current number of filled goals (F only shrinks, so an old true length stays a lower bound).  Filled
        # in blocks of rows: no m × m × 2 temporary (1.6 GB at m = 10,000)
        self.D = np.empty((m, m))
        sx, sy = self.starts_f[:, 0], self.starts_f[:, 1]
        gx, gy = self.goals_f[:, 0], self.goals_f[:, 1]
        step = max(1, (16 << 20) // (8 * max(m, 1)))
        for lo in range(0, m, step):
            hi = min(m, lo + step)
            self.D[lo:hi] = np.hypot(sx[lo:hi, None] - gx[None, :], sy[lo:hi, None] - gy[None, :])
        self.exact_at = np.full((m, m), -1, dtype=np.int32)
        self.limit = np.zeros(m)  # column g was computed with this Dijkstra limit: starts not reached are farther
        self.col_version = np.full(m, -1)  # the F (number of filled goals) of the graph column g was computed in
        self.col_tree = {}  # goal -> PathTree of its last computation (None once dropped for memory)
        self.tree_bytes = 0
        self.path_cache = {}  # (agent, goal) -> GPath valid while D[agent, goal] stays exact
        self.assign = None  # agent -> goal
        self.lap = IncrementalAssignment(self.D, self.rem_starts, self.rem_goals, tol=1e-12 * self.fs.scale)

    # ----- helpers -------------------------------------------------------------------------------------------
    def jpt(self, p):
        return [self.K.to_json(p[0]), self.K.to_json(p[1])]

    def trace_path(self, path: GPath) -> int:
        if path.trace_index is None:
            path.trace_index = len(self.trace_paths)
            self.trace_paths.append(path)
        return path.trace_index

    def _graph(self):
        if self.graph is None or self.graph_filled != len(self.fs.filled):
            t0 = time.perf_counter()
            if self.candidates is None or not self.incremental:
                self.candidates = SegmentCandidates(self.fs)
            old = self.graph
            if old is not None:
                # an old version only rebuilds kept paths from now on (points, circles): its matrix, its edge
                # list and its build's point → node table can go — before the new build, which is the run's
                # memory peak (bench_planner m = 4000: 4150 → 3915 MB)
                self._unship()
                old.T = None
                old.edges = None
                old.node_of = None
                old._pred = {}
            self.graph = TangentGraph(self.fs, self.rem_starts, self.rem_goals, frozenset(self.banned),
                                      self.candidates, self.point_cache)
            self.graph_filled = len(self.fs.filled)
            self.counters["graph_builds"] += 1
            self.phases["graph_builds"] += time.perf_counter() - t0
        return self.graph

    # ----- steps 1–2 -----------------------------------------------------------------------------------------
    def compute_columns(self, goals, needed=None, fresh=True, first=False):
        """Geodesic lengths from every remaining start to these goals.  ``fresh``: in the current F (the graph
        rebuilt first if F changed since); otherwise in the last graph built, whatever F it was built for —
        its lengths are then exact for that F and lower bounds now, and the paths of the pairs the assignment
        picks are tested against the discs filled since (most pass: no rebuild).  ``needed[g]``: a length the
        column must reach (the picked pair's lower bound); the limit is then at least twice the last one.  ``first``:
        the first computation, as far as the goal's nearest starts; otherwise (no ``needed``) the whole column."""
        if not goals:
            return
        g = self._graph() if fresh or self.graph is None else self.graph
        t0 = time.perf_counter()
        S = self.rem_starts
        S_arr = np.asarray(S)
        rows = [g.starts.index(s) for s in S]
        cur = self.graph_filled  # the F the graph was built for
        limits = {}
        for goal in goals:
            if not self.incremental:
                limits[goal] = np.inf
            elif needed is not None and goal in needed:
                limits[goal] = self._widened(goal, needed[goal])
            elif first:
                limits[goal] = self._first_limit(goal)
            else:
                limits[goal] = np.inf  # the whole column
        # batches of similar limits share one Dijkstra call (its limit is the batch's largest)
        order = sorted(goals, key=lambda q: limits[q])
        batches = [order[lo:lo + COLUMN_BATCH] for lo in range(0, len(order), COLUMN_BATCH)]
        batch_limits = [max(limits[q] for q in batch) for batch in batches]
        batch_cols = [[g.goals.index(q) for q in batch] for batch in batches]
        if self.engine is not None and len(batches) >= ENGINE_MIN_BATCHES:
            computed = self._columns_on_engine(g, rows, batch_cols, batch_limits)
        else:
            computed = [None] * len(batches)
        for batch, lim, cols, done in zip(batches, batch_limits, batch_cols, computed):
            if done is None:
                lengths, trees = columns(g, rows, cols, lim)
            else:  # the same numbers, computed on the engine (columns_task)
                lengths, arrays = done
                trees = [PathTree(g, g.nS + c, *a) for c, a in zip(cols, arrays)]
            for k, goal in enumerate(batch):
                col = lengths[:, k]
                reached = np.isfinite(col)
                if self.exact_at[S_arr, goal].max(initial=-1) >= 0 or self.limit[goal] > 0:
                    self.counters["columns_recomputed"] += 1
                self.counters["columns_computed"] += 1
                bound = np.inf if not np.isfinite(lim) else lim
                # reached: the true length now; not reached: longer than the limit (and than any old bound)
                self.D[S_arr, goal] = np.where(reached, col, np.maximum(self.D[S_arr, goal], bound))
                self.exact_at[S_arr, goal] = np.where(reached | ~np.isfinite(bound), cur, -1)
                self.limit[goal] = lim
                self.col_version[goal] = cur
                for s in S:
                    self.path_cache.pop((s, goal), None)
                self._keep_tree(goal, trees[k])
            self.lap.cost_changed(batch)
        self.phases["geodesics"] += time.perf_counter() - t0

    def _columns_on_engine(self, g, rows, batch_cols, batch_limits) -> list:
        """Every batch computed on the engine — the graph's matrix shipped once per graph version — as
        (lengths, tree arrays) in batch order; a batch the engine could not bring back (after its retries) is
        None, and is computed here (the same numbers either way)."""
        t0 = time.perf_counter()
        if self._shipped is None or self._shipped[0] is not g:
            self._unship()
            self._shipped = (g, self.engine.share(graph_arrays(g)))
            self.counters["graphs_shipped"] = self.counters.get("graphs_shipped", 0) + 1
            self.phases["engine_ship"] = self.phases.get("engine_ship", 0.0) + time.perf_counter() - t0
        handle = self._shipped[1]
        keys = list(range(0, len(batch_cols), ENGINE_TASK_BATCHES))
        payloads = {str(lo): {"starts": list(rows), "batches": [
            {"cols": batch_cols[k], "limit": _fl(batch_limits[k]) if np.isfinite(batch_limits[k]) else "inf"}
            for k in range(lo, min(lo + ENGINE_TASK_BATCHES, len(batch_cols)))]} for lo in keys}
        out = [None] * len(batch_cols)
        for outcome in self.engine.map(COLUMNS_TASK, payloads, shared=handle):
            if not outcome.ok:
                self.counters["engine_batches_failed"] = self.counters.get("engine_batches_failed", 0) + 1
                continue
            lo = int(outcome.key)
            for k, result in enumerate(outcome.result):
                out[lo + k] = decode_columns(result, len(rows))
        self.counters["engine_batches"] = self.counters.get("engine_batches", 0) + sum(x is not None for x in out)
        return out

    def _unship(self):
        if self._shipped is not None:
            self.engine.unshare(self._shipped[1])
            self._shipped = None

    # ----- every pair (planner/theorem5_state.py examines every optimal assignment) ------------------------------
    @property
    def exact(self) -> np.ndarray:
        """Boolean m × m: the pair's length is its true geodesic length in the current F."""
        return self.exact_at == len(self.fs.filled)

    def _first_limit(self, goal):
        """Enough for the goal's few nearest starts (their Euclidean distance, with room for detours)."""
        S = self.rem_starts
        d = self.D[S, goal] if self.limit[goal] == 0 else np.hypot(*(self.starts_f[S] - self.goals_f[goal]).T)
        k = min(len(S), FIRST_NEAREST) - 1
        return float(np.partition(d, k)[k]) * FIRST_SLACK + 4 * self.rf

    def _widened(self, goal, need):
        lim = max(2 * self.limit[goal], FIRST_SLACK * need + 4 * self.rf)
        if lim > 8 * self.fs.scale * max(1, len(self.fs.wrap_vertices) ** 0.5):
            return np.inf  # longer than any reasonable detour: settle the column (unreachable starts → inf)
        return lim

    def _keep_tree(self, goal, tree):
        self._drop_tree(goal)
        if self.tree_bytes + tree.nbytes > self.tree_budget:
            self.counters["trees_dropped"] += 1
            self.col_tree[goal] = None
            return
        self.col_tree[goal] = tree
        self.tree_bytes += tree.nbytes

    def _drop_tree(self, goal):
        """Forget the goal's kept tree (and with the last tree of an old graph version, that version)."""
        old = self.col_tree.pop(goal, None)
        if old is not None:
            self.tree_bytes -= old.nbytes

    def _still_exact(self, agent, goal) -> bool:
        """A stale pair whose length was true once: is its path clear of every disc filled since?  (Then it is
        still a shortest path — F only shrank and the path stayed in it.)  Decided in floats with the margin."""
        since = int(self.exact_at[agent, goal])
        if since < 0:
            return False
        tree = self.col_tree.get(goal)
        if tree is None:
            return False
        seq = tree.sequence(tree.graph.starts.index(agent))
        if seq is None:
            return False
        centres = self.goals_f[self.fs.filled[since:]]
        return path_clear_of(tree.graph, seq, centres, 2 * self.rf + self.fs.margin)

    def solve_assignment(self):
        """Step 2: a min-sum assignment for the true lengths, with its duals, and the exact assigned paths.

        The assignment is solved on D, whose entries are lower bounds; one that uses only exact entries is
        optimal for the true lengths (its cost is exact, every other assignment costs at least its lower bound —
        the duals prove it).  A picked pair that is not exact is first tested (its kept path clear of the discs
        filled since?); failing that its column is computed — widened when the pair lay beyond the column's
        last limit — and the assignment repaired.  Nothing else is ever recomputed."""
        if not self.incremental:
            self._reset_lengths()
            self.graph = None
        if self.lap.free_rows() and self.limit[self.rem_goals].min(initial=1) == 0:
            # the first round: every column once, each only as far as its nearest starts
            self.compute_columns([q for q in self.rem_goals if self.limit[q] == 0], first=True)
        while True:
            t0 = time.perf_counter()
            self.counters["assignment_rounds"] += 1
            try:
                assign = self.lap.solve()
            except Infeasible as exc:
                raise PlannerError(f"no path in the free space for agent {exc.row}: the free space is "
                                   "disconnected for this assignment") from None
            self.counters["augmentations"] = self.lap.augmentations
            self.phases["assignment"] += time.perf_counter() - t0
            cur = len(self.fs.filled)
            needed, rebuild = {}, {}
            for a, q in assign.items():
                if self.exact_at[a, q] == cur:
                    continue
                if self._still_exact(a, q):
                    self.exact_at[a, q] = cur
                    self.counters["stale_pairs_verified"] += 1
                    continue
                if self.exact_at[a, q] < 0 and self.limit[q] > 0 and self.D[a, q] >= self.limit[q]:
                    self.counters["dual_widenings"] += 1
                # a column from an older graph, or a pair beyond its limit: the last graph will do; a pair whose
                # path in the last graph is blocked: only a graph of the current F will
                older = self.col_version[q] < self.graph_filled or self.exact_at[a, q] < 0
                target = needed if older and self.graph is not None else rebuild
                target[q] = max(target.get(q, 0.0), float(self.D[a, q]))
            if needed or rebuild:
                self.compute_columns(sorted(needed), needed, fresh=False)
                self.compute_columns(sorted(rebuild), rebuild, fresh=True)
                continue
            if not all(np.isfinite(self.D[a, q]) for a, q in assign.items()):
                bad = [a for a, q in assign.items() if not np.isfinite(self.D[a, q])]
                raise PlannerError(f"no path in the free space for agent(s) {bad[:5]}: the free space is "
                                   "disconnected for this assignment")
            t0 = time.perf_counter()
            try:
                for a, q in assign.items():
                    self.path_for(a, q)
            except _Recomputed:
                self.phases["paths"] += time.perf_counter() - t0
                continue
            except EdgeRejected as exc:
                self.reject_edge(exc.key)
                self.phases["paths"] += time.perf_counter() - t0
                continue
            self.phases["paths"] += time.perf_counter() - t0
            self.assign = assign
            if self.record_trace:
                self._record_certificate()
            return

    def reject_edge(self, key) -> None:
        """The accelerator admitted an edge (node keys u → v) the exact test rejects: it is banned, the graph is
        rebuilt without it at the next request, and only the columns whose kept tree uses it lose their exact
        lengths (:meth:`_forget_edge`)."""
        self.banned.add(key)
        self.graph = None
        self.counters["edges_rejected"] += 1
        self._forget_edge(key)

    def _forget_edge(self, key) -> None:
        """After the edge ``key`` (node keys u → v) was banned: without it every length can only grow, so a column
        whose kept shortest-path tree does not use it keeps its exact lengths (its paths are still shortest: the
        tree is still one of the graph without the edge); a column that uses it, or kept no tree, is a lower
        bound only.  Before, every column was dropped — on the dense warehouse the float margin run (r' = r + 2B
        closes the rack gaps of exactly 2r) rejects one edge and recomputed all m columns (docs/planner.md)."""
        ends = {}  # graph version -> (u, v) node indices of the edge in it (None where it has no such node)
        for goal in self.rem_goals:
            tree = self.col_tree.get(goal, False)
            if tree is False:  # never computed: nothing exact to forget
                continue
            uses = tree is None
            if not uses:
                g = tree.graph
                if id(g) not in ends:
                    found = g.nodes_of(key)
                    ends[id(g)] = [(u, v) for u in found.get(key[0], ()) for v in found.get(key[1], ())]
                for u, v in ends[id(g)]:
                    at = int(np.searchsorted(tree.nodes, u))
                    uses = uses or (at < len(tree.nodes) and tree.nodes[at] == u and tree.parent[at] == v)
            if uses:
                self.exact_at[:, goal] = -1
                for s in self.rem_starts:
                    self.path_cache.pop((s, goal), None)

    def path_for(self, agent, goal) -> GPath:
        key = (agent, goal)
        path = self.path_cache.get(key)
        if path is None:
            tree = self.col_tree.get(goal)
            seq = tree.sequence(tree.graph.starts.index(agent)) if tree is not None else None
            if seq is None:  # tree dropped for memory: the column once more, and the assignment checked again
                self.compute_columns([goal], {goal: float(self.D[agent, goal])})
                raise _Recomputed()
            path = tree.graph.exact_path(seq, agent, goal)
            self.path_cache[key] = path
            self._count_decisions()
        return path

    def _count_decisions(self):
        """The paths' filtered decisions (F test, standalone goals) in the counters (exact kernels)."""
        d = self.fs.decisions
        if self.K.exact and d["total"]:
            self.counters.update(path_decisions=d["total"], path_decisions_construction=d["construction"],
                                 path_decisions_exact=d["exact"])

    def _nearer_than_2r(self, g, pc, fpc) -> bool:
        """|x − τ_g| < 2r for some x on the piece: by the interval filter on its filter-kernel form ``fpc`` when
        there is one and it decides, else exactly (a decision of the counters, like the F test's)."""
        K, fs = self.K, self.fs
        if fpc is not None:
            return fs.decide_filtered(lambda nv, pc: G.compare_sq(
                nv.K, G.sq_dist_point_piece(nv.K, nv.goals[g], pc), nv.four_r_sq) < 0, fpc, pc)
        return G.compare_sq(K, G.sq_dist_point_piece(K, fs.goals[g], pc), fs.four_r_sq) < 0

    def _record_certificate(self):
        """The assignment's LP duals and the lower bounds they lean on (trace format, docs/formats.md)."""
        rows, u, cols, v = self.lap.duals()
        S, T = np.asarray(rows), np.asarray(cols)
        slack = CERTIFICATE_MARGIN * self.fs.scale
        # the planner's float lengths are lower bounds up to rounding: recorded lowered by the margin, and the
        # duals lowered so that they stay below the lowered bounds
        u = u - 2 * slack
        gx, gy = self.goals_f[T, 0], self.goals_f[T, 1]
        bounds = []
        # in blocks of rows (the same pairs, in the same row-major order): the m × m temporaries of one pass —
        # the lengths, the Euclidean distances, the masks — were a fifth of a traced plan at m = 3000
        step = max(1, CERTIFICATE_BLOCK // max(1, len(T)))
        for lo in range(0, len(S), step):
            Sb = S[lo:lo + step]
            sub = self.D[Sb][:, T]
            euclid = np.hypot(self.starts_f[Sb, 0][:, None] - gx[None, :], self.starts_f[Sb, 1][:, None] - gy[None, :])
            need = (u[lo:lo + step, None] + v[None, :] > euclid - slack) & (sub > euclid)
            ii, jj = np.nonzero(need)
            # (an infinite bound: the pair lies in another component of F — no path at all)
            bounds += [[int(S[lo + i]), int(T[j]), _fl(sub[i, j] - slack) if np.isfinite(sub[i, j]) else "inf"]
                       for i, j in zip(ii, jj)]
        self.certificates.append({"agents": [int(a) for a in S], "u": [_fl(x) for x in u],
                                  "goals": [int(q) for q in T], "v": [_fl(x) for x in v],
                                  "lower_bounds": bounds})

    # ----- step 3 ----------------------------------------------------------------------------------------------
    def standalone_goal(self):
        """Eq. 6: the smallest goal τ such that |x − τ| ≥ 2r for every x on every other assigned path."""
        fs = self.fs
        agents = sorted(self.assign)
        paths = [self.path_cache[(a, self.assign[a])] for a in agents]
        goals = sorted(self.assign.values())
        two_r, margin = 2 * self.rf, fs.margin
        # each path's goals within 2r + margin, kept with the path (a path's float distances never change):
        # an iteration costs the near pairs, not paths × goals
        near_paths = {}  # goal -> [(path position, float distance)]
        for k, p in enumerate(paths):
            near_goals = p._dist_cache.get("near_goals")
            if near_goals is None:
                d = p.float_distance(self.goals_f)
                idx = np.nonzero(d < two_r + margin)[0]
                near_goals = p._dist_cache["near_goals"] = list(zip(idx.tolist(), d[idx].tolist()))
            for q, dq in near_goals:
                near_paths.setdefault(q, []).append((k, dq))
        owner = {g: a for a, g in self.assign.items()}
        conflicts = {}
        for g in goals:
            own = agents.index(owner[g])
            near = [(k, dq) for k, dq in near_paths.get(g, ()) if k != own]
            if any(dq < two_r - margin for _, dq in near):
                conflicts[g] = [agents[k] for k, dq in near if dq < two_r - margin][:1]
                continue
            near = [k for k, _ in near]
            bad = None
            for k in near:
                fps = paths[k].filter_pieces
                for i, pc in enumerate(paths[k].pieces):
                    if self._nearer_than_2r(g, pc, fps[i] if fps is not None else None):
                        bad = agents[k]
                        break
                if bad is not None:
                    break
            if bad is None:
                self._count_decisions()
                return g, owner[g]
            conflicts[g] = [bad]
        self._count_decisions()
        return None, conflicts

    # ----- step 4 ----------------------------------------------------------------------------------------------
    def last_exit(self, path: GPath, c, near=None):
        """Where the path leaves the open disc |x − c| < 2r for the last time: (piece index, position, point), or
        None if it never enters.  A leave at position 0 of a piece is the previous piece's leave at its end
        (geodesics are C¹), so only leaves at positive positions count.  ``near[k]`` False: the float view puts
        piece k beyond 2r + margin from c, so it cannot meet the circle and its exact crossings are not computed."""
        K, fs = self.K, self.fs
        for k in range(len(path.pieces) - 1, -1, -1):
            if near is not None and not near[k]:
                continue
            pc = path.pieces[k]
            leaves = [(t, p) for t, p, kind in G.piece_circle_crossings(K, pc, c, fs.four_r_sq) if kind == "leave" and K.sign(t) > 0]
            if leaves:
                t, p = leaves[-1]
                return k, t, p
        return None

    def pieces_near(self, path: GPath, starts):
        """Boolean pieces × starts: the piece may come within 2r of the start (the float view does not put it
        beyond 2r + margin) — :meth:`last_exit` computes exact crossings only there.  None for a path of no pieces."""
        if not path.pieces:
            return None
        P = self.starts_f[np.asarray(starts, dtype=np.int64)]
        return np.stack([pc.shadow.float_distance(P) for pc in path.pieces]) <= 2 * self.rf + self.fs.margin

    def last_blocker(self, j, path: GPath):
        """Eq. 7/8 over all remaining starts including s_j: (blocker, exit, ties, candidates)."""
        K = self.K
        S = self.rem_starts
        near = self.pieces_near(path, S)
        if near is None:  # a path of no pieces leaves no disc
            return None, None, []
        # the starts some piece may come within 2r of (the others' discs are never entered), s_j among them
        cols = np.nonzero(near.any(axis=0))[0].tolist()
        if S.index(j) not in cols:
            cols.append(S.index(j))
        exits = {}
        for col in cols:
            e = self.last_exit(path, self.starts[S[col]], near[:, col])
            if e is not None:
                exits[S[col]] = e
        if not exits:
            return None, None, []
        best = []
        for i in sorted(exits):
            k, t, p = exits[i]
            if not best:
                best = [i]
                continue
            kb, tb, _ = exits[best[0]]
            if k != kb:
                c = 1 if k > kb else -1
            else:
                c = K.cmp(t, tb)
            if c > 0:
                best = [i]
            elif c == 0:
                best.append(i)
        others = [i for i in best if i != j]
        chosen = min(others) if others else j
        ties = [i for i in best if i != chosen]
        return chosen, exits[chosen], ties

    # ----- the main loop ---------------------------------------------------------------------------------------
    def run(self):
        K, fs = self.K, self.fs
        it = 0
        comps = check_balanced(self._graph())  # every component of F holds as many goals as starts
        if len(comps) > 1:
            # a pair in different components has no path: its length is exactly infinite, never a column to widen
            label_s, label_g = np.zeros(self.m, dtype=np.int64), np.zeros(self.m, dtype=np.int64)
            for c in comps:
                label_s[c["starts"]] = c["component"]
                label_g[c["goals"]] = c["component"]
            apart = label_s[:, None] != label_g[None, :]
            self.D[apart] = np.inf
            self.exact_at[apart] = 0
            self.lap.cost_changed(range(self.m))
        while self.rem_starts:
            if self.assign is None:
                self.solve_assignment()
                if self.lower_bound is None:
                    self.lower_bound = float(sum(self.path_cache[(a, g)].length for a, g in self.assign.items()))
            t0 = time.perf_counter()
            tau, j = self.standalone_goal()
            if tau is None:
                self.phases["standalone_blocker"] += time.perf_counter() - t0
                raise NoStandaloneGoal(self._no_standalone_message(j), self._state(j), self)
            gamma = self.path_cache[(j, tau)]
            blocker, exit_, ties = self.last_blocker(j, gamma)
            self.phases["standalone_blocker"] += time.perf_counter() - t0
            t0 = time.perf_counter()
            rec = self._record_start(it, tau, j) if self.record_trace else None
            tau_pt = fs.goals[tau]
            lemma2 = lemma3 = lemma4 = lemma5 = None
            junction = junction_piece = None
            if blocker is None or blocker == j:
                branch, mover, move_path = "5", j, gamma
                blocker_out = None
            else:
                mover = blocker
                blocker_out = blocker
                k, t, x = exit_
                s_i = self.starts[blocker]
                outside = G.compare_sq(K, G.squared_distance(K, x, tau_pt), fs.four_r_sq) >= 0
                if self.algorithm == "original" or outside:
                    branch = "6a"
                    junction, junction_piece = x, k
                    lemma2 = {"A": x, "B": s_i}
                elif self.algorithm == "last-exit":
                    # the junction stays the last exit (Lemma 2 covers [s_i, x] at 2√2); the entry point E of γ_j
                    # into B(τ, 2r) is recorded for the cost bound (Lemma 5: |E s_i| ≤ 2r) and Lemma 3
                    branch = "6b"
                    junction, junction_piece = x, k
                    lemma2 = {"A": x, "B": s_i}
                    crossings = self._points_at_2r(gamma, tau_pt)
                    tail = gamma.pieces[crossings[-1][0]:]
                    single = len(tail) == 1 and isinstance(tail[0], G.Segment)
                    lemma3 = {"crossings": len(crossings),
                              "final_segment": [crossings[-1][1], tau_pt] if single else None,
                              "holds": len(crossings) == 1 and single}
                    lemma5 = {"A": tau_pt, "E": crossings[-1][1], "P": x, "C": s_i}
                else:
                    branch = "6b"
                    crossings = self._points_at_2r(gamma, tau_pt)
                    junction_piece, junction = crossings[-1]
                    tail = gamma.pieces[junction_piece:]
                    single = len(tail) == 1 and isinstance(tail[0], G.Segment)
                    lemma3 = {"crossings": len(crossings),
                              "final_segment": [junction, tau_pt] if single else None,
                              "holds": len(crossings) == 1 and single}
                    lemma4 = {"A": tau_pt, "B": junction, "C": s_i}
                move_path = self._joined(s_i, gamma, junction_piece, junction, mover, tau)
            self.steps[branch] += 1
            self.moves.append(move_path)
            self.plan_moves.append(Move(mover, tau, move_path.to_plan(), info={"branch": branch}))
            if rec is not None:
                rec.update({
                    "standalone_goal": tau, "standalone_agent": j, "blocker": blocker_out,
                    "blocking_point": self.jpt(exit_[2]) if blocker_out is not None else None,
                    "blocking_piece": exit_[0] if blocker_out is not None else None,
                    "blocking_ties": ties if blocker_out is not None else [],
                    "branch": branch,
                    "junction": self.jpt(junction) if junction is not None else None,
                    "junction_piece": junction_piece,
                    "move": {"agent": mover, "goal": tau, "path": self.trace_path(move_path)},
                    "lemma2": {k: self.jpt(v) for k, v in lemma2.items()} if lemma2 else None,
                    "lemma3": ({"crossings": lemma3["crossings"],
                                "final_segment": [self.jpt(p) for p in lemma3["final_segment"]]
                                if lemma3["final_segment"] else None, "holds": lemma3["holds"]}
                               if lemma3 else None),
                    "lemma4": {k: self.jpt(v) for k, v in lemma4.items()} if lemma4 else None,
                    **({"lemma5": {k: self.jpt(v) for k, v in lemma5.items()} if lemma5 else None}
                       if self.algorithm == "last-exit" else {}),
                    "standing": self._standing_json(mover),
                    "assignment_certificate": len(self.certificates) - 1,
                })
                self.iterations.append(rec)
            # bookkeeping: τ filled, the mover's start and τ leave the sets
            self.rem_starts.remove(mover)
            self.rem_goals.remove(tau)
            self._drop_tree(tau)  # no pending pair ends at τ any more
            fs.fill(tau)
            self.lap.remove(mover, tau)
            self.path_cache.pop((mover, tau), None)
            del self.assign[j]
            if mover != j:
                del self.assign[mover]
            # τ was standalone: every other assigned path keeps ≥ 2r from it, stays in F and stays shortest
            cur = len(fs.filled)
            for a, q in self.assign.items():
                self.exact_at[a, q] = cur
            if not self.incremental or branch != "5":
                self.assign = None  # step 6: j lost its goal — repaired by one augmentation (all, in reference mode)
            self.phases["constructions"] += time.perf_counter() - t0
            it += 1
            if it == 1:
                self.phases["first_iteration"] = time.perf_counter() - self.t_created
            if self.progress:
                self.progress_tick()
        if self.progress:
            self.progress_done()

    def progress_tick(self) -> None:
        from amapf_verify.progress import counter

        if getattr(self, "_counter", None) is None:
            self._counter = counter(self.m, "plan", unit="move")
            self._counter.__enter__()
        self._counter.tick()

    def progress_done(self) -> None:
        if getattr(self, "_counter", None) is not None:
            self._counter.__exit__(None, None, None)

    def _standing_json(self, mover):
        """The standing centres (the other remaining starts, then the filled goals) as trace JSON; each point's
        JSON is made once (a trace lists every standing agent at every iteration)."""
        if not hasattr(self, "_point_json"):
            self._point_json = ([self.jpt(p) for p in self.starts], [self.jpt(p) for p in self.fs.goals])
        sj, gj = self._point_json
        return [sj[a] for a in self.rem_starts if a != mover] + [gj[g] for g in self.fs.filled]

    def _points_at_2r(self, gamma: GPath, tau_pt):
        """Every point of γ_j at distance exactly 2r from τ (Lemma 3's crossings), in order along γ_j, a point
        shared by two consecutive pieces counted once: [(piece index, point)]."""
        K = self.K
        out = []
        for k, pc in enumerate(gamma.pieces):
            for p in G.piece_points_at_distance(K, pc, tau_pt, self.fs.four_r_sq):
                if out and G.points_equal(K, out[-1][1], p):
                    continue
                out.append((k, p))
        if not out:
            raise PlannerError("step 6(b): γ_j has no point at distance 2r from τ (impossible: it starts "
                               "farther and ends at τ)")
        return out

    def _joined(self, s_i, gamma: GPath, k, junction, mover, tau) -> GPath:
        """[s_i, junction] followed by γ_j from the junction (on piece k) to τ."""
        K = self.K
        pieces = [segment(K, s_i, junction)]
        pc = gamma.pieces[k]
        if not G.points_equal(K, junction, pc.end):
            pieces.append(tail_from(K, pc, junction))
        pieces.extend(gamma.pieces[k + 1:])
        return GPath(s_i, pieces, mover, tau)

    # ----- trace and counterexample ----------------------------------------------------------------------------
    def _record_start(self, it, tau, j):
        fs = self.fs
        assignment = []
        for a in sorted(self.assign):
            g = self.assign[a]
            p = self.path_cache[(a, g)]
            assignment.append({"agent": a, "goal": g, "path": self.trace_path(p), "length": p.length})
        return {"index": it, "remaining_starts": list(self.rem_starts), "remaining_goals": list(self.rem_goals),
                "filled_goals": list(fs.filled), "assignment": assignment,
                "assignment_cost": float(sum(x["length"] for x in assignment))}

    def _no_standalone_message(self, conflicts):
        some = ", ".join(f"goal {g} is within 2r of the path of agent {a[0]}" for g, a in list(conflicts.items())[:3])
        return ("no standalone goal (the paper's Theorem 5 fails on this input): for the optimal assignment every "
                f"goal is within 2r of another assigned path ({some})")

    def _state(self, conflicts):
        K = self.K
        return {"format": COUNTEREXAMPLE_FORMAT, "reason": "no standalone goal (Theorem 5)",
                "algorithm": self.algorithm, "kernel": K.name, "instance": self.inst.to_json(),
                "prefix_plan": self.plan().to_json(K),
                "remaining_starts": list(self.rem_starts), "remaining_goals": list(self.rem_goals),
                "filled_goals": list(self.fs.filled), "iteration": len(self.plan_moves),
                "assignment": [{"agent": a, "goal": g, "length": self.path_cache[(a, g)].length,
                                "path": _path_json(K, self.path_cache[(a, g)])} for a, g in sorted(self.assign.items())],
                "conflicts": [{"goal": g, "near_path_of_agent": a[0]} for g, a in sorted(conflicts.items())]}

    def plan(self) -> Plan:
        return Plan(moves=list(self.plan_moves), radius=self.K.num(self.inst.radius), kind="sequential",
                    algorithm=self.algorithm, kernel=self.K.name)

    def trace(self) -> dict:
        K = self.K
        return {"format": TRACE_FORMAT, "algorithm": self.algorithm, "kernel": K.name,
                "radius": K.to_json(K.num(self.inst.radius)),
                "paths": [_path_json(K, p) for p in self.trace_paths], "iterations": self.iterations,
                "assignment_certificates": self.certificates}


def _path_json(K, path: GPath) -> dict:
    pl = path.to_plan()
    one = Plan(moves=[Move(0, 0, pl)]).to_json(K)
    return one["moves"][0]["path"]


def plan(instance, algorithm: str = "relaxed", kernel: str = "exact", *, trace: bool = True,
         check: bool = True, progress: "bool | None" = None, raise_errors: bool = False,
         incremental: bool = True, margin: bool = True, engine=None) -> PlanResult:
    """Plan ``instance`` with ``algorithm`` ("relaxed" | "original" | "last-exit") deciding with ``kernel``.

    Returns a :class:`PlanResult`.  Requirements violated (``check``), no standalone goal (Theorem 5 false on the
    input) and a disconnected free space give ``solved=False`` with ``error`` (and, for the missing standalone
    goal, ``counterexample`` / ``counterexample_state``) — or raise :class:`RequirementViolation` /
    :class:`NoStandaloneGoal` / :class:`PlannerError` with ``raise_errors=True``.  Never a plan that was not
    produced by the algorithm to the end.  ``incremental=False`` recomputes every geodesic and re-solves the
    assignment at every iteration (the reference the incremental bookkeeping is tested and benchmarked against).
    ``margin`` (float kernel): keep :func:`float_margin` from every bound where the instance allows it (a run at
    r' that fails is repeated without it, and the result says so in ``float_margin``).  ``engine``: an entered
    ``amapf_verify.engines.Engine`` (``processes`` / ``dask``) on which large batches of geodesic columns run —
    the same plan and trace, byte for byte, as without it (None or ``local``: every column in this process)."""
    if algorithm not in ALGORITHMS:
        raise ValueError(f"unknown algorithm {algorithm!r} (choose from {', '.join(ALGORITHMS)})")
    K = get_kernel(kernel)
    t_start = time.perf_counter()
    if progress is None:  # a bar on a terminal, a line every few seconds in a log (amapf_verify.progress)
        progress = True
    planner = None
    t_req = 0.0
    margin_wanted, margin = margin, None
    try:
        if check:
            t0 = time.perf_counter()
            check_requirements(instance, algorithm)
            t_req = time.perf_counter() - t0
        planned, tolerance = instance, None
        if not K.exact and margin_wanted:  # the float planner keeps a margin from every bound where it can
            margin = float_margin(instance, algorithm, check=check)
            if margin["applied"]:
                planned = dataclasses.replace(instance, radius=margin["radius"])
                tolerance = margin["tolerance"]
        planner = _Planner(planned, algorithm, K.name, trace, progress and instance.m >= 50, incremental,
                           float_tolerance=tolerance, engine=engine)
        planner.phases["requirements"] = t_req
        try:
            planner.run()
        finally:
            planner._unship()  # the engine's workers drop the last graph version
    except PlannerError as exc:
        if margin is not None and margin["applied"] and not isinstance(exc, RequirementViolation):
            # the run at r' failed where the instance's own radius may not: plan without the margin, and say so
            res = plan(instance, algorithm, kernel, trace=trace, check=False, progress=progress,
                       raise_errors=raise_errors, incremental=incremental, margin=False, engine=engine)
            return dataclasses.replace(res, float_margin={
                "applied": False, "delta": margin["delta"],
                "reason": f"planning at r·(1 + {margin['delta']:.2g}) failed ({exc}); planned without a margin, "
                          "so its float plan may touch the bounds by rounding — plan it with the exact kernel"})
        if raise_errors:
            raise
        state = getattr(exc, "state", None)
        failure = ("requirements" if isinstance(exc, RequirementViolation) else
                   "no_standalone_goal" if isinstance(exc, NoStandaloneGoal) else "stuck")
        return PlanResult(False, None, None, None, planner.lower_bound if planner else None,
                          planner.steps if planner else {"5": 0, "6a": 0, "6b": 0},
                          time.perf_counter() - t_start, error=str(exc),
                          failure=failure,
                          counterexample=instance if state is not None else None, counterexample_state=state,
                          phases=planner.phases if planner else {}, kernel=K.name, algorithm=algorithm,
                          counters=planner.counters if planner else {})
    seconds = time.perf_counter() - t_start
    cost = float(sum(p.length for p in planner.moves))
    out_plan, out_trace = planner.plan(), planner.trace() if trace else None
    if margin is not None and margin["applied"]:  # planned at r', valid (with the margin) at the instance's r
        out_plan = dataclasses.replace(out_plan, radius=K.num(instance.radius))
        if out_trace is not None:
            out_trace["radius"] = K.to_json(K.num(instance.radius))
            out_trace["float_margin"] = {"planned_radius": get_kernel("exact").to_str(margin["radius"]),
                                         "delta": margin["delta"]}
    res = PlanResult(True, out_plan, out_trace, cost,
                     planner.lower_bound if planner.lower_bound is not None else 0.0, planner.steps, seconds,
                     phases=planner.phases, moves=planner.moves, kernel=K.name, algorithm=algorithm,
                     counters=planner.counters, float_margin=_margin_record(margin))
    res._radius = float(instance.radius)
    return res


def _margin_record(margin) -> "dict | None":
    """What a result says of the float margin (plain JSON)."""
    if margin is None:
        return None
    if not margin["applied"]:
        return {"applied": False, "delta": margin["delta"], "reason": margin["reason"]}
    return {"applied": True, "delta": margin["delta"],
            "planned_radius": get_kernel("exact").to_str(margin["radius"])}
