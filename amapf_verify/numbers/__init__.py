"""Number kernels: ``float`` (IEEE doubles), ``exact`` (rationals and filtered exact real algebraic numbers),
``symbolic`` (sympy, the reference).  ``get_kernel(name)`` returns one; see :mod:`.kernel` for the interface."""

from .exact import ExactnessError, Real
from .kernel import Kernel
from .parse import NumberSyntaxError, decimal_to_rational
from .registry import KERNEL_NAMES, get_kernel

__all__ = [
    "KERNEL_NAMES",
    "ExactnessError",
    "Kernel",
    "NumberSyntaxError",
    "Real",
    "decimal_to_rational",
    "get_kernel",
]
