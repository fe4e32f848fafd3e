"""``amapf-verify schedule INSTANCE PLAN -o TIMED [--json]`` — a concurrent schedule of a certified sequential plan.

The same paths, every robot starting as early as it safely can (``amapf_verify.schedule``); every time exact.  The
input plan is certified first: a plan ``check`` rejects gets no schedule (exit 1, the certificate's first
reason).  The timed plan is certified exactly before it is written; exit 1 and nothing written if it were not.
"""

from __future__ import annotations

import json
import sys

from ..errors import EXIT_FAILED, EXIT_OK
from ..jsonio import write_json
from ..outputs import input_argument, output_argument
from . import add_json_argument, read_instance_and_plan


def add_arguments(parser) -> None:
    input_argument(parser, "instance", metavar="INSTANCE", help="instance JSON file, or embedded:NAME")
    input_argument(parser, "plan", metavar="PLAN", help="sequential plan JSON file (any plan that check certifies)")
    output_argument(parser, "-o", "--output", metavar="TIMED", required=True, stdout=True,
                    help="where to write the timed plan ('-': standard output)")
    add_json_argument(parser)


def run(args) -> int:
    instance, plan = read_instance_and_plan(args.instance, args.plan)
    return schedule_and_write(instance, plan, args.output, args.json, "schedule")[0]


def schedule_and_write(instance, plan, output, as_json: bool, command: str, quiet: bool = False) -> tuple:
    """Schedule, certify, write; shared with ``plan --schedule``.  Prints the makespan row (on stdout as JSON
    with ``as_json``, on stderr unless ``quiet``); returns (exit code, row)."""
    from ..schedule import ScheduleRefused, schedule

    try:
        result = schedule(instance, plan)
    except ScheduleRefused as exc:
        print(f"amapf-verify {command}: {exc} (no schedule written)", file=sys.stderr)
        row = {"scheduled": False, "error": str(exc)}
        if as_json:
            print(json.dumps(row))
        return EXIT_FAILED, row
    row = result.summary()
    if not result.certificate.certified:  # a scheduler bug: never written
        v = result.certificate.violations[0]
        row.update(scheduled=False, error=f"the schedule failed the exact check: [{v.check}] {v.message}")
        print(f"amapf-verify {command}: {row['error']} (no schedule written)", file=sys.stderr)
        if as_json:
            print(json.dumps(row))
        return EXIT_FAILED, row
    write_json(output, result.plan.to_json("exact"))
    row["scheduled"] = True
    if as_json:
        print(json.dumps(row))
    elif not quiet:
        print(f"scheduled: {row['moves']} moves, makespan {row['makespan']:.6g} (lower bound max|γ| "
              f"{row['lower_bound']:.6g}, ratio {row['ratio']:.4f}; sequential Σ|γ| {row['sequential_time']:.6g}, "
              f"{row['speedup']:.2f}× faster), certified; {row['seconds_schedule']:.3f} s to schedule, "
              f"{row['seconds_certify']:.3f} s to certify", file=sys.stderr)
    return EXIT_OK, row
