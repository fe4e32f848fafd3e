"""One module per ``amapf-verify`` subcommand: ``add_arguments(parser)`` and ``run(args) -> int``.

:func:`read_instance` (the one way a command reads an instance argument) and :func:`read_instance_and_plan` are
the model's, re-exported here."""

from __future__ import annotations

import argparse

from ..model.reading import read_instance, read_instance_and_plan  # noqa: F401  (re-exported)
from ..numbers import KERNEL_NAMES


def add_kernel_argument(parser: argparse.ArgumentParser, default: str = "exact") -> None:
    parser.add_argument("--kernel", choices=KERNEL_NAMES, default=default,
                        help=f"number kernel deciding every predicate (default: {default})")


def add_json_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print the machine-readable result on stdout")
