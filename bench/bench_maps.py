"""Benchmark on MovingAI maps (issue 10, item 6): import → plan (exact kernel) → certify, end to end.

Cases: ``room100`` (room-64-64-8, 100 agents), ``berlin20`` and ``berlin100`` (Berlin_1_256, 20 and 100 agents),
agents from the first rows of each map's ``-random-1.scen`` in order, radius 1/5 (the importer's default).  For each
case it reports the time of every phase — import (map + scenario → instance JSON), read (the instance parsed
exactly), plan (with the planner's own phases), the pre-write check (what ``amapf-verify plan`` runs before it
writes: the independent certifier on the plan JSON in memory, ``commands.plan._independent_check`` — the planner's
own ``check_moves`` is not part of the command, so it is not timed), write, certify (instance and plan read back from
the files, then the independent exact certifier, as ``amapf-verify check``) — each phase's share of the case, the
case against the 30 s target (issue 22; issue 10 asked for 60 s), the subtotal of the ``plan`` command (import and
check excluded), and the ratios between cases measured in this run (berlin100 / berlin20 is the agent
scaling on one map; berlin20 / room100 the map-size effect).

Without the scenario files, ``--draw SEED`` takes the agents from the importer's seeded draw instead
(``import_movingai(map, agents=N, seed=SEED)``; the report says so): other agents, so not comparable to a
``-random-1.scen`` run, but the same on every run.  ``--profile DIR`` writes a cProfile of every phase to
``DIR/CASE.PHASE.prof`` (and its top 25 functions by cumulative time to ``DIR/CASE.PHASE.txt``).

Each case runs in a child process so that one over ``--time-limit`` is stopped and reported with the phase it was
in, instead of hanging the run.  The maps are not in the repository: bench/maps/README.md says where they come
from.

    .venv/bin/python bench/bench_maps.py [--cases room100 berlin20 berlin100] [--time-limit 900] [--json]
                                         [--maps DIR] [--draw SEED] [--profile DIR]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

MAPS = ROOT / "bench" / "maps"
CASES = {"room100": ("room-64-64-8", 100), "berlin20": ("Berlin_1_256", 20), "berlin100": ("Berlin_1_256", 100)}
TARGET_SECONDS = 30.0  # issue 22: Berlin_1_256 with 100 agents end to end


# ----- one case (child process) -------------------------------------------------------------------------------
def run_case(name: str, maps: Path, out: Path, draw: "int | None" = None, profile: "Path | None" = None) -> None:
    """Run one case, printing one JSON line per finished phase on stdout (the parent reads them as they come)."""
    profiler = None

    def start_phase():
        nonlocal profiler
        if profile is not None:
            import cProfile

            profiler = cProfile.Profile()
            profiler.enable()
        return time.perf_counter()

    def report(**row):
        if profiler is not None:
            import io
            import pstats

            profiler.disable()
            profile.mkdir(parents=True, exist_ok=True)
            stem = f"{name}.{row['phase'].replace(' ', '_')}"
            profiler.dump_stats(profile / f"{stem}.prof")
            text = io.StringIO()
            pstats.Stats(profiler, stream=text).sort_stats("cumulative").print_stats(25)
            (profile / f"{stem}.txt").write_text(text.getvalue())
        print(json.dumps(row), flush=True)

    import planner
    from amapf_verify.certify import certify
    from amapf_verify.commands.plan import _independent_check
    from amapf_verify.importers.movingai import import_movingai
    from amapf_verify.jsonio import write_json
    from amapf_verify.model import load_instance, load_plan, plan_output_json

    stem, agents = CASES[name]
    out.mkdir(parents=True, exist_ok=True)
    inst_path, plan_path = out / f"{name}.instance.json", out / f"{name}.plan.json"

    t = start_phase()
    if draw is None:
        obj = import_movingai(maps / f"{stem}.map", maps / f"{stem}-random-1.scen", agents=agents)
    else:
        obj = import_movingai(maps / f"{stem}.map", agents=agents, seed=draw)
    write_json(inst_path, obj)
    obstacles = obj["obstacles"]
    rings = [o if isinstance(o, list) else o["shell"] for o in obstacles]
    holes = [h for o in obstacles if isinstance(o, dict) for h in o["holes"]]
    report(phase="import", seconds=time.perf_counter() - t, polygons=len(obstacles), holes=len(holes),
           vertices=sum(map(len, rings)) + sum(map(len, holes)), agents=len(obj["starts"]),
           skipped=obj["source"].get("skipped", 0),
           scenario=obj["source"].get("scen", f"seeded draw (seed {draw})"))

    t = start_phase()
    instance = load_instance(inst_path)
    report(phase="read", seconds=time.perf_counter() - t)

    t = start_phase()
    res = planner.plan(instance, algorithm="relaxed", kernel="exact", trace=False)
    report(phase="plan", seconds=time.perf_counter() - t, solved=res.solved, error=res.error,
           planner_phases={k: round(v, 3) for k, v in res.phases.items()}, steps=res.steps)
    if not res.solved:
        return

    t = start_phase()
    plan_json = plan_output_json(res.plan, instance)
    rejection = _independent_check(instance, plan_json)
    report(phase="pre-write check", seconds=time.perf_counter() - t, certified=rejection is None)

    t = start_phase()
    write_json(plan_path, plan_json)
    report(phase="write", seconds=time.perf_counter() - t)

    t = start_phase()
    cert = certify(load_instance(inst_path), load_plan(plan_path), kernel="exact")
    report(phase="certify", seconds=time.perf_counter() - t, certified=cert.certified,
           violations=len(cert.violations))


# ----- the run (parent) ---------------------------------------------------------------------------------------
def run_child(name: str, maps: Path, out: Path, time_limit: float, draw=None, profile=None) -> dict:
    """The case's phases as the child reported them; ``timed_out`` names the phase it was in when stopped."""
    cmd = [sys.executable, str(Path(__file__).resolve()), "--run-case", name, "--maps", str(maps), "--out", str(out)]
    cmd += [] if draw is None else ["--draw", str(draw)]
    cmd += [] if profile is None else ["--profile", str(profile)]
    start = time.perf_counter()
    child = subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True, cwd=ROOT)
    phases = []
    result = {"case": name, "phases": phases}
    try:
        import selectors

        sel = selectors.DefaultSelector()
        sel.register(child.stdout, selectors.EVENT_READ)
        buffer = ""
        while True:
            left = time_limit - (time.perf_counter() - start)
            if left <= 0:
                raise subprocess.TimeoutExpired(cmd, time_limit)
            if not sel.select(timeout=min(left, 5.0)):
                after = phases[-1]["phase"] if phases else "start"
                print(f"  {name}: {time.perf_counter() - start:7.1f} s, after {after}", file=sys.stderr, flush=True)
                continue
            chunk = child.stdout.readline()
            if not chunk:
                break
            buffer += chunk
            if buffer.endswith("\n"):
                row = json.loads(buffer)
                buffer = ""
                phases.append(row)
                print(f"  {name}: {row['phase']} {row['seconds']:.2f} s", file=sys.stderr, flush=True)
        child.wait()
        result["exit"] = child.returncode
    except subprocess.TimeoutExpired:
        child.kill()  # our own child, by its handle
        child.wait()
        done = phases[-1]["phase"] if phases else None
        result["timed_out"] = {"after_seconds": time_limit, "last_finished_phase": done}
    result["wall_seconds"] = time.perf_counter() - start
    return result


def summarize(results: list) -> list:
    lines = []
    totals = {}
    for r in results:
        phases = r["phases"]
        total = sum(p["seconds"] for p in phases)
        totals[r["case"]] = total if not r.get("timed_out") and r.get("exit") == 0 else None
        head = phases[0] if phases else {}
        lines.append(f"{r['case']}: {head.get('agents', '?')} agents, {head.get('polygons', '?')} obstacle polygons "
                     f"({head.get('vertices', '?')} vertices, {head.get('holes', '?')} holes), "
                     f"{head.get('skipped', '?')} scenario rows skipped ({head.get('scenario', '?')})")
        for p in phases:
            share = f"{100 * p['seconds'] / total:5.1f} %" if total else ""
            extra = {k: v for k, v in p.items() if k not in ("phase", "seconds", "polygons", "holes", "vertices",
                                                             "agents", "skipped", "scenario")}
            lines.append(f"  {p['phase']:13s} {p['seconds']:9.2f} s  {share}  {json.dumps(extra) if extra else ''}")
            if p["phase"] == "plan" and p.get("planner_phases"):
                # "first_iteration" overlaps the others (it is the first pass through them), so it is not summed
                rest = p["seconds"] - sum(v for k, v in p["planner_phases"].items() if k != "first_iteration")
                lines.append(f"  {'':13s} {rest:9.2f} s of the plan outside the planner's timed phases "
                             f"(free space and tangent graph set-up)")
        if r.get("timed_out"):
            t = r["timed_out"]
            lines.append(f"  STOPPED after {t['after_seconds']:.0f} s "
                         f"(last finished phase: {t['last_finished_phase']})")
        elif r.get("exit") != 0:
            lines.append(f"  FAILED (exit {r.get('exit')}): not planned or not certified, no verdict")
        else:
            verdict = phases[-1].get("certified")
            command = sum(p["seconds"] for p in phases if p["phase"] in ("read", "plan", "pre-write check", "write"))
            lines.append(f"  end to end {total:.2f} s = {total / TARGET_SECONDS:.2f} × the "
                         f"{TARGET_SECONDS:.0f} s target; certified: {verdict}; the plan command's share (read, "
                         f"plan, pre-write check, write) {command:.2f} s")
    for a, b, what in (("berlin100", "berlin20", "agents ×5 on Berlin"),
                       ("berlin20", "room100", "Berlin/20 vs room/100"),
                       ("berlin100", "room100", "Berlin vs room, 100 agents")):
        if totals.get(a) and totals.get(b):
            lines.append(f"ratio {a} / {b} ({what}): {totals[a] / totals[b]:.2f}")
    return lines


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", nargs="+", choices=sorted(CASES), default=list(CASES))
    ap.add_argument("--maps", type=Path, default=MAPS, help="folder with the .map and .scen files")
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "bench_maps",
                    help="where the instances and plans are written")
    ap.add_argument("--time-limit", type=float, default=900.0, metavar="SECONDS", help="per case (default 900)")
    ap.add_argument("--json", action="store_true", help="print the results as JSON")
    ap.add_argument("--draw", type=int, metavar="SEED",
                    help="agents from the importer's seeded draw instead of the -random-1.scen files")
    ap.add_argument("--profile", type=Path, metavar="DIR", help="write a cProfile of every phase to DIR")
    ap.add_argument("--run-case", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.run_case:
        try:
            run_case(args.run_case, args.maps, args.out, args.draw, args.profile)
        except Exception as exc:  # reported as the case's result (a failure, never a verdict), then exit 1
            print(json.dumps({"phase": "error", "seconds": 0.0, "error": f"{type(exc).__name__}: {exc}"[:300]}),
                  flush=True)
            return 1
        return 0
    exts = (".map",) if args.draw is not None else (".map", "-random-1.scen")
    missing = sorted({f"{CASES[c][0]}{ext}" for c in args.cases for ext in exts
                      if not (args.maps / f"{CASES[c][0]}{ext}").is_file()})
    if missing:
        print(f"bench_maps: missing in {args.maps}: {', '.join(missing)} (see bench/maps/README.md)", file=sys.stderr)
        return 2
    results = [run_child(c, args.maps, args.out, args.time_limit, args.draw, args.profile) for c in args.cases]
    if args.json:
        print(json.dumps(results, indent=1))
    else:
        print("\n".join(summarize(results)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
