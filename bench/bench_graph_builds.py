"""Benchmark of the planner's tangent-graph builds (issue 22): record the builds of one plan, replay them.

``plan`` mode plans one instance of ``bench_planner.py``'s scenes (exact kernel, no trace) in the checkout on
sys.path and prints the sha256 of the plan JSON, the work counters, the phases and the peak memory; with
``--record FILE`` it also writes the sequence of graph builds (remaining starts and goals, filled goals) to FILE.
``replay`` mode rebuilds that sequence — one :class:`SegmentCandidates` updated build after build, as the planner
does — timing each build and hashing what it admitted (the candidates' edges, the arc verdicts, the graph's
edges), so two checkouts can be compared edge for edge.  With ``--before DIR`` each mode also runs in that checkout
(a child process of the same run; ``git worktree add DIR <commit>``), interleaved with this one, and the table
gives both and their ratio.

    .venv/bin/python bench/bench_graph_builds.py plan --scene dense --m 1000 --record /tmp/dense1000.json \\
        [--before DIR]
    .venv/bin/python bench/bench_graph_builds.py replay /tmp/dense1000.json [--before DIR] [--builds 3]
"""

from __future__ import annotations

import argparse
import hashlib
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve()


def _digest(arrays) -> str:
    h = hashlib.sha256()
    for a in arrays:
        a = np.ascontiguousarray(a)
        h.update(str((a.dtype, a.shape)).encode())
        h.update(a.tobytes())
    return h.hexdigest()[:16]


def run_plan(scene, m, seed, record) -> dict:
    import planner
    from amapf_verify.model import embedded
    from planner import geodesics

    sys.path.insert(0, str(HERE.parent))
    from bench_planner import SCENES

    planner.check_requirements(embedded.load("open_field"), "relaxed")  # imports outside the timings
    builds = []
    init = geodesics.TangentGraph.__init__

    def recording(self, fs, starts, goals, *a, **k):
        builds.append({"starts": list(map(int, starts)), "goals": list(map(int, goals)),
                       "filled": list(map(int, fs.filled))})
        init(self, fs, starts, goals, *a, **k)

    geodesics.TangentGraph.__init__ = recording
    inst = SCENES[scene](m, seed)
    res = planner.plan(inst, "relaxed", "exact", trace=False, progress=False)
    geodesics.TangentGraph.__init__ = init
    if record:
        Path(record).write_text(json.dumps({"scene": scene, "m": m, "seed": seed, "builds": builds}))
    plan_json = json.dumps(res.plan.to_json(planner_kernel()), sort_keys=True)
    return {"solved": res.solved, "plan_sha256": hashlib.sha256(plan_json.encode()).hexdigest()[:16],
            "plan": round(res.seconds, 2), "phases": {k: round(v, 2) for k, v in res.phases.items()},
            "counters": res.counters, "peak_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)}


def planner_kernel():
    from amapf_verify.numbers import get_kernel

    return get_kernel("exact")


def run_replay(path, n_builds) -> dict:
    from amapf_verify.numbers import get_kernel
    from planner.freespace import FreeSpace
    from planner.geodesics import SegmentCandidates, TangentGraph

    sys.path.insert(0, str(HERE.parent))
    from bench_planner import SCENES

    rec = json.loads(Path(path).read_text())
    inst = SCENES[rec["scene"]](rec["m"], rec["seed"])
    t0 = time.perf_counter()
    fs = FreeSpace(get_kernel("exact"), inst)
    setup = time.perf_counter() - t0
    cand = SegmentCandidates(fs)
    out = []
    for b in rec["builds"][:n_builds]:
        for g in b["filled"][len(fs.filled):]:
            fs.fill(g)
        t0 = time.perf_counter()
        g = TangentGraph(fs, b["starts"], b["goals"], candidates=cand)
        dt = time.perf_counter() - t0
        u, v, w, kind = g.edges
        digest = _digest([e[k] for e in (cand.tangent, cand.bitangent, cand.direct) for k in sorted(e)]
                         + [cand.arc_keys, cand.arc_ok, u, v, w, kind])
        out.append({"filled": len(fs.filled), "seconds": round(dt, 3), "edges": int(g.n_edges), "digest": digest,
                    "tangents": len(cand.tangent["id"]), "bitangents": len(cand.bitangent["id"])})
    return {"free_space": round(setup, 2), "builds": out,
            "peak_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)}


def _child(root, argv) -> dict:
    # this script, run with the other checkout first on sys.path (its planner, this script's scenes)
    code = (f"import runpy, sys; sys.path.insert(0, {str(root)!r}); sys.argv = {[str(HERE)] + argv!r}; "
            f"runpy.run_path({str(HERE)!r}, run_name='__main__')")
    out = subprocess.run([sys.executable, "-c", code, "--child"], capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"child in {root} failed: {out.stderr.strip().splitlines()[-1:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="mode", required=True)
    p = sub.add_parser("plan")
    p.add_argument("--scene", default="dense")
    p.add_argument("--m", type=int, default=250)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--record")
    p.add_argument("--before")
    p.add_argument("--here", action="store_true", help=argparse.SUPPRESS)
    r = sub.add_parser("replay")
    r.add_argument("file")
    r.add_argument("--builds", type=int, default=10 ** 9)
    r.add_argument("--before")
    r.add_argument("--here", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.here:  # in a child: this checkout is sys.path[0]
        row = (run_plan(args.scene, args.m, args.seed, args.record) if args.mode == "plan"
               else run_replay(args.file, args.builds))
        print(json.dumps(row))
        return 0
    base = ([args.mode, "--scene", args.scene, "--m", str(args.m), "--seed", str(args.seed)] if args.mode == "plan"
            else [args.mode, args.file, "--builds", str(args.builds)])
    runs = [("before", args.before)] if args.before else []
    runs.append(("after", str(HERE.parents[1])))
    rows = {}
    for name, root in runs:
        extra = ["--record", args.record] if args.mode == "plan" and args.record and name == "after" else []
        rows[name] = _child(root, base + extra + ["--here"])
        print(name, json.dumps(rows[name]), file=sys.stderr, flush=True)
    if args.mode == "plan":
        for name, row in rows.items():
            print(f"{name}: plan {row['plan']} s, graph_builds {row['phases']['graph_builds']} s "
                  f"({row['counters']['graph_builds']}), paths {row['phases']['paths']} s, peak {row['peak_mb']} MB, "
                  f"sha {row['plan_sha256']}")
        if len(rows) == 2:
            a, b = rows["before"], rows["after"]
            print("identical plan:", a["plan_sha256"] == b["plan_sha256"], " identical counters:",
                  a["counters"] == b["counters"],
                  f" graph_builds ratio {a['phases']['graph_builds'] / max(b['phases']['graph_builds'], 1e-9):.2f}×")
    else:
        for name, row in rows.items():
            tot = sum(b["seconds"] for b in row["builds"])
            print(f"{name}: {len(row['builds'])} builds {tot:.2f} s, " + ", ".join(
                f"{b['seconds']}" for b in row["builds"]) + f"; peak {row['peak_mb']} MB")
        if len(rows) == 2:
            a, b = rows["before"]["builds"], rows["after"]["builds"]
            same = all(x["digest"] == y["digest"] for x, y in zip(a, b))
            ta, tb = sum(x["seconds"] for x in a), sum(x["seconds"] for x in b)
            print(f"identical builds: {same}; ratio {ta / max(tb, 1e-9):.2f}×")
    return 0


if __name__ == "__main__":
    sys.exit(main([a for a in sys.argv[1:] if a != "--child"]))
