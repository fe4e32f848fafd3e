"""The ``amapf-verify`` command line.  Each subcommand lives in ``amapf_verify/commands/<name>.py`` (or the module
:data:`COMMAND_MODULES` names) and provides
``add_arguments(parser)`` and ``run(args) -> int`` (the exit code).

Exit codes (every command): 0 success/certified; 1 a constraint violated, not certified, refuted or a
counterexample found; 2 malformed input or bad arguments (one line on stderr, no traceback; output paths are
checked before any work); 3 undecided within the budget; 4 internal error (one line naming the error and the log
file holding the traceback; ``--debug`` prints the traceback instead).  Output to a closed pipe ends quietly with
141 (128 + SIGPIPE, the shell's code for it).
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import traceback
from pathlib import Path

from . import __version__
from .errors import EXIT_INTERNAL, EXIT_MALFORMED, EXIT_UNKNOWN, ExactnessError, MalformedInput, write_error_log
from .extras import missing_extra, require
from .outputs import check_outputs, declared, output_folder

#: exit code after output to a closed pipe (``amapf-verify … | head``): the shell's 128 + SIGPIPE
EXIT_BROKEN_PIPE = 141

COMMANDS = {
    "demo": "run the main job on the embedded instances and write a certified report",
    "validate": "check an instance's well-formedness, separation and clearance exactly",
    "plan": "plan with the original (separation 4) or relaxed (2√3) algorithm",
    "check": "certify a plan's collision-freedom exactly (independent of the planner)",
    "schedule": "turn a certified sequential plan into a certified concurrent (timed) plan",
    "animate": "draw a plan (sequential or timed) as an animation, violations marked",
    "prove": "certify the paper's lemmas universally and find their sharp constants",
    "check-theorem5": "decide whether some optimal assignment of an instance has no standalone goal (Theorem 5)",
    "search": "hunt counterexamples near the constraint bounds",
    "report": "render a report from stored certificates and counterexamples",
    "certify": "CI certification run over a suite of instances",
    "sweep": "plan and certify a grid of instances (or a folder, or a MovingAI map) on processes or Dask",
    "import": "bring in a MovingAI map, a DiscoPygal scene, a CCBS run or waypoint tracks (instance, plan)",
    "export": "write an instance (and a plan's assignment) as a DiscoPygal scene",
}

#: commands whose module is not named after them (``import`` is a Python keyword)
COMMAND_MODULES = {"import": "import_scene", "check-theorem5": "check_theorem5"}


DESCRIPTION = ("Exact-arithmetic verification for anonymous multi-agent path finding with large (disc) agents: "
               "plan, certify, prove the paper's lemmas, hunt counterexamples.")
EPILOG = ("exit codes: 0 ok/certified, 1 violated/not certified/refuted/found, 2 malformed input or bad arguments, "
          "3 undecided within the budget, 4 internal error (a bug: the traceback is written to a log file; "
          "--debug prints it)")


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, like every other malformed input
        self.exit(EXIT_MALFORMED, f"{self.prog}: error: {message}\n")


def chosen_command(argv: "list[str]") -> "str | None":
    """The subcommand ``argv`` names: its first word that is not an option (the top-level options take no value),
    or None (``--version``, ``--help``, nothing)."""
    for word in argv:
        if word == "--":
            return None
        if not word.startswith("-"):
            return word if word in COMMANDS else None
    return None


def build_parser(only: "str | None | bool" = True) -> argparse.ArgumentParser:
    """The parser with every subcommand; with ``only=NAME`` (or None) only that command's module is imported and
    its arguments added — the others are listed for ``--help`` — so that ``--version`` and each command start
    without importing the modules of the thirteen others (issue 19.7)."""
    parser = _Parser(prog="amapf-verify", description=DESCRIPTION, epilog=EPILOG,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"amapf-verify {__version__}")
    parser.add_argument("--debug", action="store_true",
                        help="on an internal error print the full traceback (default: a log file holds it)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name, help_text in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        if only is not True and name != only:
            continue
        module = importlib.import_module(f"amapf_verify.commands.{COMMAND_MODULES.get(name, name)}")
        module.add_arguments(p)
        p.add_argument("--debug", action="store_true", default=argparse.SUPPRESS,
                       help="on an internal error print the full traceback")
        p.set_defaults(_module=module, **declared(p))
    return parser


def _log_internal_error(args, exc: BaseException) -> str:
    """Write the traceback to a log file (the command's output folder, else the temp dir); return its path."""
    text = "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
    return write_error_log(getattr(args, "command", "x"), f"version {__version__}\n{text}", output_folder(args))


def _where(exc: BaseException) -> str:
    frames = traceback.extract_tb(exc.__traceback__)
    if not frames:
        return ""
    f = frames[-1]
    return f" at {Path(f.filename).name}:{f.lineno}"


def main(argv: "list[str] | None" = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(only=chosen_command(argv))
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return EXIT_MALFORMED
    prefix = f"amapf-verify {args.command}"
    try:
        check_outputs(args)  # bad output paths are exit 2 before any work
        for extra, why in getattr(args._module, "required_extras", lambda _args: [])(args):
            require(extra, why)  # a missing optional dependency is one line naming the extra, before any work
        return int(args._module.run(args))
    except MalformedInput as exc:
        print(f"{prefix}: error: {exc}", file=sys.stderr)
        return EXIT_MALFORMED
    except ExactnessError as exc:  # the exact kernel could not decide a sign within its resources: undecided
        print(f"{prefix}: undecided: {_one_line(exc)} (the exact kernel's precision limit; no verdict is given)",
              file=sys.stderr)
        return EXIT_UNKNOWN
    except KeyboardInterrupt:
        print(f"{prefix}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # the reader went away (``| head``): stop quietly; point stdout at /dev/null so the interpreter's final
        # flush does not raise again
        try:
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
        except (OSError, ValueError):
            pass
        return EXIT_BROKEN_PIPE
    except ModuleNotFoundError as exc:
        missing = missing_extra(exc)
        if missing is None:
            return _internal_error(args, exc, prefix)
        print(f"{prefix}: error: {missing}", file=sys.stderr)
        return EXIT_MALFORMED
    except Exception as exc:  # noqa: BLE001 — every other exception is a bug: exit 4, never 1 ("not certified")
        return _internal_error(args, exc, prefix)


def _internal_error(args, exc: BaseException, prefix: str) -> int:
    if getattr(args, "debug", False):
        traceback.print_exception(type(exc), exc, exc.__traceback__)
        print(f"{prefix}: internal error: {type(exc).__name__}: {_one_line(exc)}", file=sys.stderr)
        return EXIT_INTERNAL
    log = _log_internal_error(args, exc)
    print(f"{prefix}: internal error: {type(exc).__name__}: {_one_line(exc)}{_where(exc)} "
          f"(traceback in {log}; rerun with --debug to print it)", file=sys.stderr)
    return EXIT_INTERNAL


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return text if len(text) <= 300 else text[:297] + "..."


if __name__ == "__main__":
    sys.exit(main())
