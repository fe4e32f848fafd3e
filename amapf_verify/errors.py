"""Errors with a documented exit code.  The CLI prints ``amapf-verify COMMAND: error: WHERE: WHAT`` on one line."""

from __future__ import annotations

#: exit codes shared by every command
EXIT_OK = 0
EXIT_FAILED = 1  # a constraint violated, a plan not certified, a lemma refuted, a counterexample found
EXIT_MALFORMED = 2  # malformed input or bad arguments
EXIT_UNKNOWN = 3  # a prover ran out of budget


class MalformedInput(ValueError):
    """Input that is not well-formed (exit code 2).  ``where`` names the file and the place in it."""

    def __init__(self, message: str, where: str | None = None):
        super().__init__(message)
        self.message = message
        self.where = where

    def __str__(self):
        return f"{self.where}: {self.message}" if self.where else self.message
