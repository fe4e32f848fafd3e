"""Importers and exporters of the scenes and plans this field uses: MovingAI grid benchmarks (:mod:`.movingai`),
DiscoPygal scene JSON (:mod:`.discopygal`), CCBS maps, tasks and logs (:mod:`.ccbs`) and waypoint tracks
(:mod:`.tracks`).  Each turns a file into instance JSON (the format of ``docs/formats.md``, exact
numbers, a ``source`` record of where it came from) or back; malformed files raise
:class:`~amapf_verify.errors.MalformedInput` naming the file and the line or field.
"""

from __future__ import annotations

from ..numbers import exact


def json_number(q):
    """An exact rational as instance JSON writes it: a JSON integer, else ``"p/q"`` text."""
    return int(q) if q.denominator == 1 else exact.to_str(q)


def finite_decimal(q) -> "str | None":
    """The exact decimal text of a rational with a finite decimal expansion (``3/8`` → ``"0.375"``, ``2`` →
    ``"2.0"``), or None when it has none (``1/3``)."""
    from gmpy2 import mpq

    q = mpq(q)
    d, twos, fives = int(q.denominator), 0, 0
    while d % 2 == 0:
        d, twos = d // 2, twos + 1
    while d % 5 == 0:
        d, fives = d // 5, fives + 1
    if d != 1:
        return None
    digits = max(twos, fives)
    text = str(abs(int(q * 10 ** digits))).rjust(digits + 1, "0")
    whole, frac = text[:len(text) - digits], text[len(text) - digits:].rstrip("0")
    return ("-" if q < 0 else "") + whole + "." + (frac or "0")


def decimal_number(q):
    """An exact rational as plan JSON from a decimal source writes it: a JSON integer, else the exact decimal text
    (``"1.4142135623730951"``, as the source printed it), else ``"p/q"``."""
    if q.denominator == 1:
        return int(q)
    return finite_decimal(q) or exact.to_str(q)
