"""Optimality certificate of an assignment (shared contract 3): LP duals checked against rigorous length bounds.

The claim: the assignment σ of starts S to goals T, with the recorded paths of lengths ℓ_i, is a min-sum
assignment for the geodesic lengths g_ij of F.  The certificate is a pair of dual vectors (u over S, v over T)
and, for some pairs, a lower bound b_ij of g_ij attested by the planner (its Dijkstra length or limit, lowered by
a margin).  Checked here, trusting nothing else:

1. **feasibility**: u_i + v_j ≤ lower_ij for *every* pair, where lower_ij = max(|s_i − g_j|, b_ij) — the
   Euclidean distance is a lower bound of every path; decided exactly (squares of rationals) wherever the float
   filter's error bound does not already decide it;
2. **gap**: Σ ℓ_i − Σ (u_i + v_σ(i)) enclosed in an arb ball (arcs make ℓ transcendental).  By LP duality every
   assignment τ costs Σ g_iτ(i) ≥ Σ u + Σ v, so σ's paths are within gap⁺ (the ball's upper end) of optimal;
3. **ties**: a pair (i, j ≠ σ(i)) with reduced cost lower_ij − u_i − v_j certainly above gap⁺ cannot be used by
   an assignment as cheap as σ.  The remaining *near-tight* pairs, as edges σ(i) → j between goals, must form no
   cycle (an assignment τ ≠ σ differs from σ by cycles of such edges): then σ is the unique optimum.  A cycle is a
   tie the bounds cannot separate — reported, verdict "undecided", never "optimal".

The Euclidean part is a proof; the attested bounds b_ij are the planner's word about geodesics, which this module
cannot recompute — the report counts how many pairs lean on them.  Never imports ``planner``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from ..errors import MalformedInput
from ..model.plan import path_length_ball
from ..numbers.arb import to_arb

#: float filter: a comparison is decided in doubles only when it is farther from its bound than this, relative to
#: the magnitudes involved (1 + |u_i| + |v_j| + the instance's coordinate scale).  Every input is rounded once
#: (relative error 2⁻⁵³) and each result takes at most a handful of further roundings, so the float error is below
#: 10·2⁻⁵³ ≈ 1.1e-15 of that magnitude; 1e-12 leaves three orders of magnitude.
FLOAT_FILTER = 1e-12


@dataclass
class OptimalityReport:
    """``verdict``: "optimal" (unique min-sum assignment, proved), "undecided" (duals valid, but a tie the bounds
    cannot separate), or "rejected" (the certificate is wrong: a dual inequality fails)."""

    verdict: str
    pairs: int = 0
    decided_exactly: int = 0
    attested_bounds_used: int = 0
    gap: tuple = (None, None)  # floats enclosing Σℓ − Σ(u + v): (lower, upper), rounded outwards
    violations: list = field(default_factory=list)  # [(agent, goal)] where u + v > lower bound
    ties: list = field(default_factory=list)  # [(agent, goal)] near-tight pairs on a cycle

    def to_json(self) -> dict:
        return {"verdict": self.verdict, "pairs": self.pairs, "decided_exactly": self.decided_exactly,
                "attested_bounds_used": self.attested_bounds_used, "gap": list(self.gap),
                "violations": [list(p) for p in self.violations[:20]], "ties": [list(p) for p in self.ties[:20]]}


def _bound(b):
    """An attested lower bound: a rational, or "inf" — the planner found no path (another component of F)."""
    return math.inf if b == "inf" else Fraction(str(b))


def _q(x) -> Fraction:
    return Fraction(int(x.numerator), int(x.denominator))


def _float_up(b) -> float:
    import flint  # noqa: F401

    return math.nextafter(float(b.upper()), math.inf)


def _float_down(b) -> float:
    return math.nextafter(float(b.lower()), -math.inf)


def check_assignment(starts, goals, assignment: dict, lengths: dict, u: dict, v: dict,
                     attested: "dict | None" = None) -> OptimalityReport:
    """Check the certificate of ``assignment`` {agent: goal} over the agents of ``u`` and the goals of ``v``.

    ``starts`` / ``goals``: the instance's points as exact rationals; ``lengths`` {agent: arb ball of ℓ};
    ``u`` {agent: Fraction}, ``v`` {goal: Fraction}; ``attested`` {(agent, goal): Fraction or math.inf} lower
    bounds."""
    import flint

    attested = attested or {}
    A = sorted(u)
    T = sorted(v)
    if sorted(assignment) != A or sorted(assignment.values()) != T:
        raise ValueError("the assignment must match the certificate's agents and goals one to one")
    n, k = len(A), len(T)
    col = {g: c for c, g in enumerate(T)}
    row = {a: r for r, a in enumerate(A)}
    rep = OptimalityReport(verdict="optimal", pairs=n * k)
    # ----- 1. feasibility: float filter, exact fallback ------------------------------------------------------
    S = np.array([[float(p[0]), float(p[1])] for p in (starts[a] for a in A)]).reshape(-1, 2)
    G = np.array([[float(p[0]), float(p[1])] for p in (goals[g] for g in T)]).reshape(-1, 2)
    uf = np.array([float(u[a]) for a in A])
    vf = np.array([float(v[g]) for g in T])
    scale = 1.0 + max([0.0] + [abs(c) for c in np.concatenate([S.ravel(), G.ravel()])])
    lower = np.hypot(*(S[:, None, :] - G[None, :, :]).transpose(2, 0, 1)).reshape(n, k)
    has_att = np.zeros((n, k), dtype=bool)
    for (a, g), b in attested.items():
        if a in row and g in col:
            i, j = row[a], col[g]
            if float(b) > lower[i, j]:
                lower[i, j] = float(b)
                has_att[i, j] = True
    s = uf[:, None] + vf[None, :]
    err = FLOAT_FILTER * (1.0 + np.abs(uf)[:, None] + np.abs(vf)[None, :] + scale)
    unsure = np.abs(lower - s) <= err
    for i, j in zip(*np.nonzero(unsure)):
        rep.decided_exactly += 1
        a, g = A[i], T[j]
        total = u[a] + v[g]
        ok = total <= 0 or total * total <= (Fraction(starts[a][0]) - goals[g][0]) ** 2 + \
            (Fraction(starts[a][1]) - goals[g][1]) ** 2
        if not ok and (a, g) in attested:
            ok = total <= attested[(a, g)]
        if ok:
            s[i, j] = -np.inf  # decided feasible
        else:
            rep.violations.append((a, g))
    bad = (s > lower + err) & ~unsure
    rep.violations += [(A[i], T[j]) for i, j in zip(*np.nonzero(bad))]
    # a pair leans on an attested bound when the Euclidean distance alone would not do
    euclid = np.hypot(*(S[:, None, :] - G[None, :, :]).transpose(2, 0, 1)).reshape(n, k)
    rep.attested_bounds_used = int(np.count_nonzero(has_att & (uf[:, None] + vf[None, :] > euclid - err)))
    if rep.violations:
        rep.violations.sort()
        rep.verdict = "rejected"
        return rep
    # ----- 2. gap -------------------------------------------------------------------------------------------
    total = flint.arb(0)
    for a in A:
        total += lengths[a] - to_arb(u[a]) - to_arb(v[assignment[a]])
    rep.gap = (_float_down(total), _float_up(total))
    # ----- 3. near-tight pairs must not close a cycle -----------------------------------------------------------
    gap_hi = rep.gap[1]
    r = lower - (uf[:, None] + vf[None, :])
    near = r - err <= gap_hi
    sig = np.array([col[assignment[a]] for a in A], dtype=np.int64)
    near[np.arange(n), sig] = False
    ii, jj = np.nonzero(near)
    if len(ii):
        from scipy.sparse import csr_matrix
        from scipy.sparse.csgraph import connected_components

        graph = csr_matrix((np.ones(len(ii)), (sig[ii], jj)), shape=(k, k))
        _, labels = connected_components(graph, directed=True, connection="strong")
        sizes = np.bincount(labels)
        on_cycle = sizes[labels[sig[ii]]] > 1
        on_cycle &= labels[sig[ii]] == labels[jj]
        if on_cycle.any():
            rep.verdict = "undecided"
            rep.ties = sorted((A[i], T[j]) for i, j in zip(ii[on_cycle], jj[on_cycle]))
    return rep


def check_trace_certificates(instance, trace) -> dict:
    """Every iteration's assignment in a planner trace against its recorded certificate (trace format in
    docs/formats.md).  Each certificate is checked once, at the first iteration that uses it; a later iteration
    may use it only with a sub-assignment (agents that reached their goals removed — the duals stay valid for the
    rest, the gap can only shrink).  Returns {"certified", "undecided", "rejected", "problems", "reports"}."""
    certs = trace.get("assignment_certificates")
    if certs is None:
        return {"certified": 0, "undecided": 0, "rejected": 0, "problems": [], "reports": [], "absent": True}
    if not isinstance(certs, list):
        raise MalformedInput("'assignment_certificates' must be a list", "trace")
    starts = [(_q(x), _q(y)) for x, y in instance.starts]
    goals = [(_q(x), _q(y)) for x, y in instance.goals]
    paths = trace.get("paths") or []
    out = {"certified": 0, "undecided": 0, "rejected": 0, "problems": [], "reports": []}
    first = {}  # certificate index -> (report, its assignment)
    balls = {}  # path index -> arb enclosure of its length (most paths serve several certificates)
    for it_index, it in enumerate(trace.get("iterations") or []):
        w = f"trace: iterations[{it_index}]"
        c = it.get("assignment_certificate")
        if not isinstance(c, int) or not 0 <= c < len(certs):
            out["problems"].append({"iteration": it_index, "message": "no assignment certificate"})
            continue
        assign = {int(e["agent"]): int(e["goal"]) for e in it.get("assignment") or []}
        if c in first:
            rep, full = first[c]
            if any(full.get(a) != g for a, g in assign.items()):
                out["problems"].append({"iteration": it_index, "message": f"the assignment is not the one "
                                        f"certificate {c} certifies"})
                continue
        else:
            cert = certs[c]
            wc = f"trace: assignment_certificates[{c}]"
            try:
                u = {int(a): Fraction(str(x)) for a, x in zip(cert["agents"], cert["u"])}
                v = {int(g): Fraction(str(x)) for g, x in zip(cert["goals"], cert["v"])}
                att = {(int(a), int(g)): _bound(b) for a, g, b in cert.get("lower_bounds", [])}
            except (KeyError, TypeError, ValueError, ZeroDivisionError) as exc:
                raise MalformedInput(f"unreadable certificate ({exc})", wc) from None
            if sorted(assign) != sorted(u) or sorted(assign.values()) != sorted(v):
                out["problems"].append({"iteration": it_index, "message": f"certificate {c} is not over this "
                                        "iteration's assignment"})
                continue
            lengths = {}
            for e in it.get("assignment") or []:
                p = e.get("path")
                if not isinstance(p, int) or not 0 <= p < len(paths):
                    raise MalformedInput("assignment path index out of range", w)
                if p not in balls:
                    balls[p] = path_length_ball(paths[p])
                lengths[int(e["agent"])] = balls[p]
            rep = check_assignment(starts, goals, assign, lengths, u, v, att)
            first[c] = (rep, dict(assign))
            out[{"optimal": "certified", "undecided": "undecided", "rejected": "rejected"}[rep.verdict]] += 1
            out["reports"].append(dict(rep.to_json(), certificate=c, iteration=it_index))
    return out
