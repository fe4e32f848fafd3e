"""`amapf-verify report` — not built yet (placeholder so the CLI lists every command)."""

from __future__ import annotations

import sys


def add_arguments(parser) -> None:
    parser.add_argument("rest", nargs="*", help="(not built yet)")


def run(args) -> int:
    print("amapf-verify report: not built yet", file=sys.stderr)
    return 2
