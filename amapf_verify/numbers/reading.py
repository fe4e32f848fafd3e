"""THE reader of one exactly given number in any input (instance, plan, trace, command line), over the grammar of
:mod:`.parse`."""

from __future__ import annotations

import json
import math

from gmpy2 import mpq

from ..errors import MalformedInput
from . import exact
from .parse import NumberSyntaxError, _short, decimal_text
from .registry import get_kernel


def read_exact_number(value, where: str):
    """THE reader of one exactly given number in any input (instance, plan, trace, command line): a JSON integer,
    a JSON decimal (already an exact ``mpq``) or text of the grammar above, as an exact-kernel number.  Anything
    else is :class:`~amapf_verify.errors.MalformedInput` naming ``where``."""
    if isinstance(value, bool) or value is None:
        raise MalformedInput(f"expected a number, got {shown(value)}", where)
    if isinstance(value, str):
        try:
            return get_kernel("exact").num(value)
        except NumberSyntaxError as exc:
            raise MalformedInput(str(exc), where) from None
    if isinstance(value, float):  # parsed JSON never holds floats; a caller's double is taken as the value it is
        if not math.isfinite(value):
            raise MalformedInput(f"expected a finite number, got {value!r}", where)
    try:
        return exact.rational(value)
    except (TypeError, ValueError):
        raise MalformedInput(f"expected a number, got {shown(value)}", where) from None


def read_exact_rational(value, where: str) -> mpq:
    """:func:`read_exact_number` for inputs that must be rational (instance coordinates, the radius)."""
    try:
        x = read_exact_number(value, where)
    except MalformedInput as exc:
        if not isinstance(value, str):
            raise
        raise MalformedInput(f"expected a decimal or p/q, got {_short(value)} ({exc.message})", where) from None
    if isinstance(x, mpq):
        return x
    try:
        return exact.rational(x)
    except (TypeError, ValueError):
        raise MalformedInput(f"expected a rational number (a decimal or p/q), got {shown(value)}", where) from None


def shown(value, limit: int = 60) -> str:
    """A parsed JSON value as the user wrote it, for messages: exact decimals as decimals (``5.5``, not
    ``mpq(11,2)``), other rationals as ``p/q``, strings quoted, lists and objects as JSON; cut at ``limit``."""
    text = _shown(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _shown(value) -> str:
    if isinstance(value, bool) or value is None:
        return json.dumps(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, list):
        return "[" + ", ".join(_shown(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{json.dumps(str(k))}: {_shown(v)}" for k, v in value.items()) + "}"
    if isinstance(value, int):
        return str(value)
    if hasattr(value, "numerator") and hasattr(value, "denominator"):  # mpq, Fraction: decimal when it terminates

        return decimal_text(value)
    return str(value)
