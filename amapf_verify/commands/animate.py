"""``amapf-verify animate INSTANCE PLAN -o FILE [--frames N] [--fps F]`` — an animation of any plan.

Sequential plans play one move after the other at unit speed; timed plans on their own times.  The plan is
certified first (exactly); agents in a violation are drawn red and ringed at the violation's time.  ``FILE``
ending in ``.gif`` gets a GIF (matplotlib's PillowWriter), anything else an HTML page with a time slider.
Exit 0 when the plan is certified, 1 when it is not (the animation is written either way: it shows why), 2 for
malformed input.
"""

from __future__ import annotations

import sys

from ..errors import EXIT_FAILED, EXIT_OK, MalformedInput
from ..outputs import input_argument, output_argument
from . import read_instance_and_plan


def add_arguments(parser) -> None:
    input_argument(parser, "instance", metavar="INSTANCE", help="instance JSON file, or embedded:NAME")
    input_argument(parser, "plan", metavar="PLAN", help="plan JSON file (sequential or timed)")
    output_argument(parser, "-o", "--output", metavar="FILE", required=True, help="animation file (.gif or .html)")
    parser.add_argument("--frames", type=int, default=120, help="number of frames (default 120)")
    parser.add_argument("--fps", type=int, default=20, help="frames per second (default 20)")


def run(args) -> int:
    from ..certify import certify
    from ..report.animation import animate

    if args.frames < 2 or args.fps < 1:
        raise MalformedInput("--frames must be ≥ 2 and --fps ≥ 1", "arguments")
    instance, plan = read_instance_and_plan(args.instance, args.plan)
    cert = certify(instance, plan, kernel="exact")
    fmt = animate(instance, plan, args.output, certificate=cert, frames=args.frames, fps=args.fps)
    word = "certified" if cert.certified else f"NOT certified ({len(cert.violations)} violation(s) marked)"
    print(f"animation ({fmt}, {args.frames} frames) written to {args.output}; plan {word}", file=sys.stderr)
    return EXIT_OK if cert.certified else EXIT_FAILED
