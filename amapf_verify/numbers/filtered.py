"""Filtered predicates over batches (CGAL's ``Filtered_predicate``, vectorised): an interval filter decides what it
can, the exact kernel settles exactly the entries it leaves undecided, so the answer is the exact one and the filter
is never wrong, only sometimes silent.

* :func:`decide` — ``(signs, undecided)`` of ``value − bound`` from interval enclosures (:class:`IntervalArray`):
  −1/+1 where the enclosure excludes 0, 0 where it is exactly [0, 0] (a proven tie), undecided otherwise;
* :func:`resolve` — the exact signs: the decided ones kept, the undecided ones computed by an exact predicate;
* :func:`judge` — the certifier's form: decide ``sq ≥ bound`` for a k × n batch, report the violations and offer
  the candidates for the running minimum, computing exactly only what the filter cannot settle.

Used by validation (:mod:`amapf_verify.geometry.batch`'s ``compare_*`` filters, then :func:`resolve`) and by the
certifier (:func:`judge`).  In the float kernel the enclosures are the doubles themselves, so this is plain float
checking.
"""

from __future__ import annotations

import numpy as np

from .interval import IntervalArray


def decide(value: IntervalArray, bound: IntervalArray):
    """(signs, undecided) of value − bound: −1/+1 where the enclosure excludes 0, 0 where it is [0, 0]."""
    diff = value - bound
    signs = np.zeros(np.shape(diff.lo), dtype=np.int8)
    signs[diff.lo > 0] = 1
    signs[diff.hi < 0] = -1
    return signs, ~((diff.lo > 0) | (diff.hi < 0) | ((diff.lo == 0) & (diff.hi == 0)))


def resolve(signs, undecided, exact_sign):
    """Fill the undecided entries: ``exact_sign(index)`` → −1/0/1 for each index of ``np.argwhere(undecided)``
    (an int for 1-D arrays, a tuple otherwise).  Returns a new array of exact signs."""
    out = signs.copy()
    for idx in np.argwhere(undecided):
        key = int(idx[0]) if len(idx) == 1 else tuple(int(i) for i in idx)
        out[key] = exact_sign(key)
    return out


def judge(K, enclosure: IntervalArray, bound, exact_sq, on_violation, minimum, where):
    """Decide ``sq ≥ bound`` (bound an exact kernel number, e.g. 4r² or r²) for every pair (i, j) of a k × n batch
    of squared distances enclosed by ``enclosure``: a pair is safe when ``lo ≥ bound`` is decided, a violation when
    ``hi < bound`` is decided, and only the undecided pairs are computed exactly; ``on_violation(i, j, sq)`` is
    called for each violated pair.  The running ``minimum`` is offered the pairs whose lower end does not exceed
    the best upper end so far.  ``exact_sq(i, j)`` computes one squared distance in kernel K; ``where(i, j)``
    describes the pair for the certificate.  Returns the number of exact evaluations."""
    rows, cols = np.indices(np.shape(enclosure.lo))
    return judge_pairs(K, rows.ravel(), cols.ravel(), enclosure.like(enclosure.lo.ravel(), enclosure.hi.ravel()),
                       bound, exact_sq, on_violation, minimum, where)


def judge_pairs(K, rows, cols, enclosure: IntervalArray, bound, exact_sq, on_violation, minimum, where):
    """:func:`judge` for a list of pairs (``rows[t]``, ``cols[t]``) with 1-D ``enclosure`` — the pairs a spatial
    index left of a k × n batch, in row-major order (the order of the offers to the minimum, which keeps the first
    of equal candidates)."""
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
    for t in np.nonzero(maybe)[0]:
        i, j = int(rows[t]), int(cols[t])
        if hi[t] < b_lo or K.cmp(value(i, j), bound) < 0:
            on_violation(i, j, value(i, j))
    finite = hi[~np.isnan(hi)]
    cut = min(minimum.hi, float(finite.min())) if finite.size else np.inf
    for t in np.nonzero(~(lo > cut))[0]:  # NaN lower ends stay candidates
        i, j = int(rows[t]), int(cols[t])
        minimum.offer(value(i, j), where(i, j))
    return len(cache)
