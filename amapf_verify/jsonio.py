"""Exact JSON reading and atomic writing.

JSON numbers are read as the exact decimals written (``parse_float`` receives the literal text, never a float);
NaN and Infinity are malformed.  Outputs are written to a temporary file in the same folder and renamed, so a
failed run never leaves a half-written file.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

from .errors import MalformedInput
from .outputs import write_atomic  # noqa: F401  (the one atomic writer; re-exported for existing callers)
from .numbers.parse import NumberSyntaxError, decimal_to_rational, integer_text


#: deepest nesting of arrays/objects any input may have (the formats need 6; Python's reader would recurse)
MAX_JSON_DEPTH = 64

_STRING = re.compile(r'"(?:[^"\\]|\\.)*"', re.DOTALL)
_BRACKETS = bytes.maketrans(b"[{]}", b"\x01\x01\x02\x02")


class _Constant:
    """Stands for a NaN / Infinity literal while the document is re-read to find where it is."""

    def __init__(self, name: str):
        self.name = name


def _reject_constant(name: str):
    raise MalformedInput(f"{name} is not a number this format accepts")


def _constant_path(value, path: str = "") -> "tuple[str, str] | None":
    """(the JSON path of the first NaN / Infinity in ``value``, its literal), e.g. ``moves[0].path.start[1]``."""
    if isinstance(value, _Constant):
        return path, value.name
    items = value.items() if isinstance(value, dict) else enumerate(value) if isinstance(value, list) else ()
    for key, item in items:
        sub = f"{path}[{key}]" if isinstance(key, int) else (f"{path}.{key}" if path else str(key))
        found = _constant_path(item, sub)
        if found is not None:
            return found
    return None


def _no_duplicate_keys(pairs):
    obj = {}
    for key, value in pairs:
        if key in obj:
            raise MalformedInput(f"duplicate key {key!r} in one JSON object")
        obj[key] = value
    return obj


def _check_depth(text: str) -> None:
    """Refuse nesting deeper than MAX_JSON_DEPTH before parsing (strings removed, brackets counted with numpy)."""
    import numpy as np

    if text.count("[") + text.count("{") <= MAX_JSON_DEPTH:
        return
    skeleton = _STRING.sub("", text).encode("utf-8", "replace").translate(_BRACKETS)
    codes = np.frombuffer(skeleton, dtype=np.uint8)
    steps = np.where(codes == 1, 1, 0) - np.where(codes == 2, 1, 0)
    if steps.size and int(np.cumsum(steps, dtype=np.int64).max()) > MAX_JSON_DEPTH:
        raise MalformedInput(f"JSON nested more than {MAX_JSON_DEPTH} levels deep (the limit)")


def _parse(text: str, where: str, parse_float):
    def parse_int(literal):
        try:
            return integer_text(literal)
        except NumberSyntaxError as exc:
            raise MalformedInput(str(exc)) from None

    def parse_decimal(literal):
        try:
            return parse_float(literal)
        except NumberSyntaxError as exc:
            raise MalformedInput(str(exc)) from None

    try:
        _check_depth(text)
        return json.loads(text, parse_float=parse_decimal, parse_int=parse_int, parse_constant=_reject_constant,
                          object_pairs_hook=_no_duplicate_keys)
    except MalformedInput as exc:
        if exc.message.endswith("is not a number this format accepts"):  # say where the NaN / Infinity is
            found = _constant_path(json.loads(text, parse_float=str, parse_int=str, parse_constant=_Constant))
            if found is not None:
                raise MalformedInput(f"{found[1]} is not a number (JSON numbers are finite; write the value)",
                                     f"{where}: {found[0]}" if found[0] else where) from None
        raise MalformedInput(exc.message, where) from None
    except json.JSONDecodeError as exc:
        raise MalformedInput(f"invalid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}", where) from None
    except RecursionError:  # belt and braces: the depth check above should make this unreachable
        raise MalformedInput(f"JSON nested too deeply (limit {MAX_JSON_DEPTH})", where) from None


def loads_exact(text: str, where: str = "<input>"):
    """Parse JSON text; decimals become exact ``mpq``, integers stay ``int``.  Bounded: nesting depth, digits and
    exponents of every number (:mod:`amapf_verify.numbers.parse`); duplicate keys, NaN and Infinity are malformed."""
    return _parse(text, where, decimal_to_rational)


def _read_text(path, what: str) -> str:
    p = Path(path)
    try:
        if p.exists() and not p.is_file():
            raise MalformedInput(f"{what} is not a regular file", str(p))
        return p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise MalformedInput(f"{what} not found", str(p)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise MalformedInput(f"cannot read {what}: {exc}", str(p)) from None


def load_exact(path: "str | os.PathLike", what: str = "file"):
    """Read and parse a JSON file exactly; a missing or unreadable file is malformed input."""
    return loads_exact(_read_text(path, what), str(path))


def load_strict(path: "str | os.PathLike", what: str = "file"):
    """Read a JSON file with the same checks as :func:`load_exact` but decimals as doubles (results, certificates
    whose numbers are display values or exact text)."""
    return _parse(_read_text(path, what), str(path), float)


def dumps(obj) -> str:
    """Deterministic JSON text (sorted keys are NOT used: field order is part of the documented formats)."""
    return json.dumps(obj, indent=1, ensure_ascii=False, allow_nan=False) + "\n"


def write_json(path: "str | os.PathLike", obj) -> None:
    write_atomic(path, dumps(obj))
