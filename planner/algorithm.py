"""The two AMAPF-LA algorithms of the paper (section 4): ``original`` (4.1, Solovey et al.) and ``relaxed`` (4.2).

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
   point of γ_j at distance 2r from τ is computed — Lemma 3 says there is one — and the last is taken).

τ is then filled (B_2r(τ) leaves F).  After step 5 nothing is recomputed (τ was standalone, so the other paths
stay in F and the rest of Γ stays optimal); after step 6 only the goals whose geodesic to some start may meet a
newly filled disc are recomputed (the ellipse test: a path within 2r of τ is at least |s − τ| + |τ − g| − 4r
long), then the assignment is solved again.
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import linear_sum_assignment

from amapf_verify import geometry as G
from amapf_verify.model import Move, Plan
from amapf_verify.numbers import get_kernel

from .freespace import FreeSpace
from .geodesics import EdgeRejected, SegmentCandidates, TangentGraph
from .paths import GPath, Seg

ALGORITHMS = ("relaxed", "original")
#: separation requirement (in units of r) of each algorithm; clearance is √5 r for both
SEPARATION = {"original": "4", "relaxed": "2*sqrt(3)"}
CLEARANCE = "sqrt(5)"
TRACE_FORMAT = "amapf-verify-trace/1"
COUNTEREXAMPLE_FORMAT = "amapf-verify-counterexample/1"


class PlannerError(Exception):
    """The planner cannot proceed (exit code 1)."""


class RequirementViolation(PlannerError):
    """The instance violates the algorithm's separation/clearance requirements; ``violations`` says which."""

    def __init__(self, message, violations=()):
        super().__init__(message)
        self.violations = list(violations)


class NoStandaloneGoal(PlannerError):
    """No goal is standalone for the optimal assignment — the paper's Theorem 5 fails on this input.
    ``state`` is the full state (counterexample JSON)."""

    def __init__(self, message, state, planner=None):
        super().__init__(message)
        self.state = state
        self.planner = planner  # the planner at that state (its F, lengths and geodesics), for certification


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
    kernel: str = "exact"
    algorithm: str = "relaxed"

    @property
    def cost_bound_ok(self) -> "bool | None":
        """cost ≤ lower_bound + 4 m r (Theorem 6), None when unsolved."""
        if not self.solved:
            return None
        return self.cost <= self.lower_bound + 4 * len(self.moves) * self._radius + 1e-9 * max(1.0, self.cost)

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


class _Planner:
    def __init__(self, instance, algorithm, kernel, record_trace, progress, incremental=True):
        self.incremental = incremental
        self.inst = instance
        self.algorithm = algorithm
        self.K = K = get_kernel(kernel)
        self.fs = FreeSpace(K, instance)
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
        self.D = np.full((m, m), np.inf)
        self.exact = np.zeros((m, m), dtype=bool)  # D[s, g] is the current true length (else a lower bound)
        self.stale = None  # None: never computed; else filled goals not yet accounted for in D
        self.graph = None
        self.candidates = None
        self.point_cache = {}  # exact tangent points, shared by every graph version
        self.graph_filled = -1
        self.banned = set()
        self.path_cache = {}  # (agent, goal) -> GPath valid for the current D entry
        self.col_tree = {}  # goal -> (graph, shortest-path tree) its D column was computed from
        self.assign = None  # agent -> goal
        self.moves = []
        self.plan_moves = []
        self.steps = {"5": 0, "6a": 0, "6b": 0}
        self.phases = {"geodesics": 0.0, "assignment": 0.0, "standalone_blocker": 0.0, "constructions": 0.0}
        self.trace_paths = []
        self.iterations = []
        self.lower_bound = None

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
            if self.candidates is None or not self.incremental:
                self.candidates = SegmentCandidates(self.fs)
            self.graph = TangentGraph(self.fs, self.rem_starts, self.rem_goals, frozenset(self.banned),
                                      self.candidates, self.point_cache)
            self.graph_filled = len(self.fs.filled)
        return self.graph

    # ----- steps 1–2 -----------------------------------------------------------------------------------------
    def refresh_lengths(self):
        """Step 1, lazily: find the pairs whose geodesic a newly filled disc may have changed and mark their D
        entries as lower bounds only (F shrank, so the old length is a lower bound of the new one); the first
        time (and after a banned edge) every column is computed."""
        t0 = time.perf_counter()
        S, T = self.rem_starts, self.rem_goals
        if self.stale is None:
            self.col_tree = {}
            self.stale = []
            self.compute_columns(list(T))
            return
        if self.stale:
            centres = self.goals_f[self.stale]
            sf, gf = self.starts_f[S], self.goals_f[T]
            S_arr = np.asarray(S)
            hit_keys = {}  # graph → its edges that may meet a new disc
            for c, goal in enumerate(T):
                tree = self.col_tree.get(goal)
                if tree is not None:
                    # the stored shortest-path tree: does the path of some start come near a new disc?
                    graph, pred = tree
                    if id(graph) not in hit_keys:
                        hit_keys[id(graph)] = (graph.edges_meeting(centres),
                                               [graph.starts.index(s_) for s_ in S])
                    keys, rows = hit_keys[id(graph)]
                    hit = graph.tree_meets(pred, rows, keys)
                else:
                    # no tree kept: the ellipse test (a path within 2r of τ is ≥ |s − τ| + |τ − g| − 4r long)
                    hit = np.zeros(len(S), dtype=bool)
                    for tf in centres:
                        ell = np.hypot(*(sf - tf).T) + np.hypot(*(gf[c] - tf)) - 4 * self.rf - self.fs.margin
                        hit |= self.D[S_arr, goal] >= ell
                for s_ in S_arr[hit]:
                    self.exact[s_, goal] = False
                    self.path_cache.pop((int(s_), goal), None)
        self.stale = []
        self.phases["geodesics"] += time.perf_counter() - t0

    def compute_columns(self, goals):
        """True geodesic lengths from every remaining start to these goals (Dijkstra in the current graph)."""
        if not goals:
            return
        t0 = time.perf_counter()
        S = self.rem_starts
        g = self._graph()
        rows = [g.starts.index(s) for s in S]
        cols = [g.goals.index(goal) for goal in goals]
        lengths = g.lengths(rows, cols)
        for k, goal in enumerate(goals):
            self.D[S, goal] = lengths[:, k]
            self.exact[S, goal] = True
            for s in S:
                self.path_cache.pop((s, goal), None)
            pred = g.tree(cols[k])
            if pred is None:
                self.col_tree.pop(goal, None)
            else:
                self.col_tree[goal] = (g, pred)
        self.phases["geodesics"] += time.perf_counter() - t0

    def solve_assignment(self):
        """Step 2: min-sum assignment on the current lengths, and the exact paths of the assigned pairs.

        Entries marked inexact are lower bounds; an assignment that uses only exact entries is optimal for the
        true lengths (its cost is exact, every other assignment costs at least its lower bound), so the columns
        of inexact chosen pairs are computed and the assignment solved again until none is chosen."""
        self.refresh_lengths()
        while True:
            t0 = time.perf_counter()
            S, T = self.rem_starts, self.rem_goals
            sub = self.D[np.ix_(S, T)]
            finite = np.isfinite(sub)
            big = (np.max(sub[finite]) if finite.any() else 1.0) * 10 * len(S) + 1.0
            rows, cols = linear_sum_assignment(np.where(finite, sub, big))
            self.phases["assignment"] += time.perf_counter() - t0
            inexact = sorted({T[c] for r, c in zip(rows, cols) if not self.exact[S[r], T[c]]})
            if inexact:
                self.compute_columns(inexact)
                continue
            if not finite[rows, cols].all():
                bad = [S[r] for r, c in zip(rows, cols) if not finite[r, c]]
                raise PlannerError(f"no path in the free space for agent(s) {bad[:5]}: the free space is "
                                   "disconnected for this assignment")
            assign = {S[r]: T[c] for r, c in zip(rows, cols)}
            t0 = time.perf_counter()
            try:
                for a, g in assign.items():
                    self.path_for(a, g)
            except EdgeRejected as exc:
                self.banned.add(exc.key)
                self.graph = None
                self.stale = None  # the graph changed: recompute every remaining pair
                self.path_cache.clear()
                self.phases["geodesics"] += time.perf_counter() - t0
                self.refresh_lengths()
                continue
            self.phases["geodesics"] += time.perf_counter() - t0
            self.assign = assign
            return

    def path_for(self, agent, goal) -> GPath:
        key = (agent, goal)
        path = self.path_cache.get(key)
        if path is None:
            g = self._graph()
            s_row = g.starts.index(agent)
            g_col = g.goals.index(goal)
            seq = g.node_sequence(s_row, g_col, self.D[agent, goal])
            path = g.exact_path(seq, agent, goal)
            self.path_cache[key] = path
        return path

    # ----- step 3 ----------------------------------------------------------------------------------------------
    def standalone_goal(self):
        """Eq. 6: the smallest goal τ such that |x − τ| ≥ 2r for every x on every other assigned path."""
        K, fs = self.K, self.fs
        agents = sorted(self.assign)
        paths = [self.path_cache[(a, self.assign[a])] for a in agents]
        goals = sorted(self.assign.values())
        M = np.stack([p.float_distance(self.goals_f, key="goals") for p in paths])  # paths × all goals
        two_r, margin = 2 * self.rf, fs.margin
        owner = {g: a for a, g in self.assign.items()}
        conflicts = {}
        for g in goals:
            col = M[:, g]
            own = agents.index(owner[g])
            near = [k for k in np.nonzero(col < two_r + margin)[0] if k != own]
            if any(col[k] < two_r - margin for k in near):
                conflicts[g] = [agents[k] for k in near if col[k] < two_r - margin][:1]
                continue
            bad = None
            for k in near:
                for pc in paths[k].pieces:
                    if G.compare_sq(K, pc.sq_dist_point(K, fs.goals[g]), fs.four_r_sq) < 0:
                        bad = agents[k]
                        break
                if bad is not None:
                    break
            if bad is None:
                return g, owner[g]
            conflicts[g] = [bad]
        return None, conflicts

    # ----- step 4 ----------------------------------------------------------------------------------------------
    def last_exit(self, path: GPath, c):
        """Where the path leaves the open disc |x − c| < 2r for the last time: (piece index, position, point), or
        None if it never enters.  A leave at position 0 of a piece is the previous piece's leave at its end
        (geodesics are C¹), so only leaves at positive positions count."""
        K, fs = self.K, self.fs
        for k in range(len(path.pieces) - 1, -1, -1):
            pc = path.pieces[k]
            leaves = [(t, p) for t, p, kind in pc.crossings(K, c, fs.four_r_sq) if kind == "leave" and K.sign(t) > 0]
            if leaves:
                t, p = leaves[-1]
                return k, t, p
        return None

    def last_blocker(self, j, path: GPath):
        """Eq. 7/8 over all remaining starts including s_j: (blocker, exit, ties, candidates)."""
        K, fs = self.K, self.fs
        S = self.rem_starts
        d = path.float_distance(self.starts_f[S])
        cands = [S[k] for k in np.nonzero(d < 2 * self.rf + fs.margin)[0]]
        if j not in cands:
            cands.append(j)
        exits = {}
        for i in cands:
            e = self.last_exit(path, self.starts[i])
            if e is not None:
                exits[i] = e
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
        from .components import check_balanced  # (components imports this module's PlannerError)

        K, fs = self.K, self.fs
        r = fs.r
        it = 0
        check_balanced(self._graph())  # every component of F holds as many goals as starts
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
            lemma2 = lemma3 = lemma4 = None
            junction = junction_piece = None
            if blocker is None or blocker == j:
                branch, mover, move_path = "5", j, gamma
                blocker_out = None
            else:
                mover = blocker
                blocker_out = blocker
                k, t, x = exit_
                s_i = self.starts[blocker]
                if self.algorithm == "original" or G.compare_sq(K, G.squared_distance(K, x, tau_pt),
                                                                fs.four_r_sq) >= 0:
                    branch = "6a"
                    junction, junction_piece = x, k
                    lemma2 = {"A": x, "B": s_i}
                else:
                    branch = "6b"
                    crossings = self._points_at_2r(gamma, tau_pt)
                    junction_piece, junction = crossings[-1]
                    tail = gamma.pieces[junction_piece:]
                    single = len(tail) == 1 and isinstance(tail[0], Seg)
                    lemma3 = {"crossings": len(crossings),
                              "final_segment": [junction, tau_pt] if single else None,
                              "holds": len(crossings) == 1 and single}
                    lemma4 = {"A": tau_pt, "B": junction, "C": s_i}
                move_path = self._joined(s_i, gamma, junction_piece, junction, mover, tau)
            self.steps[branch] += 1
            standing = [self.starts[a] for a in self.rem_starts if a != mover] + [fs.goals[g] for g in fs.filled]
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
                    "standing": [self.jpt(p) for p in standing],
                })
                self.iterations.append(rec)
            # bookkeeping: τ filled, the mover's start and τ leave the sets
            self.rem_starts.remove(mover)
            self.rem_goals.remove(tau)
            fs.fill(tau)
            self.stale.append(tau)
            if not self.incremental:  # reference mode: recompute every pair, re-solve every iteration
                self.assign, self.stale, self.graph = None, None, None
                self.path_cache.clear()
            elif branch == "5":
                del self.assign[j]  # the rest of Γ stays valid and optimal
            else:
                self.assign = None
            self.phases["constructions"] += time.perf_counter() - t0
            it += 1
            if self.progress:
                print(f"\r  planned {it}/{self.m} moves", end="", file=sys.stderr, flush=True)
        if self.progress:
            print(file=sys.stderr)

    def _points_at_2r(self, gamma: GPath, tau_pt):
        """Every point of γ_j at distance exactly 2r from τ (Lemma 3's crossings), in order along γ_j, a point
        shared by two consecutive pieces counted once: [(piece index, point)]."""
        K = self.K
        out = []
        for k, pc in enumerate(gamma.pieces):
            for p in pc.points_at_distance(K, tau_pt, self.fs.four_r_sq):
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
        pieces = [Seg(K, s_i, junction)]
        pc = gamma.pieces[k]
        if not G.points_equal(K, junction, pc.end):
            pieces.append(pc.tail_from(K, junction))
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
                "paths": [_path_json(K, p) for p in self.trace_paths], "iterations": self.iterations}


def _path_json(K, path: GPath) -> dict:
    pl = path.to_plan()
    one = Plan(moves=[Move(0, 0, pl)]).to_json(K)
    return one["moves"][0]["path"]


def plan(instance, algorithm: str = "relaxed", kernel: str = "exact", *, trace: bool = True,
         check: bool = True, progress: "bool | None" = None, raise_errors: bool = False,
         incremental: bool = True) -> PlanResult:
    """Plan ``instance`` with the paper's ``algorithm`` ("relaxed" | "original") deciding with ``kernel``.

    Returns a :class:`PlanResult`.  Requirements violated (``check``), no standalone goal (Theorem 5 false on the
    input) and a disconnected free space give ``solved=False`` with ``error`` (and, for the missing standalone
    goal, ``counterexample`` / ``counterexample_state``) — or raise :class:`RequirementViolation` /
    :class:`NoStandaloneGoal` / :class:`PlannerError` with ``raise_errors=True``.  Never a plan that was not
    produced by the algorithm to the end.  ``incremental=False`` recomputes every geodesic and re-solves the
    assignment at every iteration (the reference the incremental bookkeeping is tested and benchmarked against)."""
    if algorithm not in ALGORITHMS:
        raise ValueError(f"unknown algorithm {algorithm!r} (choose from {', '.join(ALGORITHMS)})")
    K = get_kernel(kernel)
    t_start = time.perf_counter()
    if progress is None:
        progress = sys.stderr.isatty()
    planner = None
    t_req = 0.0
    try:
        if check:
            t0 = time.perf_counter()
            check_requirements(instance, algorithm)
            t_req = time.perf_counter() - t0
        planner = _Planner(instance, algorithm, K.name, trace, progress and instance.m >= 50, incremental)
        planner.phases["requirements"] = t_req
        planner.run()
    except PlannerError as exc:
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
                          phases=planner.phases if planner else {}, kernel=K.name, algorithm=algorithm)
    seconds = time.perf_counter() - t_start
    cost = float(sum(p.length for p in planner.moves))
    res = PlanResult(True, planner.plan(), planner.trace() if trace else None, cost,
                     planner.lower_bound if planner.lower_bound is not None else 0.0, planner.steps, seconds,
                     phases=planner.phases, moves=planner.moves, kernel=K.name, algorithm=algorithm)
    res._radius = float(instance.radius)
    return res
