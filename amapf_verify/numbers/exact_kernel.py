"""The ``exact`` kernel: rationals (gmpy2 ``mpq``) and real algebraic numbers with filtered exact signs
(:mod:`.exact`).  Never wrong."""

from __future__ import annotations

from . import exact
from .kernel import Kernel


class ExactKernel(Kernel):
    name = "exact"
    exact = True

    def from_rational(self, q):
        return exact.rational(q)

    def num(self, x):
        if isinstance(x, (exact.MPQ, exact.Real)):
            return x
        return super().num(x)

    def _num_other(self, x):
        return exact.rational(x)

    def sqrt(self, x):
        return exact.sqrt(x)

    def sign(self, x) -> int:
        return exact.sign(x)

    def to_float(self, x) -> float:
        return exact.to_float(x)

    def to_str(self, x) -> str:
        return exact.to_str(x)

    def interval(self, x) -> tuple[float, float]:
        if isinstance(x, exact.Real):
            return x.iv
        return exact.rational_interval(exact.rational(x))

    @staticmethod
    def is_rational(x) -> bool:
        return isinstance(x, exact.MPQ)
