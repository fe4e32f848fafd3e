"""`amapf-verify validate INSTANCE` — well-formedness, separation and clearance of an instance, exactly by default.

Exit 0 when valid; 1 when a requirement is violated (every violation is listed: which points, the exact distance
as text and as a float, the required bound); 2 when the input is malformed (one line: what and where).
"""

from __future__ import annotations

import json
import sys

from ..outputs import input_argument
from . import add_json_argument, add_kernel_argument


def add_arguments(parser) -> None:
    input_argument(parser, "instance", metavar="INSTANCE", help="instance JSON file")
    parser.add_argument("--separation", default="2sqrt3", metavar="2sqrt3|2sqrt2|4|ALGORITHM|VALUE",
                        help="least distance between any two starts/goals, in radii: 2sqrt3 (relaxed algorithm, "
                             "default), 2sqrt2 (last-exit), 4 (original), an algorithm's name (its requirement), "
                             "or an exact VALUE such as 2*sqrt(3), 3.3, 7/2")
    parser.add_argument("--clearance", default="sqrt5", metavar="sqrt5|VALUE",
                        help="least distance from any start/goal to an obstacle or the box sides, in radii "
                             "(default sqrt5, eq. 5)")
    add_kernel_argument(parser)
    add_json_argument(parser)


def run(args) -> int:
    from ..model.validation import validate

    result = validate(args.instance, separation=args.separation, clearance=args.clearance, kernel=args.kernel,
                      where=args.instance)
    if args.json:
        sys.stdout.write(json.dumps(result.to_json(), indent=1, ensure_ascii=False) + "\n")
    else:
        for v in result.violations:
            print(v.message())
        if result.valid:
            print(f"valid: separation ≥ {result.separation}·r and clearance ≥ {result.clearance}·r hold "
                  f"({result.kernel} kernel)")
        else:
            print(f"invalid: {len(result.violations)} violation(s) ({result.kernel} kernel)")
    return 0 if result.valid else 1
