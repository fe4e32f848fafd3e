"""The paper's constants, in units of the agents' radius r — each in one place, exactly.

Every constant is given three ways, derived from one another, never typed twice:

* ``NAME``: exact text of the number grammar (docs/formats.md), what instance files, ``--separation``, the
  prover's parameters and the report read and write;
* ``NAME_SQ``: its exact square, a rational (``gmpy2.mpq``) — the exact code compares squared distances with it;
* ``NAME_FLOAT``: the double nearest to it (the square root of the square's double), for figures and float filters
  only, never for a decision.
"""

from __future__ import annotations

import math

from gmpy2 import mpq

#: Theorem 6's separation of starts and goals for the relaxed algorithm (section 4.2, condition 1): 2√3
RELAXED_SEPARATION = "2*sqrt(3)"
RELAXED_SEPARATION_SQ = mpq(12)
#: the original algorithm's separation (section 4.1, eq. 4): 4
ORIGINAL_SEPARATION = "4"
ORIGINAL_SEPARATION_SQ = mpq(16)
#: the clearance of starts and goals from every obstacle (eq. 5; Theorem 6, condition 2): √5 — Lemma 1's sharp value
CLEARANCE = "sqrt(5)"
CLEARANCE_SQ = mpq(5)
#: Lemma 2's sharp separation (the paper proves it at 2√3): 2√2; also where Theorem 5's obstacle chain is certified
LEMMA2_SHARP_SEPARATION = "2*sqrt(2)"
LEMMA2_SHARP_SEPARATION_SQ = mpq(8)
#: Theorem 5's sharp separation in free space (the hexagram refutes it just below): 4/√3
THEOREM5_FREE_SEPARATION = "4*sqrt(3)/3"
THEOREM5_FREE_SEPARATION_SQ = mpq(16, 3)

#: the last-exit algorithm's separation (issue 18, docs/proofs.md "The last-exit algorithm"): 2√2, where every
#: σ-dependent lemma of its argument (Lemma 2, Lemma 1 for filled goals, Lemma 5, Theorem 5's obstacle chain) is sharp
LAST_EXIT_SEPARATION = LEMMA2_SHARP_SEPARATION
LAST_EXIT_SEPARATION_SQ = LEMMA2_SHARP_SEPARATION_SQ

#: each algorithm's separation requirement
SEPARATION = {"original": ORIGINAL_SEPARATION, "relaxed": RELAXED_SEPARATION, "last-exit": LAST_EXIT_SEPARATION}

RELAXED_SEPARATION_FLOAT = math.sqrt(RELAXED_SEPARATION_SQ)
ORIGINAL_SEPARATION_FLOAT = math.sqrt(ORIGINAL_SEPARATION_SQ)
CLEARANCE_FLOAT = math.sqrt(CLEARANCE_SQ)
LEMMA2_SHARP_SEPARATION_FLOAT = math.sqrt(LEMMA2_SHARP_SEPARATION_SQ)
THEOREM5_FREE_SEPARATION_FLOAT = math.sqrt(THEOREM5_FREE_SEPARATION_SQ)
