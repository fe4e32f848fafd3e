"""Optional dependencies (pip extras) and the one-line message when one is missing.

The core install (``pip install amapf-verify``) is enough for ``validate``, ``check``, ``plan``, the importers and
schedules.  ``[proofs]`` adds the SMT solvers, ``[report]`` matplotlib for every figure, ``[search]`` hypothesis;
``[all]`` is all three.  A command that needs an extra says so before any work (``require``), and a missing
module discovered later still ends in one line naming the extra (``cli.main`` calls :func:`missing_extra`).
"""

from __future__ import annotations

import importlib.util

from .errors import MalformedInput

#: extra → the modules it provides (import names)
EXTRAS = {"proofs": ("z3", "cvc5"), "report": ("matplotlib",), "search": ("hypothesis",), "sweep": ("distributed",)}
#: import name → (extra, distribution name)
MODULES = {"z3": ("proofs", "z3-solver"), "cvc5": ("proofs", "cvc5"), "matplotlib": ("report", "matplotlib"),
           "hypothesis": ("search", "hypothesis"), "distributed": ("sweep", "dask[distributed]"),
           "dask": ("sweep", "dask[distributed]")}


class MissingExtra(MalformedInput):
    """An optional dependency the command needs is not installed (exit 2, one line naming the extra)."""


def installed(module: str) -> bool:
    try:
        return importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):
        return False


def message(extra: str, missing: "list[str]", why: str) -> str:
    dists = ", ".join(MODULES[m][1] for m in missing)
    return f"{why} needs the '{extra}' extra ({dists} not installed): pip install 'amapf-verify[{extra}]'"


def require(extra: str, why: str, where: str = "install") -> None:
    """Raise :class:`MissingExtra` unless every module of ``extra`` is importable."""
    missing = [m for m in EXTRAS[extra] if not installed(m)]
    if missing:
        raise MissingExtra(message(extra, missing, why), where)


def missing_extra(exc: ModuleNotFoundError) -> "MissingExtra | None":
    """The one-line error for a ModuleNotFoundError of an optional dependency (None for any other module)."""
    top = (exc.name or "").split(".")[0]
    if top not in MODULES:
        return None
    extra = MODULES[top][0]
    return MissingExtra(message(extra, [top], "this command"), "install")
