"""The sweep's results, one JSON line per finished task, keyed by its id: what an interrupted sweep resumes from.

Lines are appended and flushed (fsync'd) as tasks finish, so an interrupt loses at most the runs in flight; a torn
last line (killed mid-write) is ignored.  A task that was *lost* (its worker died for good, or it raised in the
engine) is written too — reported, not dropped — and is run again on resume.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

RESULTS_FILE = "results.jsonl"


class ResultStore:
    def __init__(self, out_dir):
        self.path = Path(out_dir) / RESULTS_FILE

    def load(self) -> dict:
        """``{id: row}`` of what was written (the last line of an id wins: a lost task's re-run replaces it)."""
        rows = {}
        if not self.path.exists():
            return rows
        with open(self.path, encoding="utf-8") as fh:
            for line in fh:
                line = line.strip()
                if not line:
                    continue
                try:
                    row = json.loads(line)
                except json.JSONDecodeError:
                    continue  # a torn line from an interrupted write
                if isinstance(row, dict) and "id" in row:
                    rows[row["id"]] = row
        return rows

    def finished(self) -> dict:
        """The rows that need no re-run (everything but lost tasks)."""
        return {k: r for k, r in self.load().items() if r.get("status") != "lost"}

    def append(self, row: dict) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        torn = False
        if self.path.exists() and self.path.stat().st_size:
            with open(self.path, "rb") as fh:
                fh.seek(-1, os.SEEK_END)
                torn = fh.read(1) != b"\n"  # an interrupted write: end that line, so ours starts on its own
        with open(self.path, "a", encoding="utf-8") as fh:
            fh.write(("\n" if torn else "") + json.dumps(row, allow_nan=False) + "\n")
            fh.flush()
            os.fsync(fh.fileno())
