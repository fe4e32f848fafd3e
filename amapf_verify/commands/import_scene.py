"""`amapf-verify import movingai|discopygal ...` — bring a scene of another tool in as an instance (the module is
not called ``import.py``: that is a Python keyword).

* ``import movingai MAP [SCEN] [--agents N] [--seed S] [--radius R] -o INSTANCE`` — a MovingAI grid map, agents
  from the scenario rows in order (rows that would reuse a cell, break clearance or separation, or join two
  components are skipped and counted), or ``--agents N`` pairs drawn with ``--seed`` when there is no scenario;
* ``import discopygal SCENE.json -o INSTANCE`` — a DiscoPygal scene of polygon obstacles and equal disc robots.

Exit 0 when the instance is written; 2 for a malformed file or bad arguments (one line: what and where).  The
formats and the choices made (symbols, coordinates, radius, numbers) are in docs/formats.md, "Import and export".
"""

from __future__ import annotations

import sys

from ..errors import EXIT_OK, MalformedInput
from ..jsonio import write_json
from ..outputs import input_argument, output_argument


def add_arguments(parser) -> None:
    sub = parser.add_subparsers(dest="format", metavar="FORMAT", required=True)
    mai = sub.add_parser("movingai", help="a MovingAI .map grid (and .scen scenario)",
                         description="a MovingAI .map grid; agents from a .scen, or --agents N drawn with --seed")
    input_argument(mai, "map", metavar="MAP", help="the .map file")
    input_argument(mai, "scen", metavar="SCEN", nargs="?", help="a .scen file: agents from its rows, in order")
    mai.add_argument("--agents", type=int, metavar="N",
                     help="number of agents: the first N usable scenario rows, or N pairs drawn without a scenario")
    mai.add_argument("--seed", type=int, default=0, metavar="S",
                     help="seed of the draw without a scenario (default 0)")
    mai.add_argument("--radius", default="1/5", metavar="R",
                     help="disc radius in cells, exact (decimal or p/q), 0 < R ≤ 1/2; the default 1/5 makes every "
                          "free-cell centre a valid start/goal of the relaxed algorithm")
    output_argument(mai, "-o", "--output", required=True, metavar="INSTANCE", stdout=True,
                    help="instance JSON to write ('-': standard output)")
    mai.set_defaults(_import=_run_movingai)

    dpg = sub.add_parser("discopygal", help="a DiscoPygal scene JSON",
                         description="a DiscoPygal scene: ObstaclePolygon obstacles, RobotDisc robots of one radius")
    input_argument(dpg, "scene", metavar="SCENE", help="the scene JSON file")
    output_argument(dpg, "-o", "--output", required=True, metavar="INSTANCE", stdout=True,
                    help="instance JSON to write ('-': standard output)")
    dpg.set_defaults(_import=_run_discopygal)


def run(args) -> int:
    obj, summary = args._import(args)
    write_json(args.output, obj)
    print(f"{summary} -> {args.output}", file=sys.stderr if args.output == "-" else sys.stdout)
    return EXIT_OK


def _run_movingai(args):
    from ..importers.movingai import import_movingai
    from ..model.instance import exact_rational

    if args.agents is not None and args.agents < 1:
        raise MalformedInput(f"must be at least 1, got {args.agents}", "--agents")
    radius = exact_rational(args.radius, "--radius")
    obj = import_movingai(args.map, args.scen, agents=args.agents, seed=args.seed, radius=radius)
    src = obj["source"]
    if args.scen is not None:
        reasons = ", ".join(f"{n} {why}" for why, n in src["skipped_by_reason"].items())
        why = f": {reasons}" if reasons else ""
        how = f"{len(src['rows'])} agents from {args.scen} ({src['skipped']} rows skipped{why})"
    else:
        how = f"{args.agents} agents drawn with seed {args.seed}"
    return obj, f"{src['map']}: {_obstacle_text(obj['obstacles'])}; {how}"


def _run_discopygal(args):
    from ..importers.discopygal import import_discopygal

    obj = import_discopygal(args.scene)
    return obj, f"{args.scene}: {_obstacle_text(obj['obstacles'])}; {len(obj['starts'])} robots"


def _obstacle_text(obstacles) -> str:
    holes = sum(len(o["holes"]) for o in obstacles if isinstance(o, dict))
    return f"{len(obstacles)} obstacle polygons" + (f" ({holes} hole{'s' if holes > 1 else ''})" if holes else "")
