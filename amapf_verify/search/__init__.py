"""Adversarial search near the constraint bounds (issue 6): targets, the unit of work, the engine, the store.

``run_search(target, ...)`` drives hypothesis (targeted search + shrinking) over the strategies of
:mod:`amapf_verify.strategies`; each candidate is decided by :func:`examine` (one instance → one verdict, a pure
function of JSON); counterexamples go to a :class:`CounterexampleStore`.
"""

from .targets import TARGETS, TargetUnavailable, examine

__all__ = ["TARGETS", "TargetUnavailable", "examine"]
