"""Exact JSON reading and atomic writing.

JSON numbers are read as the exact decimals written (``parse_float`` receives the literal text, never a float);
NaN and Infinity are malformed.  Outputs are written to a temporary file in the same folder and renamed, so a
failed run never leaves a half-written file.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

from .errors import MalformedInput
from .numbers.parse import decimal_to_rational


def _reject_constant(name: str):
    raise MalformedInput(f"{name} is not a number this format accepts")


def loads_exact(text: str, where: str = "<input>"):
    """Parse JSON text; floats become exact ``mpq``, integers stay ``int``."""
    try:
        return json.loads(text, parse_float=decimal_to_rational, parse_constant=_reject_constant)
    except MalformedInput as exc:
        raise MalformedInput(exc.message, where) from None
    except json.JSONDecodeError as exc:
        raise MalformedInput(f"invalid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}", where) from None


def load_exact(path: "str | os.PathLike", what: str = "file"):
    """Read and parse a JSON file exactly; a missing or unreadable file is malformed input."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise MalformedInput(f"{what} not found", str(p)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise MalformedInput(f"cannot read {what}: {exc}", str(p)) from None
    return loads_exact(text, str(p))


def dumps(obj) -> str:
    """Deterministic JSON text (sorted keys are NOT used: field order is part of the documented formats)."""
    return json.dumps(obj, indent=1, ensure_ascii=False, allow_nan=False) + "\n"


def write_atomic(path: "str | os.PathLike", data: "str | bytes") -> None:
    """Write to a temporary file beside ``path`` and rename it into place (never a half-written output)."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=str(p.parent))
    try:
        with os.fdopen(fd, mode, **({} if mode == "wb" else {"encoding": "utf-8"})) as fh:
            fh.write(data)
        os.replace(tmp, p)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def write_json(path: "str | os.PathLike", obj) -> None:
    write_atomic(path, dumps(obj))
