"""`amapf-verify search` — hunt counterexamples near the constraint bounds (hypothesis targeted search).

    amapf-verify search --target collision|theorem5|decision|cost-bound|lemma
                        [--budget-seconds S | --max-examples N] [--seed N] [--separation VALUE]
                        [--algorithm relaxed|original] [--kernel ...] [--out DIR] [--json]
                        [--engine local|processes|dask] [--scheduler ADDRESS] [--workers N]

Exit codes: 0 no counterexample found, 1 counterexample(s) found (stored under ``--out``), 2 bad arguments.
"""

from __future__ import annotations

import sys

from ..errors import EXIT_FAILED, EXIT_OK, MalformedInput
from ..engines import positive_int as _positive_int
from ..model.constants import SEPARATION
from ..outputs import output_argument
from . import add_json_argument, add_kernel_argument

DEFAULT_MAX_EXAMPLES = 200


def _positive_float(text):
    import argparse
    import math

    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text!r}") from None
    if not (value > 0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text!r}")
    return value


def add_arguments(parser) -> None:
    from ..search import TARGETS

    parser.add_argument("--target", required=True, choices=TARGETS,
                        help="collision: a plan the exact certifier rejects; theorem5: no standalone goal; "
                             "decision: a float decision the exact re-check overturns; cost-bound: cost > lower "
                             "bound + 4mr; lemma: a step whose lemma hypotheses fail")
    budget = parser.add_mutually_exclusive_group()
    budget.add_argument("--budget-seconds", type=_positive_float, metavar="S",
                        help="search for S seconds (one hypothesis shard per core)")
    budget.add_argument("--max-examples", type=_positive_int, metavar="N",
                        help=f"examine N candidate instances (default {DEFAULT_MAX_EXAMPLES}; deterministic "
                             "for a seed)")
    parser.add_argument("--seed", type=int, default=0, help="seed of every random choice (default 0)")
    parser.add_argument("--separation", default=None, metavar="VALUE",
                        help="pairwise bound (units of r) the instances are generated at, exact: 2sqrt3, 4, 3.3 "
                             "(below the bound, to see what breaks), 7/2, ...; its square must be rational "
                             "(default: the algorithm's requirement, 2sqrt3 relaxed, 4 original)")
    parser.add_argument("--algorithm", choices=("relaxed", "original", "last-exit"), default="relaxed",
                        help="planner algorithm (default relaxed)")
    add_kernel_argument(parser, default="exact")
    output_argument(parser, "--out", kind="dir", default="search-results", metavar="DIR",
                        help="folder for counterexamples and hypothesis's example database (default "
                             "./search-results)")
    from ..engines import add_engine_arguments

    add_engine_arguments(parser)
    add_json_argument(parser)


def required_extras(args) -> list:
    needs = [("search", "search"), ("report", "search (pictures of the counterexamples)")]
    return needs + ([("sweep", "search --engine dask")] if getattr(args, "engine", "local") == "dask" else [])


def run(args) -> int:
    from ..search import TargetUnavailable
    from ..search.engine import result_json, run_search

    max_examples = args.max_examples
    if args.budget_seconds is None and max_examples is None:
        max_examples = DEFAULT_MAX_EXAMPLES
    from ..engines import engine_from_args, start

    separation = args.separation or SEPARATION[args.algorithm]
    engine = engine_from_args(args)
    # processes: run_search sizes the pool itself (one process per shard at most, in-process for one worker)
    executor = start(engine) if args.engine == "dask" else None
    workers = 1 if args.engine == "local" else args.workers
    try:
        result = run_search(args.target, max_examples=max_examples, budget_seconds=args.budget_seconds,
                            seed=args.seed, separation=separation, algorithm=args.algorithm,
                            kernel=args.kernel, out=args.out, workers=workers, executor=executor)
    except TargetUnavailable as exc:
        raise MalformedInput(str(exc), "--target") from None
    except ValueError as exc:
        if isinstance(exc, MalformedInput):
            raise
        raise MalformedInput(str(exc), "--separation" if "separation" in str(exc) else "arguments") from None
    finally:
        engine.close()
    if args.json:
        print(result_json(result))
    else:
        print(f"search --target {result['target']}: {result['verdict']} in {result['seconds']:.1f} s "
              f"(separation {result['separation']}, {result['algorithm']} algorithm, kernel {result['kernel']})")
        for c in result["counterexamples"]:
            where = c.get("files", {}).get("instance", "")
            print(f"  [{c['kind']}] m={c['m']} {c['summary'][:200]}" + (f"\n    stored: {where}" if where else ""))
        if not result["counterexamples"] and result.get("closest_margin") is not None:
            print(f"  closest candidate: margin {result['closest_margin']:.3g} (a counterexample has a margin below 0; "
                  "0 is touching, which is allowed)")
    sys.stdout.flush()
    return EXIT_FAILED if result["counterexamples"] else EXIT_OK

