"""Does some optimal assignment have no standalone goal?  (The paper's Theorem 5 on one state, decided soundly.)

Input: the goals, the radius, and for every start i and goal j a geodesic ``paths[i][j]`` (path JSON as in plans:
``{"start", "pieces"}``; ``None`` when unreachable) with its length given either **exactly** (an exact-kernel
number — free space, where a geodesic is a segment and its length √(rational)) or as a **rigorous enclosure**
(an arb ball — lengths with arcs are transcendental).  The paths themselves are trusted as geodesics (in free
space they are the segments; with obstacles they come from the planner's tangent graph, see docs/proofs.md).

1. **Optimality bound.**  LP duals (u, v) of the assignment problem (scipy's HiGHS on float lengths) are made
   rigorously feasible: u_i is lowered until u_i + v_j ≤ lower(c_ij) for every pair, in rational arithmetic on
   the enclosures.  Then LB = Σu + Σv ≤ OPT, and an assignment π can be optimal only if
   Σ_i lower(c_iπ(i) − u_i − v_π(i)) ≤ upper(cost(σ)) − LB for the Hungarian assignment σ.
2. **Every optimal assignment.**  All perfect matchings passing that test are enumerated (depth-first, pruned by
   the partial reduced cost).  Among them the optimal ones are decided exactly when every length is exact (signs
   of sums of square roots, exact kernel); otherwise an assignment whose cost ball lies above another's is
   discarded, and ties that balls cannot separate stay *possibly optimal*.
3. **No standalone goal** (eq. 6): goal g, owned by agent a, is blocked when some other assigned path comes
   within 2r of it, |x − g|² < 4r² — decided exactly (exact kernel distances to segments and arcs).

Verdict: ``no-standalone-goal`` when some assignment that is certainly optimal has none, or when every possibly
optimal one has none (the optimum is among them); ``standalone`` when every (possibly) optimal assignment has one
(named); ``undecided`` otherwise (or when the candidates exceed the enumeration budget).
"""

from __future__ import annotations

from gmpy2 import mpq

from .. import geometry as G
from ..numbers import get_kernel

FORMAT = "amapf-verify-theorem5-check/1"
#: most candidate assignments enumerated before the verdict is "undecided"
MAX_CANDIDATES = 20000


def _q(x: float) -> mpq:
    return mpq(x)  # a double is a rational exactly


class PairCost:
    """The length of one geodesic: ``exact`` (kernel number) or None, and a rational enclosure [lo, hi]."""

    __slots__ = ("exact", "lo", "hi")

    def __init__(self, exact=None, ball=None):
        K = get_kernel("exact")
        self.exact = exact
        if exact is not None:
            lo, hi = K.interval(exact)
            self.lo, self.hi = _q(lo), _q(hi)
        else:
            lo, hi = ball.lower(), ball.upper()
            self.lo, self.hi = _arf(lo), _arf(hi)

    @property
    def mid(self) -> float:
        return float((self.lo + self.hi) / 2)


def _arf(a) -> mpq:
    m, e = (int(t) for t in a.mid().man_exp())
    return mpq(m * 2**e) if e >= 0 else mpq(m, 2 ** (-e))


def _pieces(K, path: dict):
    """Path JSON -> [Segment | Arc] (the geometry's pieces) with kernel numbers."""
    from ..model.plan import exact_pair

    cur = tuple(K.num(v) for v in exact_pair(path["start"], "path.start"))
    out = []
    for pc in path["pieces"]:
        if "line" in pc:
            nxt = tuple(K.num(v) for v in exact_pair(pc["line"], "line"))
            out.append(G.Segment(cur, nxt))
        else:
            a = pc["arc"]
            nxt = tuple(K.num(v) for v in exact_pair(a["to"], "arc.to"))
            centre = tuple(K.num(v) for v in exact_pair(a["center"], "arc.center"))
            out.append(G.Arc(centre, cur, nxt, bool(a["ccw"])))
        cur = nxt
    return out


def _sq_dist(K, p, pieces):
    best = None
    for pc in pieces:
        d = G.sq_dist_point_piece(K, p, pc)
        if best is None or K.cmp(d, best) < 0:
            best = d
    return best


def _duals(costs, m):
    """Float LP duals (u, v) of min Σ c_iπ(i): max Σu + Σv s.t. u_i + v_j ≤ c_ij (HiGHS)."""
    import numpy as np
    from scipy.optimize import linprog
    from scipy.sparse import coo_matrix

    rows, cols, rhs = [], [], []
    k = 0
    for i in range(m):
        for j in range(m):
            if costs[i][j] is None:
                continue
            rows += [k, k]
            cols += [i, m + j]
            rhs.append(costs[i][j].mid)
            k += 1
    A = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(k, 2 * m))
    res = linprog(-np.ones(2 * m), A_ub=A, b_ub=np.array(rhs), bounds=[(None, None)] * (2 * m), method="highs")
    if res.status != 0:
        return [0.0] * m, [0.0] * m
    return list(res.x[:m]), list(res.x[m:])


def examine(goals, radius, paths, costs, max_candidates: int = MAX_CANDIDATES) -> dict:
    """The verdict dict (see the module docstring).  ``costs[i][j]``: :class:`PairCost` or None (unreachable)."""
    import numpy as np
    from scipy.optimize import linear_sum_assignment

    K = get_kernel("exact")
    m = len(goals)
    gk = [(K.num(x), K.num(y)) for x, y in goals]
    four_r_sq = K.num(radius) * K.num(radius) * 4
    # 1. rigorous dual feasibility
    uf, vf = _duals(costs, m)
    u, v = [_q(x) for x in uf], [_q(x) for x in vf]
    for i in range(m):
        worst = min((costs[i][j].lo - u[i] - v[j] for j in range(m) if costs[i][j] is not None), default=mpq(0))
        if worst < 0:
            u[i] += worst
    lb = sum(u, mpq(0)) + sum(v, mpq(0))
    big = 1e300
    mat = np.array([[costs[i][j].mid if costs[i][j] is not None else big for j in range(m)] for i in range(m)])
    rows, cols = linear_sum_assignment(mat)
    if any(costs[i][j] is None for i, j in zip(rows, cols)):
        return {"format": FORMAT, "verdict": "undecided", "reason": "no assignment reaches every goal (the free "
                "space is disconnected)", "assignments": []}
    sigma = [int(c) for c in cols]
    gap = sum((costs[i][sigma[i]].hi for i in range(m)), mpq(0)) - lb
    red = [[(costs[i][j].lo - u[i] - v[j]) if costs[i][j] is not None else None for j in range(m)] for i in range(m)]
    # 2. every assignment that can be optimal
    cands: list[list[int]] = []
    used = [False] * m
    cur: list[int] = []
    overflow = False

    def dfs(i, partial):
        nonlocal overflow
        if overflow:
            return
        if i == m:
            cands.append(list(cur))
            if len(cands) > max_candidates:
                overflow = True
            return
        for j in range(m):
            r = red[i][j]
            if used[j] or r is None or partial + r > gap:
                continue
            used[j] = True
            cur.append(j)
            dfs(i + 1, partial + r)
            cur.pop()
            used[j] = False

    dfs(0, mpq(0))
    base = {"format": FORMAT, "agents": m, "lower_bound": float(lb), "gap_upper": float(gap),
            "hungarian": sigma, "candidates": len(cands)}
    if overflow:
        return base | {"verdict": "undecided", "reason": f"more than {max_candidates} candidate optimal assignments",
                       "assignments": []}
    all_exact = all(costs[i][pi[i]].exact is not None for pi in cands for i in range(m))
    if all_exact:
        tot = [sum((costs[i][pi[i]].exact for i in range(1, m)), costs[0][pi[0]].exact) for pi in cands]
        best = tot[0]
        for t in tot[1:]:
            if K.cmp(t, best) < 0:
                best = t
        status = ["certain" if K.cmp(t, best) == 0 else None for t in tot]
    else:
        lo = [sum((costs[i][pi[i]].lo for i in range(m)), mpq(0)) for pi in cands]
        hi = [sum((costs[i][pi[i]].hi for i in range(m)), mpq(0)) for pi in cands]
        mh = min(hi)
        possible = [k for k in range(len(cands)) if lo[k] <= mh]
        status = [None] * len(cands)
        for k in possible:
            status[k] = "certain" if len(possible) == 1 else "possible"
    # 3. standalone goals of each (possibly) optimal assignment, exactly
    piece_cache: dict = {}
    block_cache: dict = {}

    def blocked_by(g, b, j):
        key = (g, b, j)
        if key not in block_cache:
            if (b, j) not in piece_cache:
                piece_cache[(b, j)] = _pieces(K, paths[b][j])
            d = _sq_dist(K, gk[g], piece_cache[(b, j)])
            block_cache[key] = K.cmp(d, four_r_sq) < 0
        return block_cache[key]

    out = []
    for k, pi in enumerate(cands):
        if status[k] is None:
            continue
        owner = {pi[a]: a for a in range(m)}
        blockers = {}
        standalone = []
        for g in range(m):
            who = next((b for b in range(m) if b != owner[g] and blocked_by(g, b, pi[b])), None)
            if who is None:
                standalone.append(g)
            else:
                blockers[g] = who
        cost = (K.to_str(sum((costs[i][pi[i]].exact for i in range(1, m)), costs[0][pi[0]].exact))
                if all_exact else None)
        out.append({"assignment": pi, "optimal": status[k], "cost": cost,
                    "cost_interval": [float(sum((costs[i][pi[i]].lo for i in range(m)), mpq(0))),
                                      float(sum((costs[i][pi[i]].hi for i in range(m)), mpq(0)))],
                    "standalone_goals": standalone,
                    "blocked": [{"goal": g, "by_path_of_agent": b} for g, b in sorted(blockers.items())]})
    certain = [a for a in out if a["optimal"] == "certain"]
    none_certain = [a for a in certain if not a["standalone_goals"]]
    if none_certain:
        verdict, why = "no-standalone-goal", ("an assignment certified optimal has no standalone goal: every goal is "
                                               "within 2r of another assigned path")
    elif all(not a["standalone_goals"] for a in out):
        verdict, why = "no-standalone-goal", ("every possibly optimal assignment has no standalone goal (the optimum "
                                               "is one of them)")
    elif all(a["standalone_goals"] for a in out):
        verdict, why = "standalone", "every (possibly) optimal assignment has a standalone goal"
    else:
        verdict, why = "undecided", ("ties the enclosures cannot separate: some possibly optimal assignments have a "
                                     "standalone goal and some have none")
    return base | {"verdict": verdict, "reason": why, "exact_lengths": all_exact, "optimal_assignments": len(out),
                   "assignments": out}


def segment_costs(instance):
    """Free space (no obstacles; a bounds box is convex, so segments stay in it): every geodesic is the segment,
    its length √(|s − g|²) exactly.  Returns (paths, costs)."""
    K = get_kernel("exact")
    paths, costs = [], []
    for s in instance.starts:
        prow, crow = [], []
        for g in instance.goals:
            prow.append({"start": [K.to_json(K.num(s[0])), K.to_json(K.num(s[1]))],
                         "pieces": [{"line": [K.to_json(K.num(g[0])), K.to_json(K.num(g[1]))]}]})
            d2 = G.squared_distance(K, (K.num(s[0]), K.num(s[1])), (K.num(g[0]), K.num(g[1])))
            crow.append(PairCost(exact=K.sqrt(d2)))
        paths.append(prow)
        costs.append(crow)
    return paths, costs


def is_free_space(instance) -> bool:
    return not instance.obstacles


def check_free_space(instance) -> dict:
    """:func:`examine` on an obstacle-free instance (every length exact)."""
    paths, costs = segment_costs(instance)
    return examine(instance.goals, instance.radius, paths, costs)


def summary_line(res: dict) -> str:
    v = res["verdict"]
    if v == "no-standalone-goal":
        a = next((x for x in res["assignments"] if not x["standalone_goals"]), None)
        blk = ", ".join(f"goal {b['goal']} ← path of agent {b['by_path_of_agent']}" for b in a["blocked"][:4])
        return f"no standalone goal ({res['reason']}); assignment {a['assignment']}: {blk}"
    if v == "standalone":
        names = "; ".join(f"{a['assignment']}: goal {a['standalone_goals'][0]}" for a in res["assignments"][:4])
        return f"a standalone goal for every optimal assignment ({res['optimal_assignments']}): {names}"
    return f"undecided: {res['reason']}"
