"""Plans: which agent moves to which goal along which continuous path (segments and circular arcs) — exactly.

JSON format (README, "Plan format")::

    {"radius": 1, "kind": "sequential", "algorithm": "relaxed", "kernel": "exact",
     "moves": [{"agent": 3, "goal": 7,
                "path": {"start": [x, y], "pieces": [{"line": [x, y]},
                                                     {"arc": {"center": [x, y], "to": [x, y], "ccw": true}}]}}]}

``agent`` indexes the instance's ``starts``, ``goal`` its ``goals``.  A ``line`` piece goes straight from the
current point to the given point; an ``arc`` piece turns round ``center`` (counter-clockwise when ``ccw``) from the
current point to ``to``; its radius is the distance from its first point to the centre.  ``"kind": "timed"`` plans
give each move ``"times": [t0, t1, …]`` at its piece boundaries (one more than the pieces), constant speed on a
piece.  Numbers are JSON numbers (exact decimals) or exact strings of the number grammar (``"3/2 + sqrt(3)/4"``);
they are read into the exact kernel, so a plan read back is exactly the plan written.

Timed plans may also hold ``{"wait": [x, y]}`` pieces (stand at the current point, which must be [x, y]) and declare
``"agents": "anonymous" | "labeled"`` (labeled: agent i must end at goal i), ``"at_goal": "stay" | "vanish"`` (what an
agent does after its last piece) and ``"max_speed": V`` (default 1); docs/formats.md, "Timed plans", and the JSON
schema docs/schema/plan.schema.json.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

from ..errors import MalformedInput
from ..geometry import pieces as geometry_pieces
from ..jsonio import load_exact, loads_exact
from ..numbers import get_kernel
from ..numbers.reading import read_exact_number, shown

PLAN_KINDS = ("sequential", "timed")
AGENT_KINDS = ("anonymous", "labeled")
AT_GOAL = ("stay", "vanish")


@dataclass(frozen=True)
class Line:
    """Straight piece from the current point to ``to``."""

    to: tuple


@dataclass(frozen=True)
class Wait(Line):
    """Standing still at ``to`` (timed plans): a line of length zero, so every consumer that draws or measures
    lines handles it; the certifier checks that ``to`` is exactly the current point."""


@dataclass(frozen=True)
class Arc:
    """Circular piece round ``center`` from the current point to ``to``; counter-clockwise when ``ccw``."""

    center: tuple
    to: tuple
    ccw: bool


@dataclass(frozen=True)
class Path:
    start: tuple
    pieces: list

    def points(self) -> list:
        """The start and every piece's end point."""
        return [self.start] + [p.to for p in self.pieces]

    @property
    def end(self):
        return self.pieces[-1].to if self.pieces else self.start

    def pieces_in(self, K) -> list:
        """The path as the geometry's pieces (:class:`~amapf_verify.geometry.pieces.Segment` /
        :class:`~amapf_verify.geometry.pieces.Arc`) with coordinates in kernel K; piece k+1 starts where piece k
        ends (by construction of the format).  The one conversion from the JSON record to the geometry."""
        out, cur = [], (K.num(self.start[0]), K.num(self.start[1]))
        for pc in self.pieces:
            to = (K.num(pc.to[0]), K.num(pc.to[1]))
            if isinstance(pc, Arc):
                centre = (K.num(pc.center[0]), K.num(pc.center[1]))
                out.append(geometry_pieces.Arc(centre, cur, to, bool(pc.ccw)))
            else:
                out.append(geometry_pieces.Segment(cur, to))
            cur = to
        return out

    def length_ball(self):
        """A rigorous arb ball containing the path's length (:func:`amapf_verify.geometry.lengths.path_length`)."""
        from ..geometry.lengths import path_length

        return path_length(self.pieces_in(get_kernel("exact")))

    @classmethod
    def from_pieces(cls, start, pieces) -> "Path":
        """The JSON record of a path from ``start`` along geometry pieces (the inverse of :meth:`pieces_in`)."""
        return cls(start, [Arc(p.center, p.end, p.ccw) if isinstance(p, geometry_pieces.Arc) else Line(p.end)
                           for p in pieces])


@dataclass(frozen=True)
class Move:
    agent: int
    goal: int
    path: Path
    times: list | None = None
    #: free-form annotations a producer may attach (e.g. the planner's branch "5" / "6a" / "6b"); never trusted
    info: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Plan:
    moves: list
    radius: object = 1
    kind: str = "sequential"
    algorithm: str | None = None
    kernel: str | None = None
    agents: str = "anonymous"  # "labeled": agent i must end at goal i
    at_goal: str = "stay"  # timed plans: after its last piece an agent stays at its goal, or "vanish"es
    max_speed: object = 1  # timed plans: no piece may be faster (exact number)

    # ----- JSON -----------------------------------------------------------------------------------------------
    def to_json(self, kernel="exact") -> dict:
        """JSON with every number written exactly by ``kernel`` (the kernel the numbers live in)."""
        K = get_kernel(kernel)

        def pt(p):
            return [K.to_json(p[0]), K.to_json(p[1])]

        moves = []
        for mv in self.moves:
            pieces = []
            for pc in mv.path.pieces:
                if isinstance(pc, Wait):
                    pieces.append({"wait": pt(pc.to)})
                elif isinstance(pc, Line):
                    pieces.append({"line": pt(pc.to)})
                else:
                    pieces.append({"arc": {"center": pt(pc.center), "to": pt(pc.to), "ccw": bool(pc.ccw)}})
            m = {"agent": mv.agent, "goal": mv.goal, "path": {"start": pt(mv.path.start), "pieces": pieces}}
            if mv.times is not None:
                m["times"] = [K.to_json(t) for t in mv.times]
            if mv.info:
                m["info"] = mv.info
            moves.append(m)
        out = {"radius": K.to_json(self.radius), "kind": self.kind}
        if self.agents != "anonymous":  # the defaults are not written: older plans read and write back unchanged
            out["agents"] = self.agents
        if self.at_goal != "stay":
            out["at_goal"] = self.at_goal
        if self.max_speed != 1:
            out["max_speed"] = K.to_json(self.max_speed)
        if self.algorithm is not None:
            out["algorithm"] = self.algorithm
        if self.kernel is not None:
            out["kernel"] = self.kernel
        out["moves"] = moves
        return out

    @classmethod
    def from_json(cls, obj, where: str = "plan") -> "Plan":
        """Read a plan exactly (numbers into the exact kernel)."""
        if not isinstance(obj, dict):
            raise MalformedInput("a plan is a JSON object", where)
        if "moves" not in obj and "starts" in obj:
            raise MalformedInput("this is an instance (it has 'starts'), not a plan (which has 'moves')", where)
        if "moves" not in obj or not isinstance(obj["moves"], list):
            raise MalformedInput("missing list field 'moves'", where)
        kind = obj.get("kind", "sequential")
        if kind not in PLAN_KINDS:
            raise MalformedInput(f"kind must be one of {PLAN_KINDS}, got {kind!r}", f"{where}: kind")
        radius = exact_number(obj.get("radius", 1), f"{where}: radius")
        agents = obj.get("agents", "anonymous")
        if agents not in AGENT_KINDS:
            raise MalformedInput(f"agents must be one of {AGENT_KINDS}, got {agents!r}"[:160], f"{where}: agents")
        at_goal = obj.get("at_goal", "stay")
        if at_goal not in AT_GOAL:
            raise MalformedInput(f"at_goal must be one of {AT_GOAL}, got {at_goal!r}"[:160], f"{where}: at_goal")
        if kind != "timed":
            for key in ("at_goal", "max_speed"):
                if key in obj:
                    raise MalformedInput(f"{key} is for timed plans (\"kind\": \"timed\")", f"{where}: {key}")
        max_speed = exact_number(obj.get("max_speed", 1), f"{where}: max_speed")
        if not max_speed > 0:
            raise MalformedInput(f"max_speed must be positive, got {obj.get('max_speed')!r}", f"{where}: max_speed")
        moves = []
        for i, raw in enumerate(obj["moves"]):
            w = f"{where}: moves[{i}]"
            if not isinstance(raw, dict):
                raise MalformedInput("a move is a JSON object", w)
            agent, goal = raw.get("agent"), raw.get("goal")
            for key, val in (("agent", agent), ("goal", goal)):
                if not isinstance(val, int) or isinstance(val, bool) or val < 0:
                    raise MalformedInput(f"{key} must be a non-negative integer index, got {val!r}", f"{w}.{key}")
            start, pieces = read_path(raw.get("path"), f"{w}.path", waits=kind == "timed")
            times = None
            if kind == "timed":
                raw_times = raw.get("times")
                if not isinstance(raw_times, list) or len(raw_times) != len(pieces) + 1:
                    raise MalformedInput(f"a timed move needs {len(pieces) + 1} times (one per piece boundary)",
                                         f"{w}.times")
                times = [exact_number(t, f"{w}.times[{k}]") for k, t in enumerate(raw_times)]
            info = raw.get("info") or {}
            moves.append(Move(agent, goal, Path(start, pieces), times, info if isinstance(info, dict) else {}))
        return cls(moves=moves, radius=radius, kind=kind, algorithm=obj.get("algorithm"), kernel=obj.get("kernel"),
                   agents=agents, at_goal=at_goal, max_speed=max_speed)


def snap_to_exact(plan: Plan, instance=None, tolerance=None, moved: "list | None" = None) -> Plan:
    """The plan with every number made exact and every arc ending exactly on its circle.

    With ``instance``, a move's first point and last point are also replaced by its agent's exact start and its
    goal's exact position when they are close to them: with ``tolerance`` None, when they are the doubles nearest
    to them (a float planner cannot write 1/3 or 2√3-ish input coordinates exactly); with a ``tolerance`` (an
    exact number, in units of r: ``check --snap=TOL``), when they lie within ``tolerance · r`` of them.  The
    first and last pieces are then straight or arc pieces to the exact points.  The radius likewise becomes the
    instance's exact radius when it is the double nearest to it (1/5, say), or within ``tolerance · r``.

    A float planner's arc end is off its circle by rounding (~10⁻¹⁶), which makes the path discontinuous in exact
    terms.  Here each number becomes the exact rational of its double, and each arc's ``to`` is moved radially onto
    the circle through the arc's start: ``c + (to − c)·√(ρ² / |to − c|²)``, ρ² = |start − c|² — a single square root
    of a rational when the arc starts at a rational point (with a ``tolerance``: only when that moves it at most
    ``tolerance · r``).  The next piece starts where the snapped arc ends, so the result is a continuous path; the
    certifier then decides its safety exactly like any other plan.  Every number moved is appended to ``moved``
    (:class:`~amapf_verify.model.snap.Moved`), when given.
    """
    from .snap import Moved, snap_point, snap_value

    K = get_kernel("exact")
    r = K.num(instance.radius if instance is not None else plan.radius)
    limit = None if tolerance is None else K.num(tolerance) * r
    record = moved if moved is not None else []

    def pt(p):
        return (K.num(p[0]), K.num(p[1]))

    def snapped(p, exact_point, what, m, piece):
        q, d = snap_point(p, exact_point, limit)
        if d is not None:
            record.append(Moved(what, m, piece, d, K.to_float(d)))
        return q

    moves = []
    for m, mv in enumerate(plan.moves):
        s_exact = g_exact = None
        if instance is not None and mv.agent < len(instance.starts) and mv.goal < len(instance.goals):
            s_exact, g_exact = instance.starts[mv.agent], instance.goals[mv.goal]
        cur = snapped(mv.path.start, s_exact, "start", m, None)
        start, pieces = cur, []
        for k, pc in enumerate(mv.path.pieces):
            to = snapped(pc.to, g_exact, "end", m, k) if k == len(mv.path.pieces) - 1 else pt(pc.to)
            if isinstance(pc, Wait):
                pieces.append(Wait(to))
            elif isinstance(pc, Arc):
                c = pt(pc.center)
                rho_sq = (cur[0] - c[0]) ** 2 + (cur[1] - c[1]) ** 2
                d_sq = (to[0] - c[0]) ** 2 + (to[1] - c[1]) ** 2
                if K.sign(d_sq) > 0 and K.cmp(d_sq, rho_sq) != 0:
                    shift = K.sqrt(d_sq) - K.sqrt(rho_sq)  # the radial move onto the circle
                    shift = shift if K.sign(shift) > 0 else -shift
                    if limit is None or K.cmp(shift, limit) <= 0:
                        f = K.sqrt(rho_sq / d_sq)
                        to = (c[0] + (to[0] - c[0]) * f, c[1] + (to[1] - c[1]) * f)
                        record.append(Moved("arc end", m, k, shift, K.to_float(shift)))
                pieces.append(Arc(c, to, pc.ccw))
            else:
                pieces.append(Line(to))
            cur = to
        times = None if mv.times is None else [K.num(t) for t in mv.times]
        moves.append(Move(mv.agent, mv.goal, Path(start, pieces), times, dict(mv.info)))
    radius = K.num(plan.radius)
    if instance is not None:  # a float planner's 1/5 is a double; a 6-digit printer's 1/3 is 0.333333
        radius, d = snap_value(plan.radius, instance.radius, limit)
        if d is not None:
            record.append(Moved("radius", None, None, d, K.to_float(d)))
    return Plan(moves=moves, radius=radius, kind=plan.kind, algorithm=plan.algorithm, kernel=plan.kernel,
                agents=plan.agents, at_goal=plan.at_goal, max_speed=plan.max_speed)


def snap_durations(plan: Plan, tolerance) -> tuple:
    """A timed plan with each moving straight section's duration made exactly length / max_speed when it is within
    ``tolerance`` of it (a distance: |duration·V − length| ≤ tolerance), and the sections' start times rebuilt as
    sums of the durations before them (as CCBS writes them).  Waits and arcs keep their durations (an arc's length
    is transcendental, not an exact number).  For logs that print durations with 17 digits: 0.99999999999999911 for
    a section of length 1.  Returns (plan, [(move, piece, |change| as a float)] of the durations changed)."""
    if plan.kind != "timed":
        return plan, []
    K = get_kernel("exact")
    V, tol = K.num(plan.max_speed), K.num(tolerance)
    moves, changed = [], []
    for m, mv in enumerate(plan.moves):
        times = [K.num(t) for t in mv.times]
        new, cur = [times[0]], mv.path.start
        for k, pc in enumerate(mv.path.pieces):
            dt = times[k + 1] - times[k]
            if type(pc) is Line:
                dx, dy = K.num(pc.to[0]) - K.num(cur[0]), K.num(pc.to[1]) - K.num(cur[1])
                exact_dt = K.sqrt(dx * dx + dy * dy) / V
                off = dt - exact_dt
                size = off if K.sign(off) > 0 else -off
                if K.sign(size) != 0 and K.cmp(size * V, tol) <= 0:
                    changed.append((m, k, K.to_float(size)))
                    dt = exact_dt
            new.append(new[-1] + dt)
            cur = pc.to
        moves.append(Move(mv.agent, mv.goal, mv.path, new, dict(mv.info)))
    return Plan(moves=moves, radius=plan.radius, kind=plan.kind, algorithm=plan.algorithm, kernel=plan.kernel,
                agents=plan.agents, at_goal=plan.at_goal, max_speed=plan.max_speed), changed


def plan_output_json(plan: Plan, instance=None) -> dict:
    """The JSON a planner writes for ``plan``: exact and symbolic plans with their own exact numbers; a float plan
    snapped exactly (:func:`snap_to_exact`) — arc ends on their circles, path ends on the exact starts and goals — so
    that a certifier judges the float planner's motion, not the rounding of its end points.  ``"kernel"`` still
    names the kernel that planned."""
    if plan.kernel == "float":
        return snap_to_exact(plan, instance).to_json("exact")
    return plan.to_json(plan.kernel or "exact")


def path_length_ball(path: dict, where: str = "path"):
    """:meth:`Path.length_ball` of a path JSON object (plan or trace), read exactly by :func:`read_path` (waits
    allowed: they have length zero)."""
    start, pieces = read_path(path, where, waits=True)
    return Path(start, pieces).length_ball()


def read_path(raw, where: str, waits: bool = False) -> tuple:
    """A path JSON object ``{"start": [x, y], "pieces": [...]}`` as (start, pieces), numbers exact; ``waits``:
    ``{"wait": [x, y]}`` pieces are allowed (timed plans)."""
    if not isinstance(raw, dict) or "start" not in raw or not isinstance(raw.get("pieces"), list):
        raise MalformedInput("path must be {\"start\": [x, y], \"pieces\": [...]}", where)
    start = exact_pair(raw["start"], f"{where}.start")
    pieces = []
    for k, pc in enumerate(raw["pieces"]):
        pw = f"{where}.pieces[{k}]"
        _check_piece_keys(pc, pw)
        if isinstance(pc, dict) and set(pc) == {"line"}:
            pieces.append(Line(exact_pair(pc["line"], f"{pw}.line")))
        elif isinstance(pc, dict) and set(pc) == {"wait"}:
            if not waits:
                raise MalformedInput("a wait piece needs a timed plan (\"kind\": \"timed\")", f"{pw}.wait")
            pieces.append(Wait(exact_pair(pc["wait"], f"{pw}.wait")))
        elif isinstance(pc, dict) and set(pc) == {"arc"} and isinstance(pc["arc"], dict):
            a = pc["arc"]
            if not isinstance(a.get("ccw"), bool):
                raise MalformedInput("arc needs \"ccw\": true|false", f"{pw}.arc.ccw")
            pieces.append(Arc(exact_pair(a.get("center"), f"{pw}.arc.center"),
                              exact_pair(a.get("to"), f"{pw}.arc.to"), a["ccw"]))
        else:
            raise MalformedInput("a piece is {\"line\": [x, y]}, {\"arc\": {\"center\", \"to\", \"ccw\"}} or, in "
                                 "timed plans, {\"wait\": [x, y]}", pw)
    return start, pieces


#: the keys of each piece kind (the one key naming the kind, and the keys of its object when it has one)
PIECE_KEYS = {"line": None, "wait": None, "arc": ("center", "to", "ccw")}


def _check_piece_keys(pc, where: str) -> None:
    """Name an unknown or missing key of a piece, rather than repeating the whole piece grammar."""
    kinds = " or ".join(f'"{k}"' for k in PIECE_KEYS)
    if not isinstance(pc, dict):
        raise MalformedInput(f"a piece is a JSON object with one key, {kinds}; got {shown(pc)}", where)
    named = [k for k in pc if k in PIECE_KEYS]
    unknown = [k for k in pc if k not in PIECE_KEYS]
    if unknown:
        extra = f" beside {named[0]!r}" if named else ""
        raise MalformedInput(f"unknown key {unknown[0]!r}{extra} in a piece (a piece has one key, {kinds})", where)
    if len(named) != 1:
        raise MalformedInput(f"a piece has exactly one key, {kinds}; got {len(named)}", where)
    kind = named[0]
    fields = PIECE_KEYS[kind]
    if fields is not None:
        inner = pc[kind]
        if not isinstance(inner, dict):
            raise MalformedInput(f"{kind} must be an object with keys {', '.join(fields)}; got {shown(inner)}",
                                 f"{where}.{kind}")
        for key in inner:
            if key not in fields:
                raise MalformedInput(f"unknown key {key!r} in an {kind} (its keys: {', '.join(fields)})",
                                     f"{where}.{kind}")
        for key in fields:
            if key not in inner:
                raise MalformedInput(f"missing key {key!r} in an {kind} (its keys: {', '.join(fields)})",
                                     f"{where}.{kind}")


def exact_number(value, where: str):
    """A plan number as an exact-kernel number: the one number reader every input uses."""
    return read_exact_number(value, where)


def exact_pair(value, where: str) -> tuple:
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise MalformedInput(f"expected a point [x, y], got {shown(value)}", where)
    return (exact_number(value[0], f"{where}[0]"), exact_number(value[1], f"{where}[1]"))


def load_plan(source: "str | os.PathLike | dict") -> Plan:
    """Read a plan from a JSON file path, JSON text or a parsed dict (exactly)."""
    if isinstance(source, dict):
        return Plan.from_json(source)
    text = str(source)
    if text.lstrip().startswith("{"):
        return Plan.from_json(loads_exact(text, "<plan text>"))
    return Plan.from_json(load_exact(source, "plan file"), str(source))
