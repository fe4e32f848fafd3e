"""`amapf-verify export discopygal INSTANCE [PLAN] -o SCENE.json` — write an instance as a DiscoPygal scene.

Numbers are written as exact decimal JSON numbers (a coordinate without a finite decimal expansion is an error),
a ``bounds`` box as four wall rectangles, a polygon with holes as triangles; with a PLAN, robot k goes from the
start to the goal of the plan's k-th move.  Importing the written scene gives back the instance's obstacles,
starts, goals and radius (docs/formats.md, "Import and export").  Exit 0 when written; 2 for malformed input.
"""

from __future__ import annotations

import sys

from ..errors import EXIT_OK
from ..jsonio import write_atomic
from ..model import load_plan
from ..outputs import input_argument, output_argument
from . import read_instance


def add_arguments(parser) -> None:
    sub = parser.add_subparsers(dest="format", metavar="FORMAT", required=True)
    dpg = sub.add_parser("discopygal", help="a DiscoPygal scene JSON",
                         description="an instance (and a plan's assignment) as a DiscoPygal scene JSON")
    input_argument(dpg, "instance", metavar="INSTANCE", help="instance JSON file")
    input_argument(dpg, "plan", metavar="PLAN", nargs="?", help="a plan of the instance: robots follow its assignment")
    output_argument(dpg, "-o", "--output", required=True, metavar="SCENE", stdout=True,
                    help="DiscoPygal scene JSON to write ('-': standard output)")


def run(args) -> int:
    from ..importers.discopygal import export_discopygal

    read_instance(args.instance)  # refuse what validate refuses, with its message
    if args.plan:
        load_plan(args.plan)  # the one plan reader (strict numbers)
    text = export_discopygal(args.instance, args.plan)
    write_atomic(args.output, text)
    print(f"{args.instance}{' with the assignment of ' + args.plan if args.plan else ''} -> {args.output}",
          file=sys.stderr if args.output == "-" else sys.stdout)
    return EXIT_OK
