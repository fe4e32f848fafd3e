"""Sweeps: plan → certify → re-check → per-run lemma checks over a set of instances, on any engine.

``run_sweep(tasks, out_dir, engine)`` runs the tasks of :mod:`.tasks` (generated grids, instance folders,
imported benchmark scenes) through an :class:`amapf_verify.engines.Engine`, appends each row to
``results.jsonl`` as it arrives (an interrupted sweep resumes from it: finished ids are not run again), and
writes the results table (:mod:`.table`), the plots (:mod:`.plots`) and ``sweep.json`` (counts, the time
exponent, the engine and what it retried).
"""

from __future__ import annotations

import time
from collections import Counter
from pathlib import Path

from ..jsonio import write_json
from ..progress import bar
from .run import STATUSES, empty_row
from .store import ResultStore
from .table import write_table

SWEEP_FORMAT = "amapf-verify-sweep/1"
TASK_FUNCTION = "amapf_verify.sweep.run:run_one"


def lost_row(task: dict, error: str) -> dict:
    """The row of a task the engine could not bring back (its worker died for good, or it raised there)."""
    row = empty_row(task)
    row["status"] = "lost"
    row["error"] = f"lost: {error}"[:500]
    return row


def run_sweep(tasks: list, out_dir, engine, *, progress: "bar | None" = None, table_format: str = "auto",
              meta: "dict | None" = None) -> dict:
    """Run every task not already finished in ``out_dir/results.jsonl`` on ``engine`` (entered by the caller);
    write the table, plots and ``sweep.json``; return the summary (also in ``sweep.json``)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    ids = [t["id"] for t in tasks]
    if len(set(ids)) != len(ids):
        raise ValueError("two sweep tasks have the same id")
    store = ResultStore(out)
    finished = store.finished()
    todo = {t["id"]: t for t in tasks if t["id"] not in finished}
    resumed = len(tasks) - len(todo)
    progress = progress or bar(len(tasks), "sweep", unit="run", enabled=False)
    if resumed:
        progress.update(resumed, note=f"{resumed} resumed")
    t0 = time.perf_counter()
    ran = 0
    for outcome in engine.map(TASK_FUNCTION, todo):
        row = outcome.result if outcome.ok else lost_row(todo[outcome.key], outcome.error)
        store.append(row)
        ran += 1
        progress.update(1, note=row["status"])
    seconds = time.perf_counter() - t0
    progress.close()

    written = store.load()
    rows = [written[i] for i in ids if i in written]
    missing = [i for i in ids if i not in written]
    if missing:  # never silently dropped: an engine that returned fewer outcomes than tasks is an error
        raise RuntimeError(f"{len(missing)} task(s) came back without a result, e.g. {missing[0]}")
    columns = list(empty_row(tasks[0]).keys()) if tasks else list(empty_row({"id": ""}).keys())
    table = write_table(rows, columns, out, table_format)
    from .plots import write_plots

    plots = write_plots(rows, out)
    counts = Counter(r["status"] for r in rows)
    summary = {"format": SWEEP_FORMAT, **(meta or {}), "runs": len(rows),
               "status": {s: counts.get(s, 0) for s in STATUSES},
               "solved": sum(bool(r.get("solved")) for r in rows),
               "certified": sum(bool(r.get("certified")) for r in rows),
               "verified": sum(bool(r.get("verified")) for r in rows),
               "by_separation": _by(rows, "separation"), "time_fit": plots["time_fit"],
               "table": table, "results": "results.jsonl", "plots": plots["files"],
               "engine": engine.describe(), "incidents": engine.incidents.to_json(),
               "this_session": {"ran": ran, "resumed": resumed, "seconds": round(seconds, 3),
                                "runs_per_minute": round(60 * ran / seconds, 2) if seconds > 0 and ran else None}}
    write_json(out / "sweep.json", summary)
    return summary


def _by(rows: list, column: str) -> list:
    groups: dict = {}
    for r in rows:
        groups.setdefault(r.get(column) or "", []).append(r)
    out = []
    for key, rs in sorted(groups.items(), key=lambda kv: (kv[1][0].get("separation_value") or 0, kv[0])):
        out.append({column: key, "runs": len(rs), "ran": sum(bool(r.get("ran")) for r in rs),
                    "solved": sum(bool(r.get("solved")) for r in rs),
                    "certified": sum(bool(r.get("certified")) for r in rs),
                    "verified": sum(bool(r.get("verified")) for r in rs),
                    "below_bound": sum(bool(r.get("below_bound")) for r in rs),
                    "errors": sum(r.get("status") == "error" for r in rs),
                    "lost": sum(r.get("status") == "lost" for r in rs)})
    return out


__all__ = ["SWEEP_FORMAT", "run_sweep", "lost_row"]
