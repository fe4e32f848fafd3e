"""Theorem 5 with filled goals (issue 18 item 5): the numbers in docs/proofs.md, "With filled goals".

    .venv/bin/python bench/search_theorem5_filled.py [--key SEP,...] [--state SEP,...] [--starts N]

1. ``--key``: the key inequality g(s,t′) < g(s,t) with **one** filled goal (a disc of radius 2 round o = 0; s, t,
   t′ at least σ from o and from each other; γ = the geodesic s → t; t′ blocked: dist(t′, γ) < 2).  Floats only:
   the largest min(g(s,t′) − g(s,t), 2 − dist(t′, γ), separation slacks) found by scipy differential evolution over
   (|to|, |t′o|, angle of t′) with s fixed behind on the arc, then Nelder–Mead from N random (s, t, t′).  A positive
   value means the key inequality fails there.  The closed form of the radial family is printed beside it:
   2√3 − 2π/3 − √(σ² − 4) (positive iff σ < √(4 + (2√3 − 2π/3)²) ≈ 2.42407).
2. ``--state``: the two-disc 2-cycle state (``proofs.theorem5.two_disc_state`` with the parameters certified at
   ``SIGMA_FILLED_REFUTED``), decided **exactly** by ``proofs.theorem5.check_state``.

Seeded (differential evolution seed 0, numpy default_rng(0)); one-disc geodesics are closed forms.  Prints the
machine load: the exact checks build the planner's tangent graph.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

R = 2.0  # the radius of a filled goal's disc in the centre space (radius 1 robots)


def _angle(u, v):
    return math.atan2(u[0] * v[1] - u[1] * v[0], float(u @ v))


def _blocked(a, b):
    d = b - a
    L = float(d @ d)
    u = 0.0 if L == 0 else min(1.0, max(0.0, float(-(a @ d)) / L))
    q = a + u * d
    return float(q @ q) < R * R


def geodesic(a, b):
    """Length and pieces of the shortest path a → b outside the open disc B(0, R) (a, b outside it)."""
    if not _blocked(a, b):
        return float(np.linalg.norm(b - a)), [("seg", a, b)]
    la, lb = float(np.linalg.norm(a)), float(np.linalg.norm(b))
    sg = 1 if _angle(a, b) > 0 else -1  # round the side of the smaller angle
    qa = math.atan2(a[1], a[0]) + sg * math.acos(R / la)
    qb = math.atan2(b[1], b[0]) - sg * math.acos(R / lb)
    span = ((qb - qa) * sg) % (2 * math.pi)
    A = R * np.array([math.cos(qa), math.sin(qa)])
    B = R * np.array([math.cos(qb), math.sin(qb)])
    return (math.sqrt(la * la - R * R) + math.sqrt(lb * lb - R * R) + R * span,
            [("seg", a, A), ("arc", qa, sg * span), ("seg", B, b)])


def _dist_pieces(p, pieces):
    best = math.inf
    for kind, x, y in pieces:
        if kind == "seg":
            d = y - x
            L = float(d @ d)
            u = 0.0 if L == 0 else min(1.0, max(0.0, float((p - x) @ d) / L))
            best = min(best, float(np.linalg.norm(x + u * d - p)))
        else:
            rel = ((math.atan2(p[1], p[0]) - x) * (1 if y >= 0 else -1)) % (2 * math.pi)
            if rel <= abs(y):
                best = min(best, abs(float(np.linalg.norm(p)) - R))
            else:
                ends = [R * np.array([math.cos(x + f), math.sin(x + f)]) for f in (0.0, y)]
                best = min(best, *(float(np.linalg.norm(p - e)) for e in ends))
    return best


def key_slack(s, t, tp, sep):
    """> 0: the key inequality fails at (s, t, t′) with one filled goal at 0."""
    slacks = [np.linalg.norm(s - t) - sep, np.linalg.norm(s - tp) - sep, np.linalg.norm(t - tp) - sep,
              np.linalg.norm(s) - sep, np.linalg.norm(t) - sep, np.linalg.norm(tp) - sep]
    if min(slacks) < -0.3:
        return float(min(slacks))
    g_t, pieces = geodesic(s, t)
    return float(min(min(slacks), geodesic(s, tp)[0] - g_t, 2 - _dist_pieces(tp, pieces)))


def search_key(sep: float, starts: int) -> float:
    from scipy.optimize import differential_evolution, minimize

    a0 = -1.3  # s behind on the arc: 3 back on the tangent at angle a0, so γ arrives at p = (2, 0) counterclockwise
    A = R * np.array([math.cos(a0), math.sin(a0)])
    s_fixed = A + 3 * np.array([math.sin(a0), -math.cos(a0)])

    def radial(z):
        D, rho, psi = z
        t = np.array([R, math.sqrt(max(D * D - R * R, 0.0))])
        return -key_slack(s_fixed, t, rho * np.array([math.cos(psi), math.sin(psi)]), sep)

    r = differential_evolution(radial, [(sep, sep + 2), (sep, 4.5), (-1.5, 1.5)], seed=0, tol=1e-12, maxiter=3000,
                               polish=False)
    r = minimize(radial, r.x, method="Nelder-Mead", options={"xatol": 1e-13, "fatol": 1e-15, "maxiter": 20000})
    best = -r.fun
    rng = np.random.default_rng(0)
    for _ in range(starts):
        z = minimize(lambda z: -key_slack(z[0:2], z[2:4], z[4:6], sep), rng.uniform(-6, 6, 6), method="Nelder-Mead",
                     options={"maxiter": 6000, "xatol": 1e-10, "fatol": 1e-12})
        best = max(best, -z.fun)
    return best


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--key", default="2.35,2.4,2.42,2.43,2.45,2.5")
    ap.add_argument("--state", default="12/5,2471/1000,309/125")
    ap.add_argument("--starts", type=int, default=50, help="random Nelder-Mead starts per separation (--key)")
    a = ap.parse_args(argv)
    print(f"load {os.getloadavg()[0]:.1f}")
    closed = 2 * math.sqrt(3) - 2 * math.pi / 3
    for text in filter(None, a.key.split(",")):
        sep = float(text)
        t0 = time.perf_counter()
        best = search_key(sep, a.starts)
        print(f"key, one filled goal, sep {sep}: best slack {best:+.5f} ({'fails' if best > 0 else 'holds'} as far as "
              f"searched); radial family limit {closed - math.sqrt(sep * sep - 4):+.5f}  [{time.perf_counter() - t0:.1f}s]")
    import sympy as sp

    from proofs.theorem5 import TWO_DISC_PARAMS, check_state, two_disc_state

    for text in filter(None, a.state.split(",")):
        sep = sp.Rational(text)
        t0 = time.perf_counter()
        chk = check_state(two_disc_state(sep, **TWO_DISC_PARAMS), (2, 3), sep)
        print(f"two-disc state, sep {text}: {chk['verdict']} (valid at sep: {chk['valid_at_sep']}, refutes: "
              f"{chk['refutes']})  [{time.perf_counter() - t0:.1f}s]")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
