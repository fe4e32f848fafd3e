"""``amapf-verify check-theorem5 INSTANCE [--json] [-o FILE]`` — does some optimal assignment have no standalone goal?

Decides the paper's Theorem 5 on one instance as given (no goal filled yet), whatever its separation, without
planning: exit 1 with the certified counterexample (an optimal assignment in which every goal is within 2r of
another assigned path), 0 when every optimal assignment has a standalone goal (named), 3 when undecided (ties the
length enclosures cannot separate), 2 for malformed input.  Free space: every geodesic is a segment and every
length exact.  With obstacles the geodesics are the planner's (exact tangent-graph paths), their lengths enclosed
by arb balls.  The decision itself is :mod:`amapf_verify.certify.theorem5`; see docs/proofs.md.
"""

from __future__ import annotations

import json

from ..errors import EXIT_FAILED, EXIT_OK, EXIT_UNKNOWN
from ..errors import MalformedInput
from ..jsonio import write_json
from ..outputs import input_argument, output_argument
from . import add_json_argument

EXIT = {"no-standalone-goal": EXIT_FAILED, "standalone": EXIT_OK, "undecided": EXIT_UNKNOWN}


def add_arguments(parser) -> None:
    input_argument(parser, "instance", metavar="INSTANCE", help="instance JSON file, or embedded:NAME")
    output_argument(parser, "-o", "--output", metavar="FILE", stdout=True,
                    help="also write the verdict JSON (with the counterexample; '-': standard output)")
    add_json_argument(parser)


def run(args) -> int:
    from planner.theorem5_state import check_instance

    from ..certify.theorem5 import summary_line
    from .plan import _load

    instance = _load(args.instance)
    res = check_instance(instance)
    res["instance"] = instance.to_json() if res["verdict"] == "no-standalone-goal" else instance.name
    res["scope"] = "the instance as given (no goal filled)"
    if args.output == "-" and args.json:
        raise MalformedInput("-o - and --json both write to standard output; choose one", "-o")
    if args.output:
        write_json(args.output, res)
    if args.json:
        print(json.dumps(res, sort_keys=True))
    else:
        print(f"check-theorem5: {summary_line(res)}")
    return EXIT[res["verdict"]]
