"""One module per ``amapf-verify`` subcommand: ``add_arguments(parser)`` and ``run(args) -> int``."""

from __future__ import annotations

import argparse

from ..numbers import KERNEL_NAMES


def add_kernel_argument(parser: argparse.ArgumentParser, default: str = "exact") -> None:
    parser.add_argument("--kernel", choices=KERNEL_NAMES, default=default,
                        help=f"number kernel deciding every predicate (default: {default})")


def read_instance(spec: str):
    """The one way a command reads an instance argument: a JSON file (or ``embedded:NAME``, a shipped instance —
    a name, never a path), then the exact well-formedness check ``validate`` makes, with the same message, so no
    command accepts an instance ``validate`` calls malformed."""
    from ..model import load_instance
    from ..model.validation import check_well_formed
    from ..numbers import get_kernel

    if spec.startswith("embedded:"):
        from amapf_verify.model import embedded

        instance = embedded.load(spec[len("embedded:"):])
    else:
        instance = load_instance(spec)
    check_well_formed(get_kernel("exact"), instance, spec)
    return instance


def add_json_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print the machine-readable result on stdout")
