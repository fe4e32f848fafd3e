"""The number-kernel interface: one bundle of a number type and its exact-sign operations.  The concrete kernels
(:mod:`.float_kernel`, :mod:`.exact_kernel`, :mod:`.symbolic`) implement it; :mod:`.registry` chooses one by name.

Algorithms are written once against this interface (CGAL's kernel idea): numbers combine with Python's
``+ - * /`` operators; everything that *decides* goes through :meth:`Kernel.sign` / :meth:`Kernel.cmp`, which are
exact for ``exact`` and ``symbolic`` and plain IEEE comparisons for ``float``.  Constructions take square roots
only through :meth:`Kernel.sqrt`.  Every number can be written exactly (:meth:`Kernel.to_json`) and read back
(:meth:`Kernel.num`).
"""

from __future__ import annotations

from abc import ABC, abstractmethod

from .parse import parse_expression

class Kernel(ABC):
    #: "float" | "exact" | "symbolic"
    name: str
    #: True when every sign this kernel decides is right
    exact: bool

    # ----- building numbers ---------------------------------------------------------------------------------
    @abstractmethod
    def from_rational(self, q):
        """A kernel number equal to the rational q (an ``mpq``; float kernel: rounded to nearest)."""

    @abstractmethod
    def sqrt(self, x):
        """√x for x ≥ 0 (exact kernels raise ValueError for x < 0; float clamps tiny negatives to 0)."""

    def num(self, x):
        """Any exactly-given value as a kernel number: int, Fraction, mpq, float (its exact binary value),
        text of the number grammar (``"3/2 + sqrt(3)/4"``), or a number of another kernel."""
        from . import exact

        if isinstance(x, str):
            return parse_expression(x, self.from_rational, self._checked_sqrt)
        if isinstance(x, exact.Real):
            return self.num(exact.to_str(x))
        if isinstance(x, bool):
            raise TypeError("a boolean is not a number")
        return self._num_other(x)

    def _checked_sqrt(self, x):
        if self.sign(x) < 0:  # text must not spell the root of a negative, even where float would clamp it
            raise ValueError("square root of a negative number")
        return self.sqrt(x)

    def _num_other(self, x):
        from . import exact

        return self.from_rational(exact.rational(x))

    # ----- deciding -------------------------------------------------------------------------------------------
    @abstractmethod
    def sign(self, x) -> int:
        """−1, 0 or 1."""

    def cmp(self, a, b) -> int:
        """sign(a − b)."""
        return self.sign(a - b)

    def is_zero(self, x) -> bool:
        return self.sign(x) == 0

    # ----- reading out --------------------------------------------------------------------------------------
    @abstractmethod
    def to_float(self, x) -> float:
        """Nearest double, for display and float-side computations only."""

    @abstractmethod
    def to_str(self, x) -> str:
        """Exact text in the number grammar (float kernel: the shortest decimal that reads back as x)."""

    def to_json(self, x):
        """A JSON value reading back exactly: an int when x is an integer, else the text of :meth:`to_str`."""
        s = self.to_str(x)
        if s.lstrip("-").isdigit():
            return int(s)
        return s

    @abstractmethod
    def interval(self, x) -> tuple[float, float]:
        """Doubles (lo, hi) with lo ≤ x ≤ hi, for filters that need an error bound."""

    # ----- constants --------------------------------------------------------------------------------------------
    @property
    def zero(self):
        return self.num(0)

    @property
    def one(self):
        return self.num(1)

    def __repr__(self):
        return f"<{self.name} kernel>"
