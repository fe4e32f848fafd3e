"""The kernels by name: ``get_kernel("float" | "exact" | "symbolic")``, one instance of each."""

from __future__ import annotations

from .exact_kernel import ExactKernel
from .float_kernel import FloatKernel
from .kernel import Kernel

KERNEL_NAMES = ("float", "exact", "symbolic")

_KERNELS: dict[str, Kernel] = {}


def get_kernel(name: "str | Kernel") -> Kernel:
    """The kernel called ``name`` (``"float"``, ``"exact"`` or ``"symbolic"``); a Kernel passes through."""
    if isinstance(name, Kernel):
        return name
    if name not in _KERNELS:
        if name == "float":
            cls = FloatKernel
        elif name == "exact":
            cls = ExactKernel
        elif name == "symbolic":
            from .symbolic import SymbolicKernel as cls  # sympy takes a while to import: only when asked for
        else:
            raise ValueError(f"unknown kernel {name!r} (choose from {', '.join(KERNEL_NAMES)})")
        _KERNELS[name] = cls()
    return _KERNELS[name]
