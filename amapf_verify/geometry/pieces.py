"""The one piece type of paths: :class:`Segment` and :class:`Arc`, with exact kernel-number coordinates.

Every layer above geometry moves along these: the planner's geodesics, the certifier's motion, the schedule, the
strategies and the proofs.  ``amapf_verify.model.plan`` keeps its ``Line`` / ``Arc`` JSON records and converts to
and from this pair (:meth:`amapf_verify.model.plan.Path.pieces_in`, :meth:`~amapf_verify.model.plan.Path.from_pieces`).

* ``Segment(start, end)`` goes straight from ``start`` to ``end``;
* ``Arc(center, start, end, ccw)`` turns round ``center`` from ``start`` to ``end``, counter-clockwise when
  ``ccw``.  Its squared radius ``radius_sq`` is |start − center|² (computed when not given); ``end`` is taken to
  lie on the same circle (the producer's duty; :func:`~amapf_verify.geometry.arcs.arc_is_consistent` checks it
  exactly).  ``start == end`` is an arc of zero length, never a full turn; ``start == center`` is a point too.

Two optional fields never take part in a decision and are not compared: ``radius``, the exact radius when the maker
knows it (the planner's obstacle-offset circles; else None: take ``K.sqrt(radius_sq)``), and ``shadow``, a float
picture a client attaches for its own float filters (the planner's :mod:`planner.paths`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .predicates import squared_distance


@dataclass(frozen=True, slots=True)
class Segment:
    """The straight piece [start, end]."""

    start: tuple
    end: tuple
    shadow: object = field(default=None, compare=False, repr=False)

    def tail_from(self, p, shadow=None) -> "Segment":
        """The part of the segment from its point p to its end."""
        return Segment(p, self.end, shadow)

    def reversed(self) -> "Segment":
        """The same point set traversed from ``end`` to ``start``."""
        return Segment(self.end, self.start)


class Arc:
    """The arc round ``center`` from ``start`` to ``end``; counter-clockwise when ``ccw``.

    A plain slotted class rather than a dataclass so that ``radius_sq`` is computed on first use: the planner makes
    many arcs whose squared radius no decision ever asks for (an eager |start − center|² cost it 4 % more exact
    arithmetic).  Treat it as immutable; equality compares centre, ends and sense."""

    __slots__ = ("center", "start", "end", "ccw", "radius", "shadow", "_radius_sq")

    def __init__(self, center, start, end, ccw=True, radius_sq=None, radius=None, shadow=None):
        self.center, self.start, self.end, self.ccw = center, start, end, ccw
        self._radius_sq, self.radius, self.shadow = radius_sq, radius, shadow

    @property
    def radius_sq(self):
        """|start − center|² (a kernel number; no root)."""
        if self._radius_sq is None:
            self._radius_sq = squared_distance(None, self.start, self.center)
        return self._radius_sq

    def _key(self):
        return (self.center, self.start, self.end, self.ccw)

    def __eq__(self, other):
        return type(other) is Arc and self._key() == other._key()

    def __hash__(self):
        return hash(self._key())

    def __repr__(self):
        return f"Arc(center={self.center!r}, start={self.start!r}, end={self.end!r}, ccw={self.ccw!r})"

    def tail_from(self, p, shadow=None) -> "Arc":
        """The part of the arc from its point p (on its circle) to its end: radius² taken from p."""
        return Arc(self.center, p, self.end, self.ccw, None, self.radius, shadow)

    def reversed(self) -> "Arc":
        """The same point set traversed from ``end`` to ``start``."""
        return Arc(self.center, self.end, self.start, not self.ccw, None, self.radius)
