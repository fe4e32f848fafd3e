"""`amapf-verify import movingai|discopygal ...` — bring a scene of another tool in as an instance (the module is
not called ``import.py``: that is a Python keyword).

* ``import movingai MAP [SCEN] [--agents N] [--seed S] [--radius R] -o INSTANCE`` — a MovingAI grid map, agents
  from the scenario rows in order (rows that would reuse a cell, break clearance or separation, or join two
  components are skipped and counted), or ``--agents N`` pairs drawn with ``--seed`` when there is no scenario;
* ``import discopygal SCENE.json -o INSTANCE`` — a DiscoPygal scene of polygon obstacles and equal disc robots;
* ``import ccbs MAP.xml TASK.xml LOG.xml [--config CONFIG.xml] [--radius R] -o INSTANCE --plan PLAN`` — a CCBS run
  (grid or roadmap, its task and its log) as an instance and a labeled timed plan;
* ``import tracks FILE.csv --instance INSTANCE -o PLAN`` — waypoint tracks (``agent,t,x,y`` rows, linear in
  between) as a labeled timed plan for an existing instance.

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

    cc = sub.add_parser("ccbs", help="a CCBS run: map, task and log XML",
                        description="a CCBS (Continuous-CBS) run: its grid or roadmap map, its task and its log, as "
                                    "an instance and a labeled timed plan (times rebuilt exactly from the durations)")
    input_argument(cc, "map", metavar="MAP", help="the CCBS map XML (grid <root><map> or GraphML roadmap)")
    input_argument(cc, "task", metavar="TASK", help="the CCBS task XML (the agents' starts and goals)")
    input_argument(cc, "log", metavar="LOG", help="the log CCBS wrote (TASK_log.xml)")
    input_argument(cc, "--config", metavar="CONFIG", help="the CCBS config XML: agent_size, connectedness, timelimit")
    cc.add_argument("--radius", metavar="R",
                    help="agent radius, exact (decimal or p/q), when the config gives no agent_size")
    output_argument(cc, "-o", "--output", required=True, metavar="INSTANCE", help="instance JSON to write")
    output_argument(cc, "--plan", required=True, metavar="PLAN", help="timed plan JSON to write")
    cc.set_defaults(_import=_run_ccbs)

    tr = sub.add_parser("tracks", help="waypoint tracks CSV (agent,t,x,y) for an instance",
                        description="waypoint tracks: a CSV with columns agent,t,x,y, one row per waypoint, linear "
                                    "in between; agent k is the instance's start k and must end at its goal k")
    input_argument(tr, "tracks", metavar="FILE", help="the CSV file")
    input_argument(tr, "--instance", required=True, metavar="INSTANCE",
                   help="the instance the tracks are for (radius, starts, goals, obstacles)")
    output_argument(tr, "-o", "--output", required=True, metavar="PLAN", stdout=True,
                    help="timed plan JSON to write ('-': standard output)")
    tr.set_defaults(_import=_run_tracks)


def run(args) -> int:
    obj, summary = args._import(args)
    if isinstance(obj, tuple):  # an instance and its plan: the plan first, so a written instance has its plan
        obj, plan = obj
        write_json(args.plan, plan)
        write_json(args.output, obj)
        print(f"{summary} -> {args.output}, {args.plan}")
        return EXIT_OK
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


def _run_ccbs(args):
    from ..importers.ccbs import grid_moves, import_ccbs
    from ..model.instance import exact_rational

    radius = exact_rational(args.radius, "--radius") if args.radius is not None else None
    result = import_ccbs(args.map, args.task, args.log, args.config, radius=radius)
    for warning in result.warnings:
        print(f"amapf-verify import: warning: {warning}", file=sys.stderr)
    src, plan = result.instance["source"], result.plan
    pieces = [p for m in plan["moves"] for p in m["path"]["pieces"]]
    waits = sum(1 for p in pieces if "wait" in p)
    if src["kind"] == "grid":
        where = (f"{src['width']}×{src['height']} grid ({_obstacle_text(result.instance['obstacles'])}), "
                 f"{len(grid_moves(src['connectedness']))}-connected")
    else:
        where = f"roadmap of {src['nodes']} nodes, {src['edges']} edges"
    summary = (f"{src['map']}: {where}; {len(plan['moves'])} labeled agents, {len(pieces)} sections "
               f"({waits} waits); radius {result.instance['radius']} from {result.radius_source}")
    return (result.instance, plan), summary


def _run_tracks(args):
    from ..importers.tracks import import_tracks
    from . import read_instance

    plan = import_tracks(args.tracks, read_instance(args.instance))
    pieces = [p for m in plan["moves"] for p in m["path"]["pieces"]]
    return plan, (f"{args.tracks}: {len(plan['moves'])} labeled agents, {len(pieces)} pieces "
                  f"({sum(1 for p in pieces if 'wait' in p)} waits), radius {plan['radius']} from {args.instance}")


def _obstacle_text(obstacles) -> str:
    holes = sum(len(o["holes"]) for o in obstacles if isinstance(o, dict))
    return f"{len(obstacles)} obstacle polygons" + (f" ({holes} hole{'s' if holes > 1 else ''})" if holes else "")
