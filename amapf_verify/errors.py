"""Errors with a documented exit code.  The CLI prints ``amapf-verify COMMAND: error: WHERE: WHAT`` on one line."""

from __future__ import annotations

#: exit codes shared by every command
EXIT_OK = 0
EXIT_FAILED = 1  # a constraint violated, a plan not certified, a lemma refuted, a counterexample found
EXIT_MALFORMED = 2  # malformed input or bad arguments
EXIT_UNKNOWN = 3  # undecided within the budget (a prover ran out of budget)
EXIT_INTERNAL = 4  # an internal error (a bug): one line on stderr naming it and the file holding the traceback


class MalformedInput(ValueError):
    """Input that is not well-formed (exit code 2).  ``where`` names the file and the place in it."""

    def __init__(self, message: str, where: str | None = None):
        super().__init__(message)
        self.message = message
        self.where = where

    def __str__(self):
        return f"{self.where}: {self.message}" if self.where else self.message


class ExactnessError(ArithmeticError):
    """The exact kernel cannot decide a sign within its resources (never a wrong answer): exit 3, undecided.
    (Raised by :mod:`amapf_verify.numbers.exact`, which re-exports it; defined here so that the CLI can catch it
    without loading the kernels.)"""


class InternalError(RuntimeError):
    """A bug detected by the toolkit itself (e.g. the planner produced a plan the certifier rejects): exit 4."""


def write_error_log(command: str, text: str, folder=None) -> str:
    """Write a traceback (or several) to a log file — in ``folder`` when it is writable, else the temp dir — and
    return its path; the terminal gets one line naming it (exit 4)."""
    import os
    import sys
    import tempfile
    import time

    stamp = time.strftime("%Y%m%d-%H%M%S")
    for where in (folder, tempfile.gettempdir()):
        if where is None:
            continue
        try:
            fd, path = tempfile.mkstemp(prefix=f"amapf-verify-{command}-{stamp}-", suffix=".log", dir=str(where))
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(f"amapf-verify {command}: argv {sys.argv!r}\n{text}")
            return path
        except OSError:
            continue
    return "(no writable folder for the log)"
