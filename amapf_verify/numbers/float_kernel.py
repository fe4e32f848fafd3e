"""The ``float`` kernel: IEEE doubles.  Fast; may misjudge near-degenerate cases (that is what it is for: the
exact re-check shows where)."""

from __future__ import annotations

import math

from .kernel import Kernel


_DOUBLE_MAX = 1.7976931348623157e308


def _log10(q) -> float:
    import gmpy2

    return float(gmpy2.log10(abs(gmpy2.mpfr(q))))


class FloatKernel(Kernel):
    name = "float"
    exact = False

    def from_rational(self, q) -> float:
        try:
            return float(q)  # gmpy2 rounds mpq → double to nearest
        except OverflowError:
            from ..errors import MalformedInput

            raise MalformedInput(f"a value of magnitude about 10^{_log10(q):.0f} is beyond the double range "
                                 f"(±{_DOUBLE_MAX:.3g}); the float kernel cannot hold it — use --kernel exact",
                                 "--kernel float") from None

    def num(self, x):
        from . import exact

        if isinstance(x, exact.Real):
            return exact.to_float(x)
        return super().num(x)

    def _num_other(self, x):
        if isinstance(x, float):
            if not math.isfinite(x):
                raise ValueError(f"not a finite number: {x!r}")
            return x
        return super()._num_other(x)

    def sqrt(self, x) -> float:
        # a radicand that is ≥ 0 exactly can come out as −1e−17 in floats: clamp instead of failing
        return math.sqrt(x) if x > 0.0 else 0.0

    def sign(self, x) -> int:
        return (x > 0.0) - (x < 0.0)

    def to_float(self, x) -> float:
        return float(x)

    def to_str(self, x) -> str:
        x = float(x)
        if x.is_integer() and abs(x) < 2**53:
            return str(int(x))
        return repr(x)

    def to_json(self, x):
        x = float(x)
        if x.is_integer() and abs(x) < 2**53:
            return int(x)
        return x

    def interval(self, x) -> tuple[float, float]:
        return (x, x)
