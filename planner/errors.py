"""The planner's errors: why it stopped without a plan (exit code 1).  Their own module, so that every part of the
planner (the algorithm, the free-space components, Theorem 5's state) raises them without importing the algorithm."""

from __future__ import annotations


class PlannerError(Exception):
    """The planner cannot proceed (exit code 1)."""


class RequirementViolation(PlannerError):
    """The instance violates the algorithm's separation/clearance requirements; ``violations`` says which."""

    def __init__(self, message, violations=()):
        super().__init__(message)
        self.violations = list(violations)


class NoStandaloneGoal(PlannerError):
    """No goal is standalone for the optimal assignment — the paper's Theorem 5 fails on this input.
    ``state`` is the full state (counterexample JSON)."""

    def __init__(self, message, state, planner=None):
        super().__init__(message)
        self.state = state
        self.planner = planner  # the planner at that state (its F, lengths and geodesics), for certification
