"""Filtered decisions over a batch: the interval filter decides, the exact kernel settles the rest.

For a k × n batch of squared distances enclosed by :class:`.filter.IA` and a bound b (exactly 4r² or r²):
a pair is safe when ``lo ≥ b`` is decided, a violation when ``hi < b`` is decided, and only the undecided pairs
are computed exactly.  The running minimum only needs the pairs whose lower end does not exceed the best upper
end so far.  In the float kernel the enclosures are the doubles themselves, so this is plain float checking.
"""

from __future__ import annotations

import numpy as np


def judge(K, enclosure, bound, exact_sq, on_violation, minimum, where):
    """Decide ``sq ≥ bound`` for every pair of the batch; call ``on_violation(i, j, sq)`` for each violated pair
    and offer the candidates for the minimum.  ``exact_sq(i, j)`` computes one squared distance in kernel K;
    ``where(i, j)`` describes the pair for the certificate.  Returns the number of exact evaluations."""
    b_lo, b_hi = K.interval(bound) if K.exact else (float(bound), float(bound))
    lo, hi = enclosure.lo, enclosure.hi
    if lo.size == 0:
        return 0
    cache = {}

    def value(i, j):
        key = (i, j)
        if key not in cache:
            cache[key] = exact_sq(i, j)
        return cache[key]

    maybe = ~(lo >= b_hi)  # not decided safe: undecided or decided violated
    for i, j in zip(*np.nonzero(maybe)):
        i, j = int(i), int(j)
        if hi[i, j] < b_lo or K.cmp(value(i, j), bound) < 0:
            on_violation(i, j, value(i, j))
    finite = hi[~np.isnan(hi)]
    cut = min(minimum.hi, float(finite.min())) if finite.size else np.inf
    for i, j in zip(*np.nonzero(~(lo > cut))):  # NaN lower ends stay candidates
        i, j = int(i), int(j)
        minimum.offer(value(i, j), where(i, j))
    return len(cache)
