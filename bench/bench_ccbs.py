"""Benchmark against real CCBS output (issue 20, item 6): run the CCBS binary, import its log, certify exactly.

Cases: the MovingAI maps room-32-32-4 and maze-32-32-4 (bench/maps/README.md says where they come from), an empty
16 × 16 grid (written here) and random dense roadmaps (written here, seeded); agent_size ∈ {0.25, √2/4, 0.5}
— √2/4 written as CCBS's own default prints, ``0.35355339059327379`` (%.17g), which is the decimal certified —
connectedness 2–5 on the grids, 5–20 agents.  Every run is seeded by its name (``random.Random(name)``), so the
same arguments give the same instances; CCBS's own search is deterministic.

For each run: CCBS with the config's ``timelimit``; then ``import ccbs`` (timed) and the exact certifier (timed) on
the imported pair, strict; then, when the strict verdict fails, the same check with ``--snap`` (durations within
10⁻⁹ of their section's exact length become that length), if this checker has it.  Runs whose log says no
solution are counted unsolved; a log written at the time limit is counted as timed out, and is checked too (CCBS
writes its last search node then).  The table: runs, solved, certified (strict / after --snap), violations by kind
with their depths in r, and the median import and check times.  Each run's files stay in ``--out``.

    .venv/bin/python bench/bench_ccbs.py --ccbs /path/to/CCBS [--runs-per-case 3] [--timelimit 10] [--out DIR]
                                        [--json] [--cases room maze empty roadmap]
"""

from __future__ import annotations

import argparse
import json
import os
import random
import statistics
import subprocess
import sys
import time
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

MAPS = ROOT / "bench" / "maps"
AGENT_SIZES = {"0.25": "0.25", "sqrt2/4": "0.35355339059327379", "0.5": "0.5"}
CONNECTEDNESS = (2, 3, 4, 5)
AGENTS = (5, 10, 15, 20)
GRID_MAPS = {"room": "room-32-32-4.map", "maze": "maze-32-32-4.map", "empty": None}
ROADMAP_NODES, ROADMAP_SIDE, ROADMAP_NEIGHBOURS = 120, 20, 8
#: check --snap's default (durations within 10⁻⁶ r of their length become it) and the --tolerance of the labelled
#: verdict "within TOL·r", both in units of r
SNAP = TOLERANCE = None  # set in main(), exact


def _exact(text: str):
    from gmpy2 import mpq

    return mpq(text)


# ----- writing CCBS inputs ---------------------------------------------------------------------------------------
def grid_rows(case: str) -> list:
    """Rows of 0/1 (1 blocked) for a grid case; the empty 16 × 16 grid is written here."""
    if GRID_MAPS[case] is None:
        return [[0] * 16 for _ in range(16)]
    path = MAPS / GRID_MAPS[case]
    if not path.exists():
        sys.exit(f"bench_ccbs: {path} is missing (bench/maps/README.md says where it comes from)")
    lines = path.read_text().splitlines()
    return [[0 if c in ".G" else 1 for c in row] for row in lines[4:] if row.strip()]


def write_grid_map(rows, path: Path) -> None:
    body = "\n".join(f"            <row>{' '.join(map(str, r))}</row>" for r in rows)
    path.write_text(f'<?xml version="1.0" ?>\n<root>\n    <map>\n        <width>{len(rows[0])}</width>\n'
                    f"        <height>{len(rows)}</height>\n        <grid>\n{body}\n        </grid>\n    </map>\n"
                    f"</root>\n")


def largest_component(rows) -> list:
    """Free cells (i, j) of the largest 4-connected component, in row-major order."""
    import numpy as np
    from scipy import ndimage

    labels, n = ndimage.label(np.array(rows) == 0)
    if n == 0:
        return []
    sizes = np.bincount(labels.ravel())[1:]
    keep = 1 + int(np.argmax(sizes))
    return [(int(i), int(j)) for i, j in np.argwhere(labels == keep)]


def roadmap(rng: random.Random):
    """Random dense roadmap: nodes uniform in a square (3 decimals), each joined both ways to its nearest
    neighbours; redrawn until connected.  Returns (node texts, exact points, edges)."""
    from fractions import Fraction

    while True:
        texts = [(f"{rng.uniform(0, ROADMAP_SIDE):.3f}", f"{rng.uniform(0, ROADMAP_SIDE):.3f}")
                 for _ in range(ROADMAP_NODES)]
        pts = [(Fraction(a), Fraction(b)) for a, b in texts]
        edges = set()
        for k, p in enumerate(pts):
            near = sorted((j for j in range(len(pts)) if j != k),
                          key=lambda j: ((pts[j][0] - p[0]) ** 2 + (pts[j][1] - p[1]) ** 2, j))
            for j in near[:ROADMAP_NEIGHBOURS]:
                edges |= {(k, j), (j, k)}
        seen, todo = {0}, [0]
        while todo:
            k = todo.pop()
            for a, b in edges:
                if a == k and b not in seen:
                    seen.add(b)
                    todo.append(b)
        if len(seen) == len(pts):
            return texts, pts, sorted(edges)


def write_roadmap(texts, edges, path: Path) -> None:
    nodes = "\n".join(f'    <node id="n{k}">\n      <data key="key0">{a},{b}</data>\n    </node>'
                      for k, (a, b) in enumerate(texts))
    es = "\n".join(f'    <edge id="e{k}" source="n{a}" target="n{b}">\n    </edge>' for k, (a, b) in enumerate(edges))
    path.write_text('<?xml version="1.0" encoding="UTF-8"?>\n<graphml xmlns="http://graphml.graphdrawing.org/xmlns">\n'
                    '  <key id="key0" for="node" attr.name="coords" attr.type="string" />\n'
                    '  <graph id="G" edgedefault="directed">\n' f"{nodes}\n{es}\n  </graph>\n</graphml>\n")


def separated(points, chosen, candidate, radius) -> bool:
    """The candidate is ≥ 2r from every chosen point, exactly (squared distances of rationals)."""
    x, y = points[candidate]
    return all((points[c][0] - x) ** 2 + (points[c][1] - y) ** 2 >= 4 * radius * radius for c in chosen)


def draw_agents(rng, sites: list, points: dict, count: int, radius) -> list:
    """``count`` (start, goal) pairs: distinct sites, starts pairwise ≥ 2r apart and goals too."""
    order = list(sites)
    rng.shuffle(order)
    starts, goals = [], []
    for s in order:
        if len(starts) < count and separated(points, starts, s, radius):
            starts.append(s)
    rng.shuffle(order)
    for g in order:
        if len(goals) < count and separated(points, goals, g, radius):
            goals.append(g)
    return list(zip(starts, goals))


def write_task(pairs, roadmap_case: bool, path: Path) -> None:
    if roadmap_case:
        rows = [f'    <agent start_id="{s}" goal_id="{g}"/>' for s, g in pairs]
    else:
        rows = [f'    <agent start_i="{s[0]}" start_j="{s[1]}" goal_i="{g[0]}" goal_j="{g[1]}"/>' for s, g in pairs]
    path.write_text('<?xml version="1.0" ?>\n<root>\n' + "\n".join(rows) + "\n</root>\n")


def write_config(agent_size: str, connectedness: int, timelimit: float, path: Path) -> None:
    path.write_text(f'<?xml version="1.0" ?>\n<root>\n    <algorithm>\n        <use_cardinal>true</use_cardinal>\n'
                    f"        <use_disjoint_splitting>true</use_disjoint_splitting>\n        <hlh_type>2</hlh_type>\n"
                    f"        <connectedness>{connectedness}</connectedness>\n"
                    f"        <focal_weight>1.0</focal_weight>\n"
                    f"        <agent_size>{agent_size}</agent_size>\n        <timelimit>{timelimit:g}</timelimit>\n"
                    f"        <precision>0.0000001</precision>\n    </algorithm>\n</root>\n")


# ----- one run ---------------------------------------------------------------------------------------------------
def runs(cases, per_case: int):
    """(name, case, size label, connectedness or None, agents) for every run, in a fixed order."""
    out = []
    for case in cases:
        for size in AGENT_SIZES:
            for conn in (CONNECTEDNESS if case != "roadmap" else (None,)):
                for k in range(per_case if case != "roadmap" else 4 * per_case):
                    agents = AGENTS[(k + (conn or 0)) % len(AGENTS)]
                    name = f"{case}-r{size.replace('/', '')}-c{conn or 'x'}-a{agents}-{k}"
                    out.append((name, case, size, conn, agents))
    return out


def prepare(run, out: Path, timelimit: float):
    from fractions import Fraction

    name, case, size, conn, agents = run
    rng = random.Random(name)
    radius = Fraction(AGENT_SIZES[size])
    folder = out / name
    folder.mkdir(parents=True, exist_ok=True)
    m, t, c = folder / "map.xml", folder / "task.xml", folder / "config.xml"
    if case == "roadmap":
        texts, pts, edges = roadmap(rng)
        write_roadmap(texts, edges, m)
        pairs = draw_agents(rng, list(range(len(pts))), dict(enumerate(pts)), agents, radius)
    else:
        rows = grid_rows(case)
        write_grid_map(rows, m)
        cells = largest_component(rows)
        pairs = draw_agents(rng, cells, {(i, j): (Fraction(j), Fraction(-i)) for i, j in cells}, agents, radius)
    write_task(pairs, case == "roadmap", t)
    write_config(AGENT_SIZES[size], conn or 2, timelimit, c)
    return folder, m, t, c, len(pairs)


def check_pair(inst_path: Path, plan_path: Path, snap=None, tolerance=None):
    """(certificate, seconds) for one imported pair, read as ``check`` reads it; ``snap`` and ``tolerance`` (units
    of r) as ``check --snap TOL`` and ``check --tolerance TOL`` apply them."""
    from amapf_verify.certify import certify
    from amapf_verify.commands import read_instance
    from amapf_verify.commands.check import snapped_plan
    from amapf_verify.model import load_plan

    t0 = time.perf_counter()
    instance, plan = read_instance(str(inst_path)), load_plan(str(plan_path))
    if snap is not None:
        plan, _ = snapped_plan(plan, instance, snap)
    cert = certify(instance, plan, tolerance=tolerance)
    return cert, time.perf_counter() - t0


def run_one(run, ccbs: str, out: Path, timelimit: float) -> dict:
    from amapf_verify.errors import MalformedInput
    from amapf_verify.importers.ccbs import import_ccbs
    from amapf_verify.jsonio import write_json

    name, case, size, conn, agents = run
    folder, m, t, c, placed = prepare(run, out, timelimit)
    row = {"name": name, "case": case, "size": size, "connectedness": conn, "agents": placed}
    t0 = time.perf_counter()
    try:
        proc = subprocess.run([ccbs, str(m), str(t), str(c)], capture_output=True, text=True, cwd=folder,
                              timeout=timelimit + 60)
        said = proc.stdout
    except subprocess.TimeoutExpired:
        said = ""
    row["ccbs_seconds"] = round(time.perf_counter() - t0, 3)
    row["ccbs_found"] = "Soulution found: true" in said  # sic: CCBS's own spelling
    log = folder / "task_log.xml"
    if not log.exists():
        row["status"] = "no log"
        return row
    t0 = time.perf_counter()
    try:
        result = import_ccbs(m, t, log, c)
    except MalformedInput as exc:
        row.update(status="not a solution", reason=exc.message)
        return row
    row["import_seconds"] = round(time.perf_counter() - t0, 4)
    row["status"] = "timed out" if result.warnings else "solved"
    inst, plan = folder / "run.json", folder / "run.plan.json"
    write_json(inst, result.instance)
    write_json(plan, result.plan)
    cert, seconds = _checked(row, "strict", inst, plan)
    if cert is None:
        return row
    row["check_seconds"] = round(seconds, 4)
    row["certified"] = cert.certified
    row["violations"] = _violations(cert)
    if not cert.certified:
        snapped, seconds = _checked(row, "snap", inst, plan, snap=SNAP)
        if snapped is None:
            return row
        row["snap_certified"] = snapped.certified
        row["snap_violations"] = _violations(snapped)
        row["snap_check_seconds"] = round(seconds, 4)
        if not snapped.certified:
            loose, _ = _checked(row, "tolerance", inst, plan, snap=SNAP, tolerance=TOLERANCE)
            if loose is not None:
                row["within_tolerance"] = loose.certified
    return row


def _checked(row: dict, stage: str, inst, plan, **kw):
    """check_pair, with an exact sign the kernel could not decide (check's exit 3) recorded, not raised."""
    from amapf_verify.numbers.exact import ExactnessError

    try:
        return check_pair(inst, plan, **kw)
    except ExactnessError as exc:
        row.setdefault("undecided", {})[stage] = str(exc)
        return None, None


def _violations(cert) -> list:
    return [{"check": v.check, "depth_r": v.depth_r, "agents": [v.agent, v.other_agent],
             "time": v.time} for v in cert.violations]


# ----- the table -------------------------------------------------------------------------------------------------
def _depths(rows, key="violations") -> str:
    by = defaultdict(list)
    for r in rows:
        for v in r.get(key, []):
            by[v["check"]].append(v["depth_r"])
    parts = []
    for check, depths in sorted(by.items()):
        known = [d for d in depths if d is not None]
        span = f", depth {min(known):.2g}–{max(known):.2g} r" if known else ""
        runs_with = sum(1 for r in rows if any(v["check"] == check for v in r.get(key, [])))
        parts.append(f"{check} ×{len(depths)} in {runs_with} runs{span}")
    return "; ".join(parts) or "—"


def table(rows: list, group) -> str:
    lines = ["| case | runs | solved | unsolved | certified | after --snap | within 1e-6 r | violations (strict) | "
             "violations after --snap | median import s | median check s |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    groups = defaultdict(list)
    for r in rows:
        groups[group(r)].append(r)
    for key in sorted(groups, key=str) + ["all"]:
        g = rows if key == "all" else groups[key]
        solved = [r for r in g if r.get("status") == "solved"]
        checked = [r for r in g if "check_seconds" in r]
        cert = sum(1 for r in solved if r.get("certified"))
        snap = sum(1 for r in solved if r.get("certified") or r.get("snap_certified"))
        loose = sum(1 for r in solved if r.get("certified") or r.get("snap_certified") or r.get("within_tolerance"))
        imp = [r["import_seconds"] for r in checked]
        chk = [r["check_seconds"] for r in checked]
        lines.append(f"| {key} | {len(g)} | {len(solved)} | {len(g) - len(solved)} | {cert} | {snap} | {loose} | "
                     f"{_depths(solved)} | {_depths(solved, 'snap_violations')} | "
                     f"{statistics.median(imp) if imp else 0:.3f} | {statistics.median(chk) if chk else 0:.3f} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ccbs", required=True,
                        help="path of the CCBS binary (built from PathPlanning/Continuous-CBS)")
    parser.add_argument("--cases", nargs="+", default=["room", "maze", "empty", "roadmap"],
                        choices=["room", "maze", "empty", "roadmap"])
    parser.add_argument("--runs-per-case", type=int, default=3,
                        help="runs per (map, agent_size, connectedness); roadmaps get 4× as many (no connectedness)")
    parser.add_argument("--timelimit", type=float, default=10, help="CCBS's timelimit in seconds (its config)")
    parser.add_argument("--out", default=str(ROOT / "out" / "bench_ccbs"), help="folder for every run's files")
    parser.add_argument("--json", action="store_true", help="print the per-run rows as JSON lines too")
    parser.add_argument("--resume", action="store_true",
                        help="keep the rows already in --out's runs.jsonl and run only the missing ones")
    parser.add_argument("--from-runs", metavar="RUNS.jsonl",
                        help="print the tables of a finished run's rows (its --out folder's runs.jsonl); runs nothing")
    args = parser.parse_args(argv)
    global SNAP, TOLERANCE
    SNAP, TOLERANCE = _exact("1e-6"), _exact("1e-6")
    if args.from_runs:
        rows = [json.loads(line) for line in Path(args.from_runs).read_text().splitlines() if line.strip()]
        report(rows)
        return 0
    if not os.access(args.ccbs, os.X_OK):
        sys.exit(f"bench_ccbs: {args.ccbs} is not an executable CCBS binary")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    todo = runs(args.cases, args.runs_per_case)
    if args.resume and (out / "runs.jsonl").exists():
        rows = [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines() if line.strip()]
        done = {r["name"] for r in rows}
        todo = [run for run in todo if run[0] not in done]
    t_all = time.perf_counter()
    with open(out / "runs.jsonl", "a" if args.resume else "w") as log:
        for k, run in enumerate(todo):
            row = run_one(run, args.ccbs, out, args.timelimit)
            rows.append(row)
            log.write(json.dumps(row) + "\n")
            log.flush()
            print(f"[{k + 1}/{len(todo)}] {row['name']}: {row['status']}"
                  + (f", certified {row['certified']}" if "certified" in row else ""), file=sys.stderr, flush=True)
    print(f"load: {os.getloadavg()[0]:.2f} (1-min average at the end); {len(rows)} runs in "
          f"{time.perf_counter() - t_all:.0f} s\n")
    report(rows)
    if args.json:
        for r in rows:
            print(json.dumps(r))
    return 0


def report(rows: list) -> None:
    print("By map and agent_size:\n")
    print(table(rows, lambda r: f"{r['case']} {r['size']}"))
    print("\nBy connectedness (grids) / roadmap:\n")
    print(table(rows, lambda r: f"c{r['connectedness']}" if r["connectedness"] else "roadmap"))
    undecided = [r["name"] for r in rows if r.get("undecided")]
    print(f"\nUndecided (an exact sign beyond the kernel's precision limit: check exits 3): {len(undecided)} "
          f"{undecided}")
    timed = [r for r in rows if r.get("status") == "timed out"]
    print(f"\nLogs written at the time limit (checked too): {len(timed)}, certified "
          f"{sum(1 for r in timed if r.get('certified'))}; violations: {_depths(timed)}")
    counts = Counter(r["status"] for r in rows)
    print(f"\nstatus: {dict(counts)}")


if __name__ == "__main__":
    raise SystemExit(main())
