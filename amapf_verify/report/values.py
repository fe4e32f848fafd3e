"""Small helpers of the report model: numbers as exact text plus a float, versions, timing stripping.

Every number in ``report.json`` that a safety verdict depends on is written twice: ``"exact"`` — the exact text of
the number grammar (``docs/formats.md``), readable back by ``get_kernel("exact").num`` — and ``"float"``, its
nearest double for people and plots.  Timings live only under keys named ``seconds`` so that
:func:`strip_seconds` makes two runs on the same inputs compare equal.
"""

from __future__ import annotations

import math

import platform
from importlib import metadata

from ..numbers import exact, get_kernel

#: distributions whose versions the report records (the import name differs for some: z3 → z3-solver)
VERSIONED = ("amapf-verify", "numpy", "scipy", "sympy", "shapely", "gmpy2", "python-flint", "mpmath", "matplotlib",
             "hypothesis", "z3-solver", "cvc5")


def kernel_of(x):
    """The kernel a number lives in: float → float kernel, sympy expressions → symbolic, everything else exact."""
    if isinstance(x, float):
        return get_kernel("float")
    if isinstance(x, (int, exact.MPQ, exact.MPZ, exact.Real)):
        return get_kernel("exact")
    try:
        import sympy
    except ImportError:  # sympy is a hard dependency; without it no symbolic number can exist either
        sympy = None
    if sympy is not None and isinstance(x, sympy.Basic):
        return get_kernel("symbolic")
    return get_kernel("exact")


def number(x) -> "dict | None":
    """``{"exact": text, "float": double}`` for a kernel number (None stays None).

    Accepts what the parts of the toolkit hand over: kernel numbers of any kernel, number-grammar text, or a dict
    that already has this shape (``{"exact": …, "float": …}`` or ``{"value": …}``).
    """
    if x is None:
        return None
    if isinstance(x, dict):
        if "exact" in x:
            text = x["exact"]
            return {"exact": str(text), "float": float(x["float"]) if x.get("float") is not None
                    else get_kernel("exact").to_float(get_kernel("exact").num(str(text)))}
        for key in ("value", "gap", "distance"):
            if key in x:
                return number(x[key])
        raise TypeError(f"not a number record: {sorted(x)}")
    if isinstance(x, bool):
        raise TypeError("a boolean is not a number")
    if isinstance(x, str):
        K = get_kernel("exact")
        return {"exact": x, "float": exact_float(K.num(x))}
    K = kernel_of(x)
    if K.name == "exact":
        x = K.num(x)  # int, mpz, Fraction → mpq (the exact kernel's own numbers pass through)
        return {"exact": K.to_str(x), "float": exact_float(x)}
    return {"exact": K.to_str(x), "float": K.to_float(x)}


def exact_float(x) -> float:
    """The double shown for an exact number; exactly 0.0 when the number is 0 (decided exactly).

    Why: an expression that equals 0 (a path touching an obstacle's r-offset: clearance gap exactly 0) evaluates
    to a tiny non-zero double such as −7e−24, which would read as a violation."""
    K = get_kernel("exact")
    if isinstance(x, exact.Real) and K.sign(x) == 0:
        return 0.0
    return K.to_float(x)


def to_float(x) -> "float | None":
    rec = number(x)
    return None if rec is None else rec["float"]


def versions() -> dict:
    """Versions of Python and of every library whose behaviour the verdicts depend on ("not installed" if absent)."""
    out = {"python": platform.python_version()}
    for dist in VERSIONED:
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = "not installed"
    return out


def strip_seconds(obj):
    """A copy of a JSON value without any key named ``seconds`` (at any depth): what must be reproducible."""
    if isinstance(obj, dict):
        return {k: strip_seconds(v) for k, v in obj.items() if k != "seconds"}
    if isinstance(obj, list):
        return [strip_seconds(v) for v in obj]
    return obj


def get(obj, name, default=None):
    """Field ``name`` of a result object or dict (the parts hand over either)."""
    if isinstance(obj, dict):
        return obj.get(name, default)
    return getattr(obj, name, default)


def to_json_value(obj):
    """A result object as plain JSON: its ``to_json()`` when it has one, dicts and lists recursively."""
    if hasattr(obj, "to_json") and callable(obj.to_json):
        return obj.to_json()
    if isinstance(obj, dict):
        return {str(k): to_json_value(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_json_value(v) for v in obj]
    if obj is None or isinstance(obj, (bool, int, float, str)):
        return obj
    try:
        return number(obj)
    except TypeError:
        return str(obj)


def jsonable(obj):
    """A value the producer handed over (kernel numbers, tuples) as exact JSON (numbers as exact grammar text)."""
    if obj is None or isinstance(obj, (bool, int, str)):
        return obj
    if isinstance(obj, float):
        if not math.isfinite(obj):
            raise ValueError("NaN/Infinity cannot be written exactly")
        return obj
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if hasattr(obj, "to_json") and callable(obj.to_json):
        return jsonable(obj.to_json())
    K = kernel_of(obj)
    return K.to_json(K.num(obj) if K.name == "exact" else obj)
