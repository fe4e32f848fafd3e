"""`amapf-verify sweep` — plan → certify → re-check → per-run lemma checks over many instances, on any engine.

    amapf-verify sweep (--instances DIR | --movingai MAP [SCEN] --agents 10,20,40 |
                        --generate [--family hex|wrap-tiles|wrap-tiles-6|wrap-tiles-corners] --m 4,8,16
                                   --separation 2sqrt3,3.3 [--clearance sqrt5,...] [--obstacles 0,2] [--seeds N])
                       [--algorithm relaxed|original] [--kernel K] [--allow-below-bound]
                       [--engine local|processes|dask] [--scheduler ADDRESS] [--workers N] --out DIR

Writes ``DIR/results.jsonl`` (one line per run as it finishes: an interrupted sweep run again with the same
arguments resumes from it), ``DIR/results.parquet`` (pyarrow installed) or ``DIR/results.csv``, ``DIR/plots/`` and
``DIR/sweep.json``.  Exit 0 when every run that ran is verified, 1 when a run was not verified, unsolved, crashed
or lost, 2 for bad arguments.  See docs/sweep.md.
"""

from __future__ import annotations

import sys

from ..errors import EXIT_FAILED, EXIT_OK, MalformedInput
from ..outputs import input_argument, output_argument
from . import add_kernel_argument


def _list(text: str, what: str, kind=str) -> list:
    items = [t.strip() for t in str(text).split(",") if t.strip()]
    if not items:
        raise MalformedInput("expected a comma-separated list", f"--{what}")
    out = []
    for t in items:
        if kind is int:
            try:
                v = int(t)
            except ValueError:
                raise MalformedInput(f"expected integers, got {t!r}", f"--{what}") from None
            if v < (0 if what == "obstacles" else 1):
                raise MalformedInput(f"out of range: {t!r}", f"--{what}")
            out.append(v)
        else:
            out.append(t)
    return out


def required_extras(args) -> list:
    needs = [("report", "sweep (its plots)")]
    return needs + ([("sweep", "sweep --engine dask")] if getattr(args, "engine", "local") == "dask" else [])


def add_arguments(parser) -> None:
    from ..engines import add_engine_arguments

    source = parser.add_mutually_exclusive_group(required=True)
    input_argument(source, "--instances", metavar="DIR", help="a folder of instance JSON files: one run each")
    input_argument(source, "--movingai", nargs="+", metavar=("MAP", "SCEN"),
                        help="a MovingAI .map (and .scen): one run per --agents count")
    source.add_argument("--generate", action="store_true",
                        help="a grid of generated tight packings: one run per (m, separation, clearance, "
                             "obstacles, seed)")
    parser.add_argument("--agents", default=None, metavar="N,N,...",
                        help="agent counts for --movingai (first usable .scen rows, or a seeded draw)")
    # generate.FAMILIES's names (not imported here: that loads hypothesis; a test keeps the two equal)
    parser.add_argument("--family", default="hex",
                        choices=("hex", "wrap-tiles", "wrap-tiles-6", "wrap-tiles-corners"),
                        help="generator family for --generate: hex (tight hexagonal packings with rectangles), "
                             "wrap-tiles (wrap motifs tiled on the packing, mixed polygons between them: the "
                             "last-exit plans turn round filled goals), wrap-tiles-6 (the motif whose step-6 move "
                             "turns round one) or wrap-tiles-corners (motifs with a polygon whose corner is wrapped "
                             "too); docs/sweep.md (default hex)")
    parser.add_argument("--m", default="4,8", metavar="M,M,...", help="agent counts for --generate (default 4,8)")
    parser.add_argument("--separation", default="2sqrt3,3.3", metavar="S,S,...",
                        help="separations for --generate, exact (2sqrt3, 3.3, 4, 7/2; default 2sqrt3,3.3)")
    parser.add_argument("--clearance", default="sqrt5", metavar="C,C,...",
                        help="clearances from obstacles for --generate (default sqrt5)")
    parser.add_argument("--obstacles", default="0", metavar="K,K,...",
                        help="obstacles per generated instance: rectangles (hex), mixed polygons between the "
                             "tiles (wrap-tiles) (default 0)")
    parser.add_argument("--seeds", type=int, default=5, metavar="N",
                        help="seeds 0..N-1 per combination (--generate; --movingai without SCEN) (default 5)")
    parser.add_argument("--radius", default="1/5", metavar="R", help="disc radius in cells for --movingai")
    parser.add_argument("--algorithm", choices=("relaxed", "original", "last-exit"), default="relaxed",
                        help="planner algorithm (default relaxed)")
    add_kernel_argument(parser, default="exact")
    parser.add_argument("--allow-below-bound", action="store_true",
                        help="also plan instances below the algorithm's separation/clearance requirement (the "
                             "planner's requirement check skipped); without it they are recorded as "
                             "'below bound, not run'")
    parser.add_argument("--table", choices=("auto", "parquet", "csv"), default="auto",
                        help="results table format (auto: Parquet when pyarrow is installed, else CSV)")
    add_engine_arguments(parser)
    output_argument(parser, "--out", kind="dir", required=True, metavar="DIR",
                    help="output folder (resumed if it has results)")
    parser.add_argument("--quiet", action="store_true", help="no progress on stderr")


def build_tasks(args) -> list:
    from ..sweep import tasks as T

    common = (args.algorithm, args.kernel, args.allow_below_bound)
    if args.family != "hex" and not args.generate:
        raise MalformedInput("--family chooses the generator of --generate", "--family")
    if args.instances:
        return T.folder_tasks(args.instances, *common)
    if args.movingai:
        return _movingai_tasks(args, common)
    if args.seeds < 1:
        raise MalformedInput(f"must be at least 1, got {args.seeds}", "--seeds")
    return T.generated_tasks(_list(args.m, "m", int), _list(args.separation, "separation"),
                             _list(args.clearance, "clearance"), _list(args.obstacles, "obstacles", int),
                             args.seeds, *common, family=args.family)


def _movingai_tasks(args, common) -> list:
    from pathlib import Path

    from ..model import Instance
    from ..model.instance import exact_rational
    from ..sweep import tasks as T

    try:
        from ..importers.movingai import import_movingai
    except ImportError:
        raise MalformedInput("the MovingAI importer (amapf_verify.importers.movingai) is not installed",
                             "--movingai") from None
    if len(args.movingai) > 2:
        raise MalformedInput("give MAP and at most one SCEN", "--movingai")
    if args.agents is None:
        raise MalformedInput("--movingai needs --agents N,N,...", "--agents")
    map_path = args.movingai[0]
    scen = args.movingai[1] if len(args.movingai) == 2 else None
    radius = exact_rational(args.radius, "--radius")
    if args.seeds < 1:
        raise MalformedInput(f"must be at least 1, got {args.seeds}", "--seeds")
    named = []
    for n in _list(args.agents, "agents", int):
        # the first n usable rows of the scenario; without one, n pairs drawn with each seed
        for seed in ([None] if scen is not None else range(args.seeds)):
            obj = import_movingai(map_path, scen, agents=n, seed=seed or 0, radius=radius)
            name = f"{Path(map_path).stem}-agents{n}" + ("" if seed is None else f"-seed{seed}")
            named.append((name, Instance.from_json(obj, map_path), seed))
    return T.instance_tasks(named, "movingai", *common)


def run(args) -> int:
    from ..engines import engine_from_args, start
    from ..sweep import run_sweep
    from ..progress import bar

    tasks = build_tasks(args)
    engine = engine_from_args(args)
    progress = bar(len(tasks), "sweep", unit="run", interval=10.0, enabled=not args.quiet)
    meta = {"algorithm": args.algorithm, "kernel": args.kernel, "allow_below_bound": args.allow_below_bound,
            "command": "amapf-verify " + " ".join(sys.argv[1:]) if sys.argv[1:] else None}
    import signal

    def _terminate(signum, frame):  # a batch system's SIGTERM stops the sweep like Ctrl-C: engine closed, resumable
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        with start(engine):
            summary = run_sweep(tasks, args.out, engine, progress=progress, table_format=args.table, meta=meta)
    except KeyboardInterrupt:
        progress.close()
        from ..sweep.store import ResultStore

        done = len(ResultStore(args.out).finished())
        print(f"amapf-verify sweep: interrupted with {done} runs in {args.out}/results.jsonl; run the same command "
              "again to resume", file=sys.stderr)
        raise
    finally:
        signal.signal(signal.SIGTERM, previous)
    s = summary["status"]
    print(f"sweep: {summary['runs']} runs — {s['verified']} verified, {s['not verified']} not verified, "
          f"{s['unsolved']} unsolved, {s['below bound, not run']} below bound not run, {s['error']} errors, "
          f"{s['lost']} lost ({summary['this_session']['resumed']} resumed) -> {args.out}")
    for g in summary["by_separation"]:
        if g["separation"]:
            print(f"  separation {g['separation']}: {g['solved']}/{g['runs']} solved, {g['certified']} certified, "
                  f"{g['verified']} verified, {g['below_bound']} below bound")
    if summary["time_fit"]:
        print(f"  time per run ≈ m^{summary['time_fit']['exponent']:.2f}")
    inc = summary["incidents"]
    if inc["lost_workers"] or inc["failed_attempts"] or inc["failed_tasks"]:
        print(f"  engine: {engine.incidents.summary()}")
    sys.stdout.flush()
    bad = s["not verified"] + s["unsolved"] + s["error"] + s["lost"]
    return EXIT_FAILED if bad else EXIT_OK
