"""Startup cost of the command line, as a ratio to ``python -c pass`` (issue 19.7).

Measures, each the median of N fresh interpreters run in turn (so load on a shared machine hits all alike):
- ``python -c pass``                              the unit;
- ``amapf-verify --version``                      target ≤ 0.15 s;
- ``amapf-verify check INSTANCE PLAN`` (10 moves) target ≤ 0.3 s;
- ``python -c "import hypothesis"`` with and without hypothesis's plugins (``HYPOTHESIS_NO_PLUGINS``): the extra
  the amapf_verify entry point costs, target ≤ 0.05 s.

    .venv/bin/python bench/bench_startup.py [--runs N]

The 10-move instance is 10 discs in a row (radius 1, 4 apart) that each move 20 up along a straight line.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def ten_moves(folder: Path) -> "tuple[Path, Path]":
    starts = [[4 * i, 0] for i in range(10)]
    goals = [[4 * i, 20] for i in range(10)]
    instance = {"name": "ten_moves", "radius": 1, "obstacles": [], "starts": starts, "goals": goals}
    plan = {"radius": 1, "kind": "sequential",
            "moves": [{"agent": i, "goal": i, "path": {"start": starts[i], "pieces": [{"line": goals[i]}]}}
                      for i in range(10)]}
    (folder / "instance.json").write_text(json.dumps(instance), encoding="utf-8")
    (folder / "plan.json").write_text(json.dumps(plan), encoding="utf-8")
    return folder / "instance.json", folder / "plan.json"


def seconds(argv: "list[str]", env: "dict[str, str] | None" = None, expect: int = 0) -> float:
    t0 = time.perf_counter()
    proc = subprocess.run(argv, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    elapsed = time.perf_counter() - t0
    if proc.returncode != expect:
        raise SystemExit(f"{' '.join(argv)} exited {proc.returncode}: {proc.stderr.strip()}")
    return elapsed


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=15, help="interpreters per measurement (default 15)")
    args = parser.parse_args()
    python = sys.executable
    cli = shutil.which("amapf-verify", path=str(Path(python).parent)) or "amapf-verify"
    plain = dict(os.environ, HYPOTHESIS_NO_PLUGINS="1")
    with tempfile.TemporaryDirectory() as tmp:
        instance, plan = ten_moves(Path(tmp))
        cases = {
            "python -c pass": ([python, "-c", "pass"], None),
            "amapf-verify --version": ([cli, "--version"], None),
            "amapf-verify check (10 moves)": ([cli, "check", str(instance), str(plan)], None),
            "import hypothesis": ([python, "-c", "import hypothesis"], None),
            "import hypothesis (no plugins)": ([python, "-c", "import hypothesis"], plain),
        }
        times: "dict[str, list[float]]" = {name: [] for name in cases}
        for _ in range(args.runs):
            for name, (argv, env) in cases.items():
                times[name].append(seconds(argv, env))
    median = {name: statistics.median(ts) for name, ts in times.items()}
    unit = median["python -c pass"]
    print(f"load average: {' '.join(f'{x:.2f}' for x in os.getloadavg())}; median of {args.runs} runs each")
    for name, t in median.items():
        print(f"{name:34s} {t:7.3f} s  {t / unit:6.1f} × python -c pass")
    extra = median["import hypothesis"] - median["import hypothesis (no plugins)"]
    print(f"{'the entry point costs import hypothesis':34s} {extra:+7.3f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
