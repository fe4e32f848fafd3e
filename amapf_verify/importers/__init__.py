"""Importers and exporters of the scenes this field uses: MovingAI grid benchmarks (:mod:`.movingai`) and DiscoPygal
scene JSON (:mod:`.discopygal`).  Each turns a file into instance JSON (the format of ``docs/formats.md``, exact
numbers, a ``source`` record of where it came from) or back; malformed files raise
:class:`~amapf_verify.errors.MalformedInput` naming the file and the line or field.
"""

from __future__ import annotations

from ..numbers import exact


def json_number(q):
    """An exact rational as instance JSON writes it: a JSON integer, else ``"p/q"`` text."""
    return int(q) if q.denominator == 1 else exact.to_str(q)
