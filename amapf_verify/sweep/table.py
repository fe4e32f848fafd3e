"""The results table: one row per run — Parquet when pyarrow is installed, CSV otherwise (pyarrow is optional)."""

from __future__ import annotations

import csv
import io

from ..jsonio import write_atomic


def have_pyarrow() -> bool:
    try:
        import pyarrow  # noqa: F401
        import pyarrow.parquet  # noqa: F401
    except ImportError:
        return False
    return True


def write_table(rows: list, columns: list, out_dir, fmt: str = "auto") -> str:
    """Write ``rows`` (dicts) with ``columns`` to ``results.parquet`` or ``results.csv`` in ``out_dir``; returns the
    file name.  ``fmt``: ``auto`` (Parquet if pyarrow is importable), ``parquet`` or ``csv``."""
    from pathlib import Path

    if fmt == "auto":
        fmt = "parquet" if have_pyarrow() else "csv"
    out = Path(out_dir)
    if fmt == "parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.Table.from_pylist([{c: r.get(c) for c in columns} for r in rows],
                                     schema=None) if rows else pa.table({c: [] for c in columns})
        buf = io.BytesIO()
        pq.write_table(table, buf)
        write_atomic(out / "results.parquet", buf.getvalue())
        return "results.parquet"
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    for r in rows:
        writer.writerow({c: _cell(r.get(c)) for c in columns})
    write_atomic(out / "results.csv", text.getvalue())
    return "results.csv"


def _cell(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return repr(v)
    return v


def read_table(path) -> list:
    """The rows back (CSV cells as text, empty as None; Parquet as typed) — for tests and the report."""
    from pathlib import Path

    p = Path(path)
    if p.suffix == ".parquet":
        import pyarrow.parquet as pq

        return pq.read_table(p).to_pylist()
    with open(p, encoding="utf-8", newline="") as fh:
        return [{k: (v if v != "" else None) for k, v in r.items()} for r in csv.DictReader(fh)]
