"""The AMAPF-LA planners of the paper: ``original`` (separation 4r, section 4.1) and ``relaxed`` (separation
2√3 r, section 4.2, steps 6(a)/6(b)), with true geodesics in the free centre space over any number kernel.

``plan(instance, algorithm="relaxed", kernel="exact") -> PlanResult``; :func:`check_moves` re-checks a plan's moves
exactly.  The shipped instances are the model's (:mod:`amapf_verify.model.embedded`).
"""

from .algorithm import ALGORITHMS, PlanResult, check_requirements, plan
from .errors import NoStandaloneGoal, PlannerError, RequirementViolation
from .safety import check_moves

__all__ = ["ALGORITHMS", "NoStandaloneGoal", "PlanResult", "PlannerError", "RequirementViolation",
           "check_moves", "check_requirements", "plan"]
