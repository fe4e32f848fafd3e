"""Filled-goal-wrap evidence for the last-exit algorithm (issue 18 item 4) at σ₀ = 2√2·r: how often plans turn
round filled goals (arcs of radius 2r), the wrap motifs behind ``sweep --generate --family wrap-tiles*``, a
MovingAI-derived scene, the comparison with ``relaxed`` at 2√3, and the report tables (docs/proofs.md,
"Filled-goal wraps at σ₀").

Why wraps are rare.  A goal is filled only when it is standalone — no path of the current assignment comes within
2r of it — and after a step 5 the rest of the assignment is kept (it stays in F and optimal).  So a path turns
round a filled goal only when it was planned *after* a step-6 move re-solved the assignment (the displaced agent
j, and whoever the augmenting path re-assigns).  ``--survey`` measures it on every candidate of several designs
(no selection): the sweep's hexagonal packings, a *goal wall* (a row of goals between the start block and more
goals; in a corridor; with mixed polygons behind it), a field of start–goal *pillars* crossed by a stream, a
*mixed block* of starts and goals with a far block, the ``wrap-tiles`` families, and the last-exit sweep's strategy
families.  ``--find-motifs`` re-runs the seeded searches that found ``WRAP_MOTIFS``, ``WRAP6_MOTIFS`` and
``WRAP_CORNER_MOTIFS`` (amapf_verify/sweep/generate.py).

Every instance is a hexagonal packing whose nearest-neighbour distances lie in [σ·r, σ·r + 10⁻⁶·r] (σ² = 8; 12 for
the comparison), polygons at clearance ≥ √5·r from every centre, validated exactly.  Seeded (``random.Random`` of
a string): the same arguments give the same instances and JSON.  Float geometry (shapely) only pre-filters
candidate sites; the exact validator decides.

    .venv/bin/python bench/sweep_wraps.py --survey survey.json --m 10,16,24,32,48 --seeds 8 --drawn 40
    .venv/bin/python bench/sweep_wraps.py --movingai M-instances --m 100,128 --seeds 6
    .venv/bin/python bench/sweep_wraps.py --compare compare.json --m 10,16,24,32 --seeds 5
    .venv/bin/python bench/sweep_wraps.py --tabulate A B D E E2 M --json reports/sweep-last-exit/wraps.json \\
        --markdown reports/sweep-last-exit/wraps.md --runs-csv reports/sweep-last-exit/wraps-runs.csv \\
        --survey-json survey.json --compare-json compare.json

(A, B, … are ``amapf-verify sweep`` output folders; the commands are in docs/proofs.md.)
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import random
import sys
import time
from pathlib import Path

import hypothesis  # noqa: F401  (first: its entry point imports our strategies)
from gmpy2 import mpq

import planner
from amapf_verify import strategies as S
from amapf_verify.model import Instance
from amapf_verify.model.validation import validate
from amapf_verify.sweep.generate import WRAP_MOTIFS, family_instance, generated_instance, mixed_polygon
from amapf_verify.sweep.run import filled_goal_wraps

SEPARATION = {8: "2*sqrt(2)", 12: "2*sqrt(3)"}
#: centre-to-wall distance of the corridor walls: 23/10 > √5 (a rational just above the clearance)
WALL_GAP = mpq(23, 10)


def _lattice(sep_sq):
    a, c = S._hex_spacing(mpq(sep_sq), mpq(1), 6, 0)
    return a, c


def _site(i, k, a, c):
    return (i * a + (a / 2 if k % 2 else 0), k * c)


def _clear(sites, polys, margin=1e-6):
    """Sites at float distance > √5 + margin from every polygon (a filter; the exact validator decides)."""
    if not polys:
        return list(sites)
    from shapely.geometry import Point, Polygon
    from shapely.ops import unary_union

    union = unary_union([Polygon([(float(px), float(py)) for px, py in p]) for p in polys])
    c = 5 ** 0.5 + margin
    return [p for p in sites if union.distance(Point(float(p[0]), float(p[1]))) > c]


def _valid(inst, sep_sq) -> bool:
    return validate(inst, separation=SEPARATION[sep_sq], clearance="sqrt(5)", kernel="exact").valid


def _random_polygons(rng, n, x_first, cols, inset, rows, a, c) -> list:
    """``n`` mixed polygons (kind, centre on a quarter-step grid ``inset`` quarters inside columns ``x_first`` …
    ``x_first + cols`` and rows 1 … rows − 1, size 1 … 2) drawn from ``rng``."""
    polys = []
    for _ in range(n):
        kind = rng.choice(("triangle", "rotated", "L"))
        px = (x_first + mpq(rng.randint(inset, 4 * cols - inset), 4)) * a
        py = mpq(rng.randint(4, 4 * rows - 4), 4) * c
        polys.append(mixed_polygon(kind, (px, py), mpq(rng.randint(4, 8), 4)))
    return polys


def goal_wall(m: int, seed: int, sep_sq: int = 8, corridor: bool = False, polygons: int = 0):
    """Starts in a block on the left; a *goal wall* — one column of the packing (two from m = 24) — one empty
    column to the right of it; the remaining goals behind the wall.  ``corridor``: walls above and below at
    23/10·r from the outer rows (the row's ends are closed).  ``polygons``: mixed polygons among the goals
    behind.  None when the exact validator rejects the draw."""
    rng = random.Random(f"goal-wall {m} {seed} {sep_sq} {corridor} {polygons}")
    a, c = _lattice(sep_sq)
    rows = max(5, int(1.1 * math.sqrt(m)) + rng.randint(1, 3))
    wall_cols = 1 if m < 24 else 2
    wall_n = min(wall_cols * rows, (2 * m) // 3)
    depth = -(-m * 10 // (7 * rows))  # the start block: 70 % of its sites taken
    behind_n = m - wall_n
    behind_cols = -(-behind_n * 2 // rows) + 2 + (2 if polygons else 0)
    x_wall = depth + 1
    x_behind = x_wall + wall_cols + 1
    starts_all = [_site(i, k, a, c) for k in range(rows) for i in range(depth)]
    wall_all = [_site(i, k, a, c) for k in range(rows) for i in range(x_wall, x_wall + wall_cols)]
    behind_all = [_site(i, k, a, c) for k in range(rows) for i in range(x_behind, x_behind + behind_cols)]
    polys = _random_polygons(rng, polygons, x_behind, behind_cols, 2, rows, a, c)
    behind_all = _clear(behind_all, polys)
    if len(behind_all) < behind_n:
        return None
    first = rng.randint(0, len(wall_all) - wall_n)
    wall = sorted(wall_all, key=lambda p: (p[1], p[0]))[first:first + wall_n]
    starts = rng.sample(starts_all, m)
    goals = wall + rng.sample(behind_all, behind_n)
    if corridor:
        ys = [p[1] for p in starts_all]
        x0, x1 = -3 * a, (x_behind + behind_cols + 2) * a
        lo, hi = min(ys) - WALL_GAP, max(ys) + WALL_GAP
        polys = polys + [[(x0, lo - 2), (x1, lo - 2), (x1, lo), (x0, lo)],
                         [(x0, hi), (x1, hi), (x1, hi + 2), (x0, hi + 2)]]
    name = f"goal-wall m={m} seed={seed} corridor={corridor} polygons={polygons}"
    inst = Instance(starts=starts, goals=goals, obstacles=polys, radius=mpq(1), name=name)
    return inst if _valid(inst, sep_sq) else None


def pillars(m: int, seed: int, sep_sq: int = 8, spacing: int = 3, polygons: int = 0):
    """A stream through a field of *pillars*: a start block on the left, a goal block on the right, and between
    them a field of start-goal pairs one lattice step apart (a goal with its own start beside it), every
    ``spacing``-th column and every second row.  The pairs whose goal no stream path passes are filled early;
    the stream's step-6 moves re-solve the assignment, and re-routed stream paths cross the filled pillars.
    About a third of the agents are pillars.  ``polygons``: mixed polygons in the field."""
    rng = random.Random(f"pillars {m} {seed} {sep_sq} {spacing} {polygons}")
    a, c = _lattice(sep_sq)
    rows = max(5, int(0.8 * math.sqrt(m)) + rng.randint(1, 3))
    n_pillars = m // 3
    field_cols = spacing * max(2, -(-n_pillars * 2 // (rows - 1)))
    n_stream = m - n_pillars
    depth = -(-n_stream * 10 // (7 * rows))
    x_field, x_goals = depth + 1, depth + 2 + field_cols
    starts_all = [_site(i, k, a, c) for k in range(rows) for i in range(depth)]
    goals_all = [_site(i, k, a, c) for k in range(rows) for i in range(x_goals, x_goals + depth)]
    polys = _random_polygons(rng, polygons, x_field, field_cols, 4, rows, a, c)
    pairs = []
    for k in range(0, rows - 1, 2):
        for i in range(x_field + rng.randint(0, spacing - 1), x_field + field_cols - 1, spacing):
            g = _site(i, k, a, c)
            s = _site(i + 1, k, a, c) if rng.random() < 0.5 else _site(i, k + 1, a, c)
            if len(_clear([g, s], polys)) == 2:
                pairs.append((s, g))
    if len(pairs) < n_pillars:
        return None
    pairs = rng.sample(pairs, n_pillars)
    starts = rng.sample(starts_all, n_stream) + [s for s, _ in pairs]
    goals = rng.sample(goals_all, n_stream) + [g for _, g in pairs]
    name = f"pillars m={m} seed={seed} spacing={spacing} polygons={polygons}"
    inst = Instance(starts=starts, goals=goals, obstacles=polys, radius=mpq(1), name=name)
    return inst if _valid(inst, sep_sq) else None


def mixed_block(m: int, seed: int, sep_sq: int = 8, far: float = 0.25, occupancy: float = 0.8, gap: int = 3,
                polygons: int = 0):
    """A block of the packing holding starts *and* goals (a fraction ``occupancy`` of its sites, mixed at
    random) and a fraction ``far`` of the goals in a far block ``gap`` columns to the right.  The far-bound
    paths cross the block's front and meet its starts: step 6 gives the far goal to the front agent and the
    displaced agent is re-routed to a goal inside the block, among goals filled early (no stream path passed
    them).  ``polygons``: mixed polygons in the gap."""
    rng = random.Random(f"mixed-block {m} {seed} {sep_sq} {far} {occupancy} {gap} {polygons}")
    a, c = _lattice(sep_sq)
    n_far = max(1, int(far * m))
    n_block = 2 * m - n_far
    sites_needed = math.ceil(n_block / occupancy)
    rows = max(4, int(math.sqrt(sites_needed)) + rng.randint(-1, 1))
    depth = -(-sites_needed // rows)
    block = [_site(i, k, a, c) for k in range(rows) for i in range(depth)]
    x_far = depth + gap
    far_cols = -(-n_far * 10 // (7 * rows)) + 1
    far_all = [_site(i, k, a, c) for k in range(rows) for i in range(x_far, x_far + far_cols)]
    polys = []
    for _ in range(polygons):
        kind = rng.choice(("triangle", "rotated", "L"))
        px = (depth + mpq(rng.randint(2, 4 * gap - 6), 4)) * a
        py = mpq(rng.randint(0, 4 * rows), 4) * c
        polys.append(mixed_polygon(kind, (px, py), mpq(rng.randint(3, 6), 4)))
    block, far_all = _clear(block, polys), _clear(far_all, polys)
    if len(block) < n_block or len(far_all) < n_far:
        return None
    chosen = rng.sample(block, n_block)
    starts, goals = chosen[:m], chosen[m:] + rng.sample(far_all, n_far)
    name = f"mixed-block m={m} seed={seed} far={far} occupancy={occupancy} polygons={polygons}"
    inst = Instance(starts=starts, goals=goals, obstacles=polys, radius=mpq(1), name=name)
    return inst if _valid(inst, sep_sq) else None


def hexagonal(m: int, seed: int, sep_sq: int = 8, obstacles: int = 0):
    """The sweep's generated packing (``amapf_verify.sweep.generate``)."""
    return generated_instance(m, SEPARATION[sep_sq], "sqrt(5)", obstacles, seed)


#: (family, generator, its keyword arguments); m is drawn per candidate from the family's m list
FAMILIES = {
    "wall": (goal_wall, {}),
    "wall-corridor": (goal_wall, {"corridor": True}),
    "wall-polygons": (goal_wall, {"polygons": 2}),
    "pillars": (pillars, {}),
    "wrap-tiles": (lambda m, seed, sep_sq, obstacles=0: family_instance("wrap-tiles", m, SEPARATION[sep_sq],
                                                                       "sqrt(5)", obstacles, seed), {}),
    "wrap-tiles-polygons": (lambda m, seed, sep_sq, obstacles=0: family_instance(
        "wrap-tiles", m, SEPARATION[sep_sq], "sqrt(5)", obstacles, seed), {"obstacles": 6}),
    "wrap-tiles-6": (lambda m, seed, sep_sq, obstacles=0: family_instance(
        "wrap-tiles-6", m, SEPARATION[sep_sq], "sqrt(5)", obstacles, seed), {"obstacles": 2}),
    "mixed": (mixed_block, {}),
    "mixed-polygons": (mixed_block, {"polygons": 2, "gap": 5}),
    "hex": (hexagonal, {"obstacles": 0}),
    "hex-rectangles": (hexagonal, {"obstacles": 3}),
}


def plan_wraps(inst, algorithm: str = "last-exit") -> tuple:
    """(solved, the plan's filled-goal-wrap counts, steps, result) of the plan (exact kernel)."""
    res = planner.plan(inst, algorithm, "exact", progress=False)
    if not res.solved:
        return False, {}, dict(res.steps or {}), res
    counts = filled_goal_wraps(inst, res.plan, [mv.info.get("branch") for mv in res.plan.moves])
    return True, counts, dict(res.steps), res


def _drawn_families(n: int) -> dict:
    """The last-exit sweep's strategy families (bench/sweep_last_exit.py), n draws each, at σ² = 8."""
    sys.path.insert(0, str(Path(__file__).parent))
    from sweep_last_exit import SEP_SQ, _drawn

    return {"corner": _drawn(S.corner_wrap_instances(max_agents=6, separation_sq=SEP_SQ), n, "corner"),
            "scene": _drawn(S.scene_instances(max_agents=8, separation_sq=SEP_SQ), n, "scene"),
            "swap": _drawn(S.swapped_blocks(max_rows=5, max_cols=5, separation_sq=SEP_SQ), n, "swap"),
            "fig5": _drawn(S.fig5_instances("6b", separation_sq=SEP_SQ), n, "fig5")}


def survey(ms, seeds: int, families=None, drawn: int = 0) -> dict:
    """Wrap statistics of every candidate (no selection): per family, how many plans turn round a filled goal,
    the histogram of wrapping moves per run and the step-6 moves (only paths planned after a step 6 can wrap)."""
    out = {}

    def record(fam, insts):
        st = {"runs": 0, "not_drawn": 0, "unsolved": 0, "runs_with_wraps": 0,
              "wrapping_moves_histogram": collections.Counter(), "filled_goal_arcs": 0, "wrapping_moves_6": 0,
              "wrapping_moves_6b": 0, "steps_6a": 0, "steps_6b": 0, "runs_with_6b": 0, "m": [None, None]}
        for inst in insts:
            if inst is None:  # the generator had too few sites, or the exact validator refused the draw
                st["not_drawn"] += 1
                continue
            solved, counts, steps, _ = plan_wraps(inst)
            if not solved:
                st["unsolved"] += 1
                continue
            st["runs"] += 1
            st["m"] = [min(inst.m, st["m"][0] or inst.m), max(inst.m, st["m"][1] or inst.m)]
            st["runs_with_wraps"] += counts["wrapping_moves"] > 0
            st["wrapping_moves_histogram"][counts["wrapping_moves"]] += 1
            for k in ("filled_goal_arcs", "wrapping_moves_6", "wrapping_moves_6b"):
                st[k] += counts[k]
            st["steps_6a"] += steps.get("6a", 0)
            st["steps_6b"] += steps.get("6b", 0)
            st["runs_with_6b"] += steps.get("6b", 0) > 0
        st["wrapping_moves_histogram"] = {str(k): v for k, v in sorted(st["wrapping_moves_histogram"].items())}
        st["wrap_rate"] = round(st["runs_with_wraps"] / max(1, st["runs"]), 4)
        out[fam] = st
        print(fam, json.dumps(st), file=sys.stderr, flush=True)

    for fam in families or FAMILIES:
        gen, kw = FAMILIES[fam]
        record(fam, (gen(m, seed, 8, **kw) for m in ms for seed in range(seeds)))
    if drawn:
        for fam, insts in _drawn_families(drawn).items():
            record(f"last-exit sweep: {fam}", insts)
    return out


def find_motifs(m: int, draws: int, rows: int = 5, cols: int = 5, seed: int = 2, sep_sq: int = 8,
                step6: bool = False) -> list:
    """Wrap motifs: ``draws`` random draws of m starts and m goals among the sites of a rows × cols patch (seeded
    ``random.Random(seed)``), kept when the last-exit plan turns round a filled goal (``step6``: in a step-6
    move).  ``WRAP_MOTIFS`` is find_motifs(3, 3000, 4, 4) + find_motifs(3, 6000) + find_motifs(4, 5000);
    ``WRAP6_MOTIFS`` is find_motifs(5, 6000, 6, 6, step6=True) (find_motifs(4, 8000, 6, 6, step6=True) and
    find_motifs(5, 8000, 6, 6, seed=3, step6=True) find none)."""
    a, c = _lattice(sep_sq)
    keys = [(i, k) for k in range(rows) for i in range(cols)]
    rng = random.Random(seed)
    found = []
    for _ in range(draws):
        ch = tuple(rng.sample(keys, 2 * m))
        inst = Instance(starts=[_site(i, k, a, c) for i, k in ch[:m]],
                        goals=[_site(i, k, a, c) for i, k in ch[m:]], obstacles=[], radius=mpq(1), name="motif")
        solved, counts, _, _ = plan_wraps(inst)
        if solved and counts["wrapping_moves_6" if step6 else "wrapping_moves"]:
            found.append((ch[:m], ch[m:]))
    return found


def find_corner_motifs(m: int, draws: int, rows: int = 5, cols: int = 5, seed: int = 8, limit: int = 4) -> list:
    """Wrap motifs with a polygon: per draw, a mixed polygon (kind, a site of the patch, size 1/4 or 3/8) and m
    starts and m goals among the sites at clearance ≥ √5 from it (exact); kept when the last-exit plan turns round a
    filled goal and round a polygon corner.  ``WRAP_CORNER_MOTIFS`` is find_corner_motifs(4, 5000) (its first
    ``limit`` finds)."""
    a, c = _lattice(8)
    keys = [(i, k) for k in range(rows) for i in range(cols)]
    rng = random.Random(seed)
    found = []
    for _ in range(draws):
        if len(found) >= limit:
            break
        pk = rng.choice(keys)
        kind = rng.choice(("triangle", "rotated", "L"))
        size = mpq(rng.choice((2, 3)), 8)
        poly = mixed_polygon(kind, _site(*pk, a, c), size)
        free = [q for q in keys if q != pk and S._sq_clearance(_site(*q, a, c), poly) >= 5]
        if len(free) < 2 * m:
            continue
        ch = rng.sample(free, 2 * m)
        inst = Instance(starts=[_site(i, k, a, c) for i, k in ch[:m]],
                        goals=[_site(i, k, a, c) for i, k in ch[m:]], obstacles=[poly], radius=mpq(1), name="motif")
        solved, counts, _, _ = plan_wraps(inst)
        if solved and counts["wrapping_moves"] and counts["corner_arcs"]:
            found.append((ch[:m], ch[m:], (kind, pk, size)))
    return found


def movingai_tiles(m: int, seed: int, cell: int = 12):
    """A MovingAI-derived scene with wrap motifs: the embedded map ``movingai_rooms`` (cells of ``cell``·r), its
    free space covered by the packing at 2√2 (sites at clearance √5, in the largest component), and motifs of
    ``WRAP_MOTIFS`` placed at seeded lattice offsets where all their sites are free sites, their 5 × 5 patches
    one lattice step apart, until m agents."""
    sys.path.insert(0, str(Path(__file__).parent))
    from sweep_last_exit import _clear_sites, _component_sites, _hex_lattice

    from amapf_verify.importers.movingai import merged_obstacles, read_map

    grid = read_map(Path(__file__).resolve().parents[1] / "amapf_verify" / "model" / "instances" /
                    "movingai_rooms.map")
    k = mpq(cell)
    polys = [([(k * x, k * y) for x, y in shell], [[(k * x, k * y) for x, y in h] for h in holes])
             for shell, holes in merged_obstacles(grid)]
    width, height = k * grid.width, k * grid.height
    free = set(_component_sites(_clear_sites(_hex_lattice(width, height), polys, width, height), polys, width,
                                height))
    a, c = _lattice(8)
    cols, rows = int(width / a) + 2, int(height / c) + 2
    rng = random.Random(f"movingai wrap tiles {m} {seed} {cell}")
    offsets = [(ox, oy) for oy in range(0, rows, 2) for ox in range(cols)]
    rng.shuffle(offsets)
    taken: set = set()
    starts, goals = [], []
    for ox, oy in offsets:
        if len(starts) >= m:
            break
        tile_starts, tile_goals = WRAP_MOTIFS[rng.randrange(len(WRAP_MOTIFS))]
        foot = {(ox + i, oy + j) for i in range(-1, 6) for j in range(-1, 6)}
        cells = [(ox + i, oy + j) for i, j in tile_starts + tile_goals]
        if foot & taken or not all(_site(i, j, a, c) in free for i, j in cells):
            continue
        taken |= {(ox + i, oy + j) for i in range(5) for j in range(5)}
        n = min(len(tile_starts), m - len(starts))
        starts += [_site(ox + i, oy + j, a, c) for i, j in tile_starts[:n]]
        goals += [_site(ox + i, oy + j, a, c) for i, j in tile_goals[:n]]
    if len(starts) < m:
        return None
    js = {"name": f"movingai_rooms wrap tiles m={m} seed={seed} cell={cell}", "radius": 1,
          "obstacles": [{"shell": [[str(x), str(y)] for x, y in sh], "holes": [[[str(x), str(y)] for x, y in h]
                                                                              for h in ho]} if ho else
                        [[str(x), str(y)] for x, y in sh] for sh, ho in polys],
          "starts": [[str(x), str(y)] for x, y in starts], "goals": [[str(x), str(y)] for x, y in goals],
          "bounds": [[0, 0], [str(width), str(height)]]}
    inst = Instance.from_json(js, js["name"])
    return inst if _valid(inst, 8) else None


def _compare_row(family: str, inst) -> dict:
    """Both algorithms plan ``inst`` (exact kernel); both plans are certified exactly; wraps counted in both (the
    row format of bench/compare_last_exit.py)."""
    from amapf_verify.certify import certify

    row = {"family": family, "name": inst.name, "m": inst.m}
    for alg in ("relaxed", "last-exit"):
        t0 = time.perf_counter()
        solved, counts, steps, res = plan_wraps(inst, alg)
        row[f"{alg}_seconds"] = round(time.perf_counter() - t0, 3)
        row[f"{alg}_solved"] = solved
        if not solved:
            row[f"{alg}_error"] = (res.error or "")[:200]
            continue
        row[f"{alg}_cost"] = res.cost
        row[f"{alg}_lower_bound"] = res.lower_bound
        row[f"{alg}_steps"] = steps
        row[f"{alg}_within_bound"] = res.cost_bound_ok
        row[f"{alg}_certified"] = certify(inst, res.plan, kernel="exact").certified
        row[f"{alg}_wraps"] = counts
    return row


def compare(ms, seeds: int, obstacles=(0, 2, 6), big_ms=(24, 32, 48)) -> dict:
    """Where both algorithms accept (separation 2√3): ``wrap-tiles`` drawn at 2√3 (the σ₀ motifs scaled), and
    the hexagonal and mixed-block families at m in ``big_ms`` (where relaxed 6(b) and wraps meet).  Summaries
    (bench/compare_last_exit.py's) for all instances, those where a plan wraps a filled goal, and those that also
    have a relaxed 6(b) — the only instances where the two plans can differ."""
    sys.path.insert(0, str(Path(__file__).parent))
    from compare_last_exit import summary

    rows = []
    for m in ms:
        for obs in obstacles:
            for seed in range(seeds):
                rows.append(_compare_row("wrap-tiles", family_instance("wrap-tiles", m, "2sqrt3", "sqrt5", obs,
                                                                       seed)))
    for m in big_ms:
        for seed in range(seeds):
            rows.append(_compare_row("hex", generated_instance(m, "2sqrt3", "sqrt5", 3, seed)))
            inst = mixed_block(m, seed, 12)
            if inst is not None:
                rows.append(_compare_row("mixed", inst))

    def wraps(r):
        return any((r.get(f"{alg}_wraps") or {}).get("wrapping_moves", 0) for alg in ("relaxed", "last-exit"))

    wrapping = [r for r in rows if wraps(r)]
    both = [r for r in wrapping if r.get("relaxed_solved") and r["relaxed_steps"].get("6b", 0) > 0]
    summ = {"all": summary(rows), "with_wraps": summary(wrapping), "with_wraps_and_relaxed_6b": summary(both)}
    for alg in ("relaxed", "last-exit"):
        wr = [(r.get(f"{alg}_wraps") or {}).get("wrapping_moves", 0) for r in rows]
        summ[f"{alg}_runs_with_wraps"] = sum(w > 0 for w in wr)
        summ[f"{alg}_wrapping_moves"] = sum(wr)
    return {"format": "amapf-verify-compare/1", "separation": "2*sqrt(3)", "command": "bench/sweep_wraps.py --compare",
            "rows": rows, "summary": summ}


def _group(r: dict) -> str:
    name = str(r.get("name") or r.get("id"))
    if "movingai" in name:
        return "movingai-tiles"
    rid = str(r.get("id"))
    fam = next((f for f in ("wrap-tiles-corners", "wrap-tiles-6") if f"gen-{f}-" in rid), "wrap-tiles")
    return fam + (" + gap polygons" if (r.get("obstacles") or 0) > 0 else "")


def tabulate(folders) -> dict:
    """The wrap sweeps' rows (``results.jsonl`` of each folder) summed per (group, m): every status, the checks,
    the wrap counts and their histogram, the cost gap per m·r."""
    rows = []
    for folder in folders:
        for line in (Path(folder) / "results.jsonl").read_text().splitlines():
            if line.strip():
                rows.append(json.loads(line))
    groups: dict = {}
    for r in rows:
        groups.setdefault((_group(r), int(r["m"])), []).append(r)
    table = []
    hist = collections.Counter()
    for (g, m), rs in sorted(groups.items()):
        wm = [int(r.get("wrapping_moves") or 0) for r in rs]
        hist.update(min(w, 20) for w in wm)
        table.append({
            "group": g, "m": m, "runs": len(rs),
            "verified": sum(r["status"] == "verified" for r in rs),
            "certified": sum(bool(r.get("certified")) for r in rs),
            "decisions_confirmed": sum(bool(r.get("decisions_confirmed")) for r in rs),
            "lemma_checks_ok": sum(bool(r.get("lemma_checks_ok")) for r in rs),
            "lemma_checked": sum(int(r.get("lemma_checked") or 0) for r in rs),
            "within_cost_bound": sum(bool(r.get("within_cost_bound")) for r in rs),
            "errors": sum(r["status"] in ("error", "lost") for r in rs),
            "runs_with_wraps": sum(w > 0 for w in wm),
            "wrapping_moves": sum(wm), "wrapping_moves_max": max(wm),
            "filled_goal_arcs": sum(int(r.get("filled_goal_arcs") or 0) for r in rs),
            "wrapping_moves_6": sum(int(r.get("wrapping_moves_6") or 0) for r in rs),
            "wrapping_moves_6b": sum(int(r.get("wrapping_moves_6b") or 0) for r in rs),
            # None: these runs were made before the column existed
            "corner_arcs": (sum(int(r["corner_arcs"]) for r in rs)
                            if all(r.get("corner_arcs") is not None for r in rs) else None),
            "steps_6a": sum(int(r.get("steps_6a") or 0) for r in rs),
            "steps_6b": sum(int(r.get("steps_6b") or 0) for r in rs),
            "runs_with_6b": sum(int(r.get("steps_6b") or 0) > 0 for r in rs),
            "cost_gap_per_mr_max": round(max(float(r.get("cost_gap_per_mr") or 0) for r in rs), 4),
            "obstacles": sorted({int(r.get("obstacles") or 0) for r in rs}),
        })
    total = {k: sum(t[k] for t in table) for k in table[0] if isinstance(table[0][k], int) and k != "m"} \
        if table else {}
    total["corner_arcs"] = sum(t["corner_arcs"] or 0 for t in table)
    total.pop("wrapping_moves_max", None)
    return {"format": "amapf-verify-wrap-sweep/1", "runs": len(rows), "total": total, "by_group_and_m": table,
            "wrapping_moves_histogram": {("≥20" if k == 20 else str(k)): v for k, v in sorted(hist.items())},
            "rows": rows}


#: the per-run columns kept in the committed CSV (the sweeps' own tables are larger)
RUN_COLUMNS = ("id", "m", "obstacles", "status", "certified", "decisions_confirmed", "lemma_checks_ok",
               "lemma_checked", "within_cost_bound", "cost_gap_per_mr", "steps_5", "steps_6a", "steps_6b",
               "filled_goal_arcs", "wrapping_moves", "wrapping_moves_6", "wrapping_moves_6b")


def write_runs_csv(rows, path: Path) -> None:
    import csv
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(RUN_COLUMNS)
    for r in sorted(rows, key=lambda r: r["id"]):
        w.writerow([round(r[k], 4) if isinstance(r.get(k), float) else r.get(k) for k in RUN_COLUMNS])
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(buf.getvalue())
    tmp.replace(path)


def markdown(tab: dict, survey_js: "dict | None" = None, compare_js: "dict | None" = None) -> str:
    """The report's tables (reports/sweep-last-exit/wraps.md) from the JSON of --tabulate, --survey, --compare."""
    out = ["# Filled-goal wraps at σ₀ = 2√2 (issue 18 item 4)", "",
           "Written by `bench/sweep_wraps.py --tabulate` (docs/proofs.md, \"Filled-goal wraps at σ₀\").", ""]
    if survey_js:
        out += ["## How often plans wrap a filled goal, by family (no selection; last-exit, exact)", "",
                "| family | m | runs | runs with a wrap | filled-goal arcs | in step-6 moves | 6a / 6b steps | "
                "runs with 6b |", "|---|---|---|---|---|---|---|---|"]
        for f, st in survey_js["families"].items():
            out.append(f"| {f} | {st['m'][0]}–{st['m'][1]} | {st['runs']} | {st['runs_with_wraps']} "
                       f"({100 * st['wrap_rate']:.0f} %) | {st['filled_goal_arcs']} | {st['wrapping_moves_6']} | "
                       f"{st['steps_6a']} / {st['steps_6b']} | {st['runs_with_6b']} |")
        out.append("")
    out += ["## The wrap sweeps (`sweep --algorithm last-exit`, exact): every run", "",
            "| scenes | m | runs | verified | lemma checks (all held) | cost ≤ W₀ + 4mr | runs with a wrap | "
            "wrapping moves (max per run) | in step-6 moves | 6b joins (runs) | corner arcs | "
            "max (cost − W₀)/(m·r) |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for t in tab["by_group_and_m"]:
        out.append(f"| {t['group']} | {t['m']} | {t['runs']} | {t['verified']} | {t['lemma_checked']} "
                   f"({t['lemma_checks_ok']} runs) | {t['within_cost_bound']} | {t['runs_with_wraps']} | "
                   f"{t['wrapping_moves']} ({t['wrapping_moves_max']}) | {t['wrapping_moves_6']} | "
                   f"{t['steps_6b']} ({t['runs_with_6b']}) | "
                   f"{'–' if t['corner_arcs'] is None else t['corner_arcs']} | {t['cost_gap_per_mr_max']} |")
    T = tab["total"]
    out += [f"| **all** | | **{T['runs']}** | **{T['verified']}** | {T['lemma_checked']} ({T['lemma_checks_ok']} runs) "
            f"| {T['within_cost_bound']} | {T['runs_with_wraps']} | {T['wrapping_moves']} | {T['wrapping_moves_6']} | "
            f"{T['steps_6b']} ({T['runs_with_6b']}) | {T['corner_arcs']} | |", "",
            "Corner arcs (radius r round a polygon corner): – where the runs predate that column.", "",
            "Wrapping moves per run (histogram): " + ", ".join(f"{k}: {v}" for k, v in
                                                              tab["wrapping_moves_histogram"].items()), ""]
    if compare_js:
        out += ["## Against relaxed where both accept (separation 2√3)", "",
                "| instances | n | both certified | both ≤ W₀ + 4mr | relaxed 6(b) | last-exit cheaper | equal | "
                "relaxed cheaper | mean cost difference on 6(b) ones | max gap/(m·r) relaxed / last-exit |",
                "|---|---|---|---|---|---|---|---|---|---|"]
        for key, label in (("all", "all"), ("with_wraps", "a plan wraps a filled goal"),
                           ("with_wraps_and_relaxed_6b", "wraps and a relaxed 6(b)")):
            S_ = compare_js["summary"][key]
            d = S_["cost_difference_on_6b_instances"]["mean"]
            g = S_["gap_per_m"]
            gap = (f"{g['relaxed_max']:.3f} / {g['last_exit_max']:.3f}" if g["relaxed_max"] is not None else "")
            out.append(f"| {label} | {S_['instances']} | {S_['both_certified']} | {S_['both_within_4mr']} | "
                       f"{S_['with_relaxed_6b']} | {S_['last_exit_cheaper']} | {S_['equal']} | "
                       f"{S_['relaxed_cheaper']} | {'' if d is None else f'{d:.4f}'} | {gap} |")
        out += ["", "Costs are doubles (arcs hold π) compared with a 10⁻⁹ slack: informative, not a proof.", ""]
    return "\n".join(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--survey", metavar="JSON", help="wrap statistics of every family (no selection)")
    mode.add_argument("--movingai", metavar="DIR", help="write MovingAI wrap-tile instances (σ² = 8) to DIR")
    mode.add_argument("--compare", metavar="JSON", help="wrap-tiles at 2√3: relaxed vs last-exit")
    mode.add_argument("--find-motifs", action="store_true", help="print the motif search's finds (WRAP_MOTIFS)")
    mode.add_argument("--tabulate", nargs="+", metavar="DIR", help="sum the wrap sweeps in DIR... (to --json)")
    ap.add_argument("--json", help="--tabulate: output JSON file")
    ap.add_argument("--markdown", help="--tabulate: also the tables as markdown (with --survey-json, --compare-json)")
    ap.add_argument("--runs-csv", help="--tabulate: the runs' main columns as CSV")
    ap.add_argument("--survey-json", help="--tabulate --markdown: the --survey output")
    ap.add_argument("--compare-json", help="--tabulate --markdown: the --compare output")
    ap.add_argument("--m", default=None, help="agent counts")
    ap.add_argument("--seeds", type=int, default=10, help="seeds per combination (default 10)")
    ap.add_argument("--drawn", type=int, default=40, help="--survey: draws of each last-exit strategy family")
    ap.add_argument("--families", default=",".join(FAMILIES), help="--survey: comma-separated (default all)")
    args = ap.parse_args(argv)
    from amapf_verify.jsonio import write_json

    if args.find_motifs:
        for m, draws, rows, cols, step6 in ((3, 3000, 4, 4, False), (3, 6000, 5, 5, False), (4, 5000, 5, 5, False),
                                            (5, 6000, 6, 6, True)):
            for motif in find_motifs(m, draws, rows, cols, step6=step6):
                print("WRAP6_MOTIFS" if step6 else "WRAP_MOTIFS", motif, flush=True)
        for motif in find_corner_motifs(4, 5000):
            print("WRAP_CORNER_MOTIFS", motif, flush=True)
        return 0
    if args.tabulate:
        tab = tabulate(args.tabulate)
        rows = tab.pop("rows")
        if args.runs_csv:
            write_runs_csv(rows, Path(args.runs_csv))
        load = lambda p: json.loads(Path(p).read_text()) if p else None  # noqa: E731
        survey_js, compare_js = load(args.survey_json), load(args.compare_json)
        if survey_js:
            tab["survey"] = survey_js
        if compare_js:
            tab["compare_relaxed"] = {k: v for k, v in compare_js.items() if k != "rows"}
        write_json(Path(args.json), tab)
        if args.markdown:
            Path(args.markdown).write_text(markdown(tab, survey_js, compare_js) + "\n")
        return 0
    if args.survey:
        ms = [int(x) for x in (args.m or "10,16,24,32,48").split(",")]
        fams = [f for f in args.families.split(",") if f]
        write_json(Path(args.survey), {"format": "amapf-verify-wrap-survey/1", "separation": SEPARATION[8],
                                       "m": ms, "seeds": args.seeds, "drawn": args.drawn,
                                       "families": survey(ms, args.seeds, fams, args.drawn)})
        return 0
    if args.compare:
        ms = [int(x) for x in (args.m or "10,16,24,32").split(",")]
        write_json(Path(args.compare), compare(ms, args.seeds))
        return 0
    out = Path(args.movingai)
    out.mkdir(parents=True, exist_ok=True)
    for m in [int(x) for x in (args.m or "100,128").split(",")]:
        for seed in range(args.seeds):
            inst = movingai_tiles(m, seed)
            if inst is None:
                print(f"movingai tiles m={m} seed={seed}: no room", file=sys.stderr)
                continue
            (out / f"movingai-tiles-m{m}-s{seed}.json").write_text(json.dumps(inst.to_json(), sort_keys=True) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
