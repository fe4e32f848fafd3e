"""The independent exact certifier of plans, and the re-check of a planner trace's decisions (issue 4).

``certify(instance, plan, kernel="exact") -> Certificate`` and ``recheck_trace(instance, trace, kernel="exact")
-> DecisionReport``.  Never imports :mod:`planner`: it trusts only the instance and the plan's (or trace's)
geometry.
"""

from .certificate import Certificate, Violation
from .core import certify
from .recheck import DecisionReport, recheck_trace

__all__ = ["Certificate", "DecisionReport", "Violation", "certify", "recheck_trace"]
