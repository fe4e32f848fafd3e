"""Theorem 5 with filled goals, reachability (docs/proofs.md, "With filled goals"): does the relaxed planner reach
a state with no standalone goal from an *initial* instance at a separation in (4/√3, 2471/1000]?

    nice -n 10 .venv/bin/python bench/search_theorem5_reach.py [--sep 12/5] [--extra 0,2,4] [--budget N] [--seed S]
        [--tangent 3] [--back 1.5] [--near | --mirror] [--out FILE]

Around the two-disc state (``proofs.theorem5.two_disc_state``: A, B wrap the filled goals o_1, o_2; the script
first checks it exactly with ``check_state``) the two agents that fill o_1, o_2 get real starts and ``extra`` more
agents (start and goal each) are added, placed at random in a box round the design (``--near``: the fillers
within 2r of [s_A, o_1], [s_B, o_2]; ``--mirror``: B's side the exact mirror image of A's, with an extra start
X_A within 2r of [s_A, e_A], e_A an extra goal).  Goals are ordered o_1, o_2, extras, t_A, t_B: the planner
fills the smallest standalone goal index first, so t_A, t_B go last.  All points are kept σ-separated (floats
with a margin; an exact validation before any claim).

Why this target is enough: in the two-disc state the identity is the only optimal assignment (certified), so a
run that ever has exactly s_A, s_B and t_A, t_B left, with the extras' filled goals clear of the two paths,
stops there with no standalone goal, whatever moves came before (other filled discs make a different state,
which ``plan --allow-below-bound`` checks on its own).
And why it is hard: after a step-5 move the planner keeps Γ minus the mover, whose paths avoid the new disc, so
a path wrapping o_1 appears only in a step-6 augmentation after o_1 is filled.

Each candidate is planned by the relaxed planner (float kernel, requirements unchecked, as
``plan --allow-below-bound``).  Score (lower is better): 10 × the reach distance (min over iterations of
|remaining starts Δ {s_A, s_B}| + |remaining goals Δ {t_A, t_B}|) − 3 × the wrap milestones reached (A assigned t_A
with o_1 filled; B assigned t_B with o_2 filled) + the search's ``theorem5`` margin (min over iterations of the
best standalone slack, capped at 5).  A (1+1) evolution strategy with restarts (numpy default_rng(seed)) moves
the free points.  A float hit is only a lead: it must be re-planned with the exact kernel and certified by
``plan --allow-below-bound`` before it is reported.  Floats steer; nothing here is a verdict.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from fractions import Fraction
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from amapf_verify.search.targets import examine  # noqa: E402
from proofs.theorem5 import two_disc_state  # noqa: E402


def _q(v, den=10**4):
    return str(Fraction(round(v * den), den))


def build(base, free, n_extra):
    """The instance, goals ordered so that the planner (smallest standalone goal index first) fills o_1, o_2 and
    the extra goals before t_A, t_B: goals o_1, o_2, extras, t_A, t_B; starts s_A, s_B, the fillers of o_1, o_2,
    the extras.  ``free`` = the filler starts, then n_extra (start, goal) pairs, as a flat float vector."""
    pts = free.reshape(-1, 2)
    g = base["goals"]  # t_A, t_B, o_1, o_2
    starts = [base["starts"][0], base["starts"][1]] + [[_q(x), _q(y)] for x, y in pts[:2 + n_extra]]
    goals = [g[2], g[3]] + [[_q(x), _q(y)] for x, y in pts[2 + n_extra:]] + [g[0], g[1]]
    return {"name": "reach candidate", "radius": 1, "obstacles": [], "starts": starts, "goals": goals}


def mirrored(base, free, n_extra):
    """``--mirror``: ``free`` holds A's side only (the filler of o_1, then n_extra starts, then n_extra goals); B's
    side is its exact mirror image in the perpendicular bisector of t_A t_B (the two-disc state's own symmetry)."""
    h = Fraction(base["goals"][1][0])
    pts = free.reshape(-1, 2)
    a_starts, a_goals = pts[:1 + n_extra], pts[1 + n_extra:]

    def both(rows):
        q = [(Fraction(_q(x)), Fraction(_q(y))) for x, y in rows]
        return q + [(h - x, y) for x, y in q]

    st, gl = both(a_starts), both(a_goals)
    starts = [base["starts"][0], base["starts"][1]] + [[str(x), str(y)] for x, y in st]
    g = base["goals"]
    goals = [g[2], g[3]] + [[str(x), str(y)] for x, y in gl] + [g[0], g[1]]
    return {"name": "reach candidate (mirrored)", "radius": 1, "obstacles": [], "starts": starts, "goals": goals}


def reach_distance(res, inst):
    """How far the run came from the target state (remaining starts {s_A, s_B}, remaining goals {t_A, t_B}):
    min over iterations of |remaining starts Δ {0, 1}| + |remaining goals Δ {t_A, t_B}| (0: reached)."""
    m = len(inst["goals"])
    want_s, want_g = {0, 1}, {m - 2, m - 1}
    trace = res.get("artifacts", {}).get("trace") or res.get("artifacts", {}).get("state") or {}
    best = 2 * m
    for it in trace.get("iterations", []):
        rs, rg = set(it["remaining_starts"]), set(it["remaining_goals"])
        best = min(best, len(rs ^ want_s) + len(rg ^ want_g))
    return best


def wraps_reached(res, inst):
    """How many of the two target pairs (A → t_A with o_1 filled, B → t_B with o_2 filled) occur in some
    iteration's assignment: the one-sided milestones on the way to the target state (0, 1 or 2)."""
    m = len(inst["goals"])
    trace = res.get("artifacts", {}).get("trace") or res.get("artifacts", {}).get("state") or {}
    hit = set()
    for it in trace.get("iterations", []):
        pairs = {(e["agent"], e["goal"]) for e in it["assignment"]}
        for side, (agent, goal, disc) in enumerate(((0, m - 2, 0), (1, m - 1, 1))):
            if (agent, goal) in pairs and disc in it["filled_goals"]:
                hit.add(side)
    return len(hit)


def sep_violation(inst, sep):
    """Float: the largest shortfall below sep + 1e-3 over all pairs of S ∪ T (0 if separated)."""
    P = np.array([[float(Fraction(x)), float(Fraction(y))] for x, y in inst["starts"] + inst["goals"]])
    d = np.sqrt(((P[:, None, :] - P[None, :, :]) ** 2).sum(-1))
    d[np.diag_indices(len(P))] = np.inf
    return max(0.0, sep + 1e-3 - float(d.min()))


def score(inst, sep):
    v = sep_violation(inst, sep)
    if v > 0:
        return 100.0 + v, None
    try:
        res = examine("theorem5", inst, {"separation": str(sep), "kernel": "float"})
    except Exception as exc:  # a crash is never a hit
        return 1e6, f"crash: {exc!r}"[:200]
    if res.get("found"):
        return -1.0, res
    # the run must keep s_A, s_B and t_A, t_B to the end: distance first, then the standalone margin
    return (10.0 * reach_distance(res, inst) - 3.0 * wraps_reached(res, inst) + min(float(res["margin"]), 5.0),
            res)


def one_sided(sep_text, tangent, back, n_extra, runs, seed):
    """``--one-sided``: the milestone for A alone.  Starts s_A, the filler F_1 (2.5–6 from o_1), n_extra random
    starts (half the time the first within 2r of [s_A, e_1]); goals o_1, n_extra random goals, t_A (last).  Counts the
    runs in which some iteration assigns A → t_A with o_1 already filled (A's path can then wrap o_1)."""
    sep = float(Fraction(sep_text))
    base = two_disc_state(Fraction(sep_text), tangent=tangent, back=back)
    P = [np.array([float(Fraction(x)), float(Fraction(y))]) for x, y in (base["starts"][0], base["goals"][0],
                                                                          base["goals"][2])]
    sA, o1 = P[0], P[2]
    lo, hi = np.min(P, 0) - 5, np.max(P, 0) + 5
    rng = np.random.default_rng(seed)
    done = milestones = no_standalone = 0
    example = None
    while done < runs:
        ang = rng.uniform(0, 2 * math.pi)
        S = [o1 + rng.uniform(2.5, 6) * np.array([math.cos(ang), math.sin(ang)])]
        S += [rng.uniform(lo, hi) for _ in range(n_extra)]
        G = [rng.uniform(lo, hi) for _ in range(n_extra)]
        if n_extra and rng.random() < 0.5:
            d = G[0] - sA
            S[1] = sA + rng.uniform(0.3, 0.9) * d + rng.uniform(-2, 2) * np.array([-d[1], d[0]]) / np.linalg.norm(d)
        inst = {"name": "reach candidate (one side)", "radius": 1, "obstacles": [],
                "starts": [base["starts"][0]] + [[_q(x), _q(y)] for x, y in S],
                "goals": [base["goals"][2]] + [[_q(x), _q(y)] for x, y in G] + [base["goals"][0]]}
        if sep_violation(inst, sep) > 0:
            continue
        done += 1
        try:
            res = examine("theorem5", inst, {"separation": sep_text, "kernel": "float"})
        except Exception:  # a crash is never a hit
            continue
        no_standalone += bool(res.get("found"))
        trace = res.get("artifacts", {}).get("trace") or res.get("artifacts", {}).get("state") or {}
        t_A = len(inst["goals"]) - 1
        if any((0, t_A) in {(e["agent"], e["goal"]) for e in it["assignment"]} and 0 in it["filled_goals"]
               for it in trace.get("iterations", [])):
            milestones += 1
            example = example or inst
    return {"sep": sep_text, "tangent": tangent, "extra": n_extra, "planner_runs": done,
            "milestone_runs": milestones, "no_standalone_float": no_standalone, "example": example}


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--sep", default="12/5")
    ap.add_argument("--extra", default="0,2,4")
    ap.add_argument("--budget", type=int, default=200, help="planner runs per extra-count")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default="/tmp/reach/search.json")
    ap.add_argument("--tangent", type=float, default=3.0, help="two_disc_state's tangent (|s_A p| along the tangent)")
    ap.add_argument("--back", type=float, default=1.5, help="two_disc_state's back (radians along the circle)")
    ap.add_argument("--mirror", action="store_true",
                    help="B's side mirrors A's; fresh placements: the filler of o_1 2–5 from o_1, extra goal e_A at "
                         "random, extra start X_A within 2r of [s_A, e_A] (so X_A can take e_A in step 6 and hand A "
                         "its goal t_A after o_1 is filled)")
    ap.add_argument("--one-sided", action="store_true", help="count A's wrap milestone alone (see one_sided)")
    ap.add_argument("--near", action="store_true",
                    help="fresh placements put the filler of o_1 (o_2) within 2r of the segment s_A o_1 (s_B o_2), "
                         "the blocker position a step-6 move into o_1 (o_2) needs")
    a = ap.parse_args(argv)
    sep = float(Fraction(a.sep))
    if a.one_sided:
        rows = [one_sided(a.sep, a.tangent, a.back, int(n), a.budget, a.seed) for n in a.extra.split(",")]
        Path(a.out).write_text(json.dumps({"load": os.getloadavg(), "rows": rows}, indent=1))
        for r in rows:
            print(json.dumps({k: v for k, v in r.items() if k != "example"}))
        return
    base = two_disc_state(Fraction(a.sep), tangent=a.tangent, back=a.back)
    from proofs.theorem5 import check_state  # the target state itself, decided exactly, before any search
    import sympy as sp

    base_check = check_state(base, (2, 3), sp.Rational(a.sep))
    print(f"base two-disc state at {a.sep} (tangent {a.tangent}, back {a.back}): refutes = {base_check['refutes']}",
          flush=True)
    # rows: s_A, s_B, t_A, t_B, o_1, o_2
    B = np.array([[float(Fraction(x)), float(Fraction(y))] for x, y in base["starts"][:2] + base["goals"]])
    lo, hi = B.min(0) - 6, B.max(0) + 6
    rng = np.random.default_rng(a.seed)
    report = {"sep": a.sep, "seed": a.seed, "mirror": a.mirror, "tangent": a.tangent, "back": a.back, "near": a.near,
              "base_refutes": base_check["refutes"], "load": os.getloadavg(), "runs": []}
    for n_extra in [int(x) for x in a.extra.split(",")]:
        npts = (1 + 2 * n_extra) if a.mirror else (2 + 2 * n_extra)
        make = (lambda x: mirrored(base, x, n_extra)) if a.mirror else (lambda x: build(base, x, n_extra))
        best, best_x, runs, t0 = math.inf, None, 0, time.time()
        hist = []
        while runs < a.budget:
            if best_x is None or rng.random() < 0.3:  # restart: fresh random placement
                x = rng.uniform(np.tile(lo, npts), np.tile(hi, npts))
                if a.mirror:
                    ang, rad = rng.uniform(0, 2 * math.pi), rng.uniform(2.5, 5)
                    x[0:2] = B[4] + rad * np.array([math.cos(ang), math.sin(ang)])
                    if n_extra:
                        e = x[2 + 2 * n_extra:4 + 2 * n_extra]
                        u, d = rng.uniform(0.3, 0.9), e - B[0]
                        nrm = np.array([-d[1], d[0]]) / np.linalg.norm(d)
                        x[2:4] = B[0] + u * d + rng.uniform(-2, 2) * nrm
                elif a.near:
                    for k, (s_, o_) in enumerate(((B[0], B[4]), (B[1], B[5]))):
                        u, d = rng.uniform(0.05, 0.95), s_ - o_
                        nrm = np.array([-d[1], d[0]]) / np.linalg.norm(d)
                        x[2 * k:2 * k + 2] = o_ + u * d + rng.uniform(-2, 2) * nrm
            else:
                x = best_x + rng.normal(0, rng.choice([0.3, 1.0, 3.0]), best_x.shape)
            inst = make(x)
            s, res = score(inst, sep)
            if s >= 100:
                continue  # not separated: no planner run
            runs += 1
            if s < best:
                best, best_x = s, x
                hist.append((runs, s))
                print(f"extra={n_extra} run {runs}: best score {s:.4f} (10 × reach distance − 3 × wrap milestones + margin)", flush=True)
            if s < 0:
                Path(a.out).with_suffix(f".hit{n_extra}.json").write_text(json.dumps(inst))
                print("FLOAT LEAD (not a verdict):", json.dumps(res["summary"]), flush=True)
                break
        report["runs"].append({"extra": n_extra, "planner_runs": runs, "best_margin": best, "history": hist,
                               "seconds": round(time.time() - t0, 1),
                               "best": None if best_x is None else make(best_x)})
        Path(a.out).write_text(json.dumps(report, indent=1))
    print(json.dumps({r["extra"]: (r["planner_runs"], r["best_margin"]) for r in report["runs"]}))


if __name__ == "__main__":
    main()
