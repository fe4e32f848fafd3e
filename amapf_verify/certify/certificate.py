"""The certificate: every violation and the two minima (agent gap, obstacle clearance), exact text + float.

Distances are reported as the centre distance ``distance`` (agents: between two centres; clearance: from a centre
to the obstacle region or the outside of ``bounds``), the bound it must reach (``required``: 2r for agents, r for
obstacles) and ``gap = distance − required`` (negative exactly when violated; touching, gap 0, is safe).  Every
violation with a size also carries ``depth_r``: how far it is short, in units of r (so that a 0.29 r overlap and a
10⁻¹⁷ r one never look alike).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

CERTIFICATE_FORMAT = "amapf-verify-certificate/1"


@dataclass
class Violation:
    check: str  # continuity | arc_off_circle | wrong_goal | label | moved_twice | agent_gap | clearance | bounds | goals | timing | speed | undecided
    message: str
    move: int | None = None
    agent: int | None = None
    piece: int | None = None
    other_agent: int | None = None
    obstacle: int | str | None = None  # polygon index, or "bounds"
    distance: str | None = None
    distance_float: float | None = None
    required: str | None = None
    gap: str | None = None
    gap_float: float | None = None
    time: list | None = None  # timed plans: [t_lo, t_hi] (floats) enclosing the instant
    also_pieces: list | None = None  # other pieces that reported the same contact (merged, see merge_duplicates)
    point: dict | None = None  # the moving centre at the closest approach: {"exact": [x, y], "float": [x, y]}
    parameter: float | None = None  # where on the piece: t in [0, 1] (segment), fraction of the turn (arc)
    other_point: dict | None = None  # timed agent gaps: the other agent's centre at that instant
    depth_r: float | None = None  # the shortfall in units of r (a lower bound when only enclosed: depth_r_bounds)
    depth_r_bounds: list | None = None  # [lo, hi] enclosing the depth in r when it is not exact (branch and bound)

    def to_json(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if v is not None}


def measure(K, sq, required):
    """(distance, gap) exactly from a squared distance and the required distance."""
    d = K.sqrt(sq)
    return d, d - required


def gap_violation(K, kind, describe, where: dict, sq, required) -> "Violation":
    """A violation at squared distance ``sq`` where ``required`` is needed; ``describe(distance_text)`` says what
    came too close, e.g. ``lambda d: f"agent 3 comes within {d} of standing agent 5"``."""
    d, gap = measure(K, sq, required)
    r = required / 2 if kind == "agent_gap" else required
    return Violation(kind, f"{describe(f'{K.to_float(d):.17g}')} (needs {K.to_str(required)}; "
                     f"{shortfall(K, gap, r)})", **where,
                     distance=K.to_str(d), distance_float=K.to_float(d), required=K.to_str(required),
                     gap=K.to_str(gap), gap_float=K.to_float(gap), depth_r=depth_in_r(K, gap, r))


def depth_in_r(K, gap, r) -> float:
    """How far a (negative) gap is short, in units of r, as a float for display (0 when touching)."""
    return K.to_float(-gap / r) if K.sign(gap) < 0 else 0.0


def shortfall(K, gap, r=None) -> str:
    """'short by 6.8e-30 (6.8e-30 r)' for a negative gap: the size of the violation, so that a rounding-sized one
    reads as such (the distance itself may print as the bound: 1 − 10⁻³⁰ is 1 in a double)."""
    size = K.to_float(-gap)
    in_r = "" if r is None or K.cmp(r, K.num(1)) == 0 else f" = {depth_in_r(K, gap, r):.2g} r"
    if size > 0:
        return f"short by {size:.2g}{in_r}"
    return f"short by {K.to_str(-gap)[:60]} (below the double range)" if K.sign(gap) < 0 else "touching"


def merge_duplicates(violations: list) -> list:
    """One violation per contact: the same agents (or agent and obstacle) at the same exact distance, reported by
    two adjacent pieces (a contact at the joint of two pieces) or twice, are merged into the first report; the
    pieces that also reported it are listed under ``also_pieces``."""
    out, seen = [], {}
    for v in violations:
        key = None
        if v.gap is not None:
            key = (v.check, v.move, v.agent, v.other_agent, v.obstacle, v.distance)
        if key is not None and key in seen:
            first = seen[key]
            if v.piece is not None and v.piece != first.piece and v.piece not in (first.also_pieces or []):
                first.also_pieces = (first.also_pieces or []) + [v.piece]
            continue
        if key is not None:
            seen[key] = v
        out.append(v)
    return out


class Minimum:
    """The smallest squared distance offered so far, exactly, with where it occurs.  ``hi`` is a double upper
    bound of it (for the filter: a candidate whose lower bound exceeds ``hi`` cannot become the minimum)."""

    def __init__(self, K):
        self.K = K
        self.sq = None
        self.where: dict = {}
        self.hi = np.inf
        self.enclosure = None

    def offer(self, sq, where: dict) -> None:
        K = self.K
        if self.sq is None or K.cmp(sq, self.sq) < 0:
            self.sq, self.where = sq, dict(where)
            self.hi = min(self.hi, K.interval(sq)[1] if K.exact else float(sq))

    def offer_enclosure(self, lo: float, hi: float, where: dict) -> None:
        """A minimum known only to lie in [lo, hi] (doubles; timed arcs, by branch and bound).  If it may be below
        the exact minimum, the certificate reports the enclosure instead of an exact value."""
        if self.enclosure is None or lo < self.enclosure[0]:
            self.enclosure = (lo, hi, dict(where))
        self.hi = min(self.hi, hi)

    def to_json(self, required) -> dict | None:
        K = self.K
        enc = self.enclosure
        if enc is not None and (self.sq is None or enc[0] < (K.interval(self.sq)[0] if K.exact else self.sq)):
            import math

            lo, hi = math.sqrt(max(enc[0], 0.0)), math.sqrt(hi) if (hi := enc[1]) < math.inf else math.inf
            req = K.to_float(required)
            return {"distance": None, "exact": False, "distance_bounds_float": [lo, hi],
                    "required": K.to_str(required), "gap_bounds_float": [lo - req, hi - req],
                    **{k: v for k, v in enc[2].items() if v is not None}}
        if self.sq is None:
            return None
        d, gap = measure(K, self.sq, required)
        return {"exact": True, "distance": K.to_str(d), "distance_float": K.to_float(d), "required": K.to_str(required),
                "gap": K.to_str(gap), "gap_float": K.to_float(gap),
                **{k: v for k, v in self.where.items() if v is not None}}


@dataclass
class Certificate:
    """Result of :func:`amapf_verify.certify.certify`.  ``certified`` is True exactly when no violation was found
    (in timed plans an undecided instant is a violation).  A trace re-check, when attached, is reported beside it
    and does not change it: the plan's safety does not depend on how it was found."""

    kernel: str
    kind: str
    radius_text: str
    violations: list = field(default_factory=list)
    min_agent_gap: dict | None = None
    min_clearance: dict | None = None
    counts: dict = field(default_factory=dict)
    recheck: object = None  # a DecisionReport when a trace was re-checked

    @property
    def certified(self) -> bool:
        return not self.violations

    @property
    def undecided(self) -> bool:
        """Not certified only because some question stayed undecided: nothing was found violated (exit 3)."""
        return bool(self.violations) and all(v.check == "undecided" for v in self.violations)

    def to_json(self) -> dict:
        out = {"format": CERTIFICATE_FORMAT, "certified": self.certified, "kernel": self.kernel,
               "kind": self.kind, "radius": self.radius_text,
               "violations": [v.to_json() for v in self.violations],
               "min_agent_gap": self.min_agent_gap, "min_clearance": self.min_clearance, "counts": self.counts}
        if self.undecided:
            out["verdict"] = "undecided"
        if self.recheck is not None:
            out["recheck"] = self.recheck.to_json()
        return out
