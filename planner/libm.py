"""arctan2 of float arrays evaluated by the C library (``math.atan2``), element by element.

Why not ``np.arctan2``: numpy dispatches it on the CPU's features (with AVX-512, an SVML kernel; without, the C
library), and the two differ in the last bits — enough to change the order of two tangent points on a circle or an
arc length fed to Dijkstra, hence another plan from the same input on another CPU (docs/planner.md, "Reproducible
across CPUs").  ``math.atan2`` gives the same doubles on every CPU for one libm build and is within 1 ulp (glibc), no
worse than numpy's kernels, so the slacks that cover the angles' rounding still cover it.  numpy's + − × ÷, sqrt,
hypot, sin, cos and mod are the same on every CPU and stay numpy's.  The float filters that only prune with a proven
slack (planner.shadows, the tangent tables) keep numpy's fast arctan2/arccos: their answer is right either way."""

from __future__ import annotations

import math

import numpy as np


def arctan2(y, x) -> np.ndarray:
    """``np.arctan2(y, x)`` (broadcast, float64), each element by ``math.atan2`` (≈ 0.15 µs an element)."""
    y, x = np.broadcast_arrays(np.asarray(y, dtype=float), np.asarray(x, dtype=float))
    out = np.fromiter(map(math.atan2, y.ravel().tolist(), x.ravel().tolist()), dtype=float, count=y.size)
    return out.reshape(y.shape)
