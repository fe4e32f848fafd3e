"""The ``amapf-verify`` command line.  Each subcommand lives in ``amapf_verify/commands/<name>.py`` (or the module
:data:`COMMAND_MODULES` names) and provides
``add_arguments(parser)`` and ``run(args) -> int`` (the exit code).

Exit codes (every command): 0 success/certified; 1 a constraint violated, not certified, refuted or a
counterexample found; 2 malformed input or bad arguments (one line on stderr, no traceback); 3 undecided within
the budget (``prove``).
"""

from __future__ import annotations

import argparse
import importlib
import sys

from . import __version__
from .errors import EXIT_MALFORMED, MalformedInput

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
    "import": "turn a MovingAI map (+ scenario) or a DiscoPygal scene into an instance",
    "export": "write an instance (and a plan's assignment) as a DiscoPygal scene",
}

#: commands whose module is not named after them (``import`` is a Python keyword)
COMMAND_MODULES = {"import": "import_scene", "check-theorem5": "check_theorem5"}


DESCRIPTION = ("Exact-arithmetic verification for anonymous multi-agent path finding with large (disc) agents: "
               "plan, certify, prove the paper's lemmas, hunt counterexamples.")
EPILOG = ("exit codes: 0 ok/certified, 1 violated/not certified/refuted/found, 2 malformed input or bad arguments, "
          "3 unknown within budget")


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, like every other malformed input
        self.exit(EXIT_MALFORMED, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="amapf-verify", description=DESCRIPTION, epilog=EPILOG,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"amapf-verify {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name, help_text in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        module = importlib.import_module(f"amapf_verify.commands.{COMMAND_MODULES.get(name, name)}")
        module.add_arguments(p)
        p.set_defaults(_module=module)
    return parser


def main(argv: "list[str] | None" = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return EXIT_MALFORMED
    try:
        return int(args._module.run(args))
    except MalformedInput as exc:
        print(f"amapf-verify {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_MALFORMED
    except KeyboardInterrupt:
        print(f"amapf-verify {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
