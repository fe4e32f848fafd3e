"""Re-check of a planner trace: every recorded decision re-evaluated in the exact kernel from the instance and the
trace's own paths (issue 4, "Decision re-check"; trace format in docs/formats.md).

Per iteration:

* **standalone goal** (eq. 6): every point x of every other assigned path has |x − τ| ≥ 2r;
* **last blocker** (eq. 7/8): among the remaining starts other than s_j, the one whose open 2r-disc γ_j leaves
  last, and the exit point γ_j(t) (with the starts tied at that point);
* **branch**: 5 without a blocker; otherwise 6(a) when |γ_j(t) − τ| ≥ 2r, else 6(b);
* **junction**: 6(a) γ_j(t) (at distance exactly 2r from the blocker); 6(b) the point γ_j(t') with
  |γ_j(t') − τ| = 2r (eq. 9 — Lemma 3 says it is unique); for a ``last-exit`` trace always γ_j(t), and at a "6b"
  move (|γ_j(t) − τ| < 2r) the recorded Lemma 5 points: τ, the entry point E (the point of γ_j at distance 2r from
  τ), γ_j(t), s_i;
* **move path**: step 5 γ_j; 6(a)/6(b) the segment [s_i, junction] followed by γ_j after the junction;
* **lemma 2 / 4 points** and the **standing** centres, as recorded.

Discrete decisions are compared exactly.  Constructed points are compared exactly for exact and symbolic traces;
a float trace cannot hold irrational points, so its points agree when within ``FLOAT_POINT_ULPS`` ulps of the
exact construction (relative to the coordinates' magnitude) — a displaced junction of 10⁻¹³ at coordinates ≤ 16
is a disagreement.  This tolerance only classifies the float run; the plan's safety is the certifier's business.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import MalformedInput
from ..geometry.arcs import piece_parameter, point_on_piece
from ..geometry.circles import piece_circle_crossings, piece_points_at_distance
from ..geometry.distances import sq_dist_point_piece
from ..geometry.pieces import Arc, Segment
from ..geometry.predicates import points_equal, squared_distance
from ..model.plan import Path, exact_pair, read_path
from ..numbers import get_kernel

TRACE_FORMAT = "amapf-verify-trace/1"
FLOAT_POINT_ULPS = 8


@dataclass
class DecisionReport:
    """Result of :func:`recheck_trace`: ``agrees`` when every recorded decision is confirmed exactly."""

    trace_kernel: str
    kernel: str
    iterations: int = 0
    disagreements: list = field(default_factory=list)
    checked: dict = field(default_factory=dict)
    #: the assignments' optimality certificates (:mod:`.optimality`); None when the trace records none
    optimality: "dict | None" = None
    #: a float trace planned with a margin (``float_margin.planned_radius``): the radius its decisions were made
    #: at, and re-checked at (exact text); None otherwise
    planned_radius: "str | None" = None

    @property
    def agrees(self) -> bool:
        return not self.disagreements

    def to_json(self) -> dict:
        return {"agrees": self.agrees, "trace_kernel": self.trace_kernel, "kernel": self.kernel,
                "iterations": self.iterations, "checked": self.checked, "disagreements": self.disagreements,
                "optimality": self.optimality, "planned_radius": self.planned_radius}


# ----- reading the trace -----------------------------------------------------------------------------------
def _kpieces(K, start, pieces):
    return Path(start, pieces).pieces_in(K)


def _index(value, n, where):
    if not isinstance(value, int) or isinstance(value, bool) or not 0 <= value < n:
        raise MalformedInput(f"expected an index below {n}, got {value!r}", where)
    return value


# ----- exact constructions along a path ----------------------------------------------------------------------
def last_leave(K, pieces, centre, rho_sq):
    """The last point where the path leaves the open disc |x − centre|² < rho_sq: (piece index, point), or None
    when it never is inside.  A path ending inside the disc "leaves" at its end."""
    for k in range(len(pieces) - 1, -1, -1):
        p = pieces[k]
        if K.cmp(sq_dist_point_piece(K, centre, p), rho_sq) >= 0:
            continue  # this piece never enters the open disc
        if K.cmp(squared_distance(K, p.end, centre), rho_sq) < 0:
            return k, p.end
        crossings = piece_circle_crossings(K, p, centre, rho_sq)
        leaves = [pt for _, pt, kind in crossings if kind == "leave"]
        if not leaves:
            raise AssertionError("a piece entering the disc and ending outside has a leave crossing")
        return k, leaves[-1]
    return None


def points_at_distance(K, pieces, centre, d_sq):
    """Every point of the path at distance exactly √d_sq from centre, in path order (piece joints once)."""
    out = []
    for k, p in enumerate(pieces):
        for q in piece_points_at_distance(K, p, centre, d_sq):
            if not out or not points_equal(K, out[-1][1], q):
                out.append((k, q))
    return out


def _compare_order(K, pieces, first, second) -> int:
    """Order of two (piece, point) positions along the path (the point of a joint counts once)."""
    (k1, q1), (k2, q2) = first, second
    if points_equal(K, q1, q2):
        return 0
    if k1 != k2:
        return -1 if k1 < k2 else 1
    p = pieces[k1]
    return K.cmp(piece_parameter(K, p, q1), piece_parameter(K, p, q2))


def tail_after(K, pieces, k, q):
    """γ after the point q of piece k (pieces of zero length dropped)."""
    p = pieces[k]
    return [p.tail_from(q)] + list(pieces[k + 1:])


def normalise(K, pieces):
    """Drop pieces of zero length (point arcs and point segments), which do not change the motion."""
    return [p for p in pieces if not points_equal(K, p.start, p.end)]


def same_path(K, P, Q, close) -> bool:
    P, Q = normalise(K, P), normalise(K, Q)
    if len(P) != len(Q):
        return False
    for p, q in zip(P, Q):
        if type(p) is not type(q) or not close(p.start, q.start) or not close(p.end, q.end):
            return False
        if isinstance(p, Arc) and (p.ccw != q.ccw or not close(p.center, q.center)):
            return False
    return True


# ----- the re-check -----------------------------------------------------------------------------------------
def recheck_trace(instance, trace, kernel="exact") -> DecisionReport:
    """Re-evaluate every decision of ``trace`` (a parsed trace dict) exactly; see the module docstring."""
    K = get_kernel(kernel)
    if not isinstance(trace, dict) or trace.get("format") != TRACE_FORMAT:
        raise MalformedInput(f"not a trace (format must be {TRACE_FORMAT!r})", "trace")
    tk = trace.get("kernel", "unknown")
    last_exit = trace.get("algorithm") == "last-exit"  # step 6 always joins at the exit point
    report = DecisionReport(trace_kernel=str(tk), kernel=K.name)
    float_trace = tk == "float"
    margin = trace.get("float_margin") if float_trace else None
    if isinstance(margin, dict) and margin.get("planned_radius") is not None:
        instance = _at_planned_radius(instance, margin["planned_radius"])
        report.planned_radius = str(margin["planned_radius"])
    r = K.num(instance.radius)
    bound = 4 * r * r
    starts = [(K.num(x), K.num(y)) for x, y in instance.starts]
    goals = [(K.num(x), K.num(y)) for x, y in instance.goals]
    m = len(starts)
    raw_paths = trace.get("paths")
    if not isinstance(raw_paths, list):
        raise MalformedInput("missing list field 'paths'", "trace")
    paths = [_kpieces(K, *read_path(p, f"trace: paths[{k}]")) for k, p in enumerate(raw_paths)]
    iterations = trace.get("iterations")
    if not isinstance(iterations, list):
        raise MalformedInput("missing list field 'iterations'", "trace")

    def close(p, q):
        if points_equal(K, p, q):
            return True
        if not float_trace:
            return False
        scale = max(1.0, *(abs(K.to_float(c)) for c in (*p, *q)))
        tol = FLOAT_POINT_ULPS * 2.0 ** -52 * scale
        return all(abs(K.to_float(a - b)) <= tol for a, b in zip(p, q))

    def pt(raw, where):
        v = exact_pair(raw, where)
        return (K.num(v[0]), K.num(v[1]))

    def disagree(index, decision, message, recorded=None, exact=None):
        d = {"iteration": index, "decision": decision, "trace_kernel": tk, "message": message}
        if recorded is not None:
            d["recorded"] = recorded
        if exact is not None:
            d["exact"] = exact
        report.disagreements.append(d)

    def show(p):
        return [K.to_str(p[0]), K.to_str(p[1])] if p is not None else None

    counts = {"standalone": 0, "blocker": 0, "branch": 0, "junction": 0, "move_path": 0}
    for it_index, it in enumerate(iterations):
        w = f"trace: iterations[{it_index}]"
        if not isinstance(it, dict):
            raise MalformedInput("an iteration is a JSON object", w)
        report.iterations += 1
        remaining = [_index(a, m, f"{w}.remaining_starts") for a in it.get("remaining_starts", [])]
        assignment = it.get("assignment") or []
        assigned = {}
        for e in assignment:
            a = _index(e.get("agent"), m, f"{w}.assignment.agent")
            assigned[a] = (_index(e.get("goal"), len(goals), f"{w}.assignment.goal"),
                           _index(e.get("path"), len(paths), f"{w}.assignment.path"))
        g = _index(it.get("standalone_goal"), len(goals), f"{w}.standalone_goal")
        j = _index(it.get("standalone_agent"), m, f"{w}.standalone_agent")
        tau = goals[g]
        if j not in assigned or assigned[j][0] != g:
            disagree(it_index, "standalone", f"agent {j} is not assigned goal {g} in the assignment")
            continue
        gamma = paths[assigned[j][1]]
        for a, (ga, pk) in assigned.items():  # the assigned paths must join their start and goal
            P = paths[pk]
            if not P or not close(P[0].start, starts[a]) or not close(P[-1].end, goals[ga]):
                disagree(it_index, "assignment", f"path {pk} of agent {a} does not run from s_{a} to goal {ga}")

        # eq. 6: the standalone test of τ against every other assigned path
        counts["standalone"] += 1
        for a, (ga, pk) in sorted(assigned.items()):
            if a == j:
                continue
            for k, p in enumerate(paths[pk]):
                d = sq_dist_point_piece(K, tau, p)
                if K.cmp(d, bound) < 0:
                    disagree(it_index, "standalone", f"goal {g} is not standalone: path of agent {a} (piece {k}) "
                             f"comes within {K.to_float(K.sqrt(d)):.17g} of it (needs {K.to_str(2 * r)})",
                             recorded=g)
                    break

        # eq. 7/8: the last blocker among the other remaining starts
        counts["blocker"] += 1
        exits = []
        for k in remaining:
            if k == j:
                continue
            hit = last_leave(K, gamma, starts[k], bound)
            if hit is not None:
                exits.append((k, hit))
        best = None
        for k, hit in exits:
            if best is None or _compare_order(K, gamma, hit, best[1]) > 0:
                best = (k, hit)
        ties = sorted(k for k, hit in exits if best is not None and k != best[0]
                      and _compare_order(K, gamma, hit, best[1]) == 0)
        blockers = [best[0]] + ties if best else []
        rec_blocker = it.get("blocker")
        if best is None:
            if rec_blocker is not None:
                disagree(it_index, "blocker", f"recorded blocker {rec_blocker}, but γ_{j} leaves no other start's "
                         "2r-disc", recorded=rec_blocker, exact=None)
        elif rec_blocker not in blockers:
            disagree(it_index, "blocker", f"recorded blocker {rec_blocker}, exact last blocker {best[0]}"
                     + (f" (tied: {ties})" if ties else ""), recorded=rec_blocker, exact=best[0])
        blocking_point = best[1][1] if best else None
        if best is not None and it.get("blocking_point") is not None:
            rp = pt(it["blocking_point"], f"{w}.blocking_point")
            if not close(rp, blocking_point):
                disagree(it_index, "blocking_point", "recorded exit point differs from the exact one",
                         recorded=show(rp), exact=show(blocking_point))
        rec_ties = sorted(it.get("blocking_ties") or [])
        if best is not None and rec_blocker in blockers and sorted(set(blockers) - {rec_blocker}) != rec_ties:
            disagree(it_index, "blocking_ties", "recorded ties differ", recorded=rec_ties,
                     exact=sorted(set(blockers) - {rec_blocker}))

        # step 5 / 6(a) / 6(b)
        counts["branch"] += 1
        if best is None:
            branch = "5"
        else:
            branch = "6a" if K.cmp(squared_distance(K, blocking_point, tau), bound) >= 0 else "6b"
        if it.get("branch") != branch:
            disagree(it_index, "branch", f"recorded branch {it.get('branch')}, exact branch {branch}",
                     recorded=it.get("branch"), exact=branch)
            continue  # what follows depends on the branch
        mover = j if branch == "5" else (rec_blocker if rec_blocker in blockers else best[0])
        if branch == "5":
            expected = list(gamma)
        else:
            entry = None
            if branch == "6a":
                junction, jpiece = blocking_point, best[1][0]
            elif last_exit:
                junction, jpiece = blocking_point, best[1][0]
                at_2r = points_at_distance(K, gamma, tau, bound)
                if len(at_2r) != 1:
                    disagree(it_index, "lemma5", f"{len(at_2r)} points of γ_{j} lie at distance 2r from τ "
                             "(Lemma 3 says exactly one)", exact=[show(q) for _, q in at_2r])
                entry = at_2r[-1][1] if at_2r else None
            else:
                at_2r = points_at_distance(K, gamma, tau, bound)
                if len(at_2r) != 1:
                    disagree(it_index, "junction", f"{len(at_2r)} points of γ_{j} lie at distance 2r from τ "
                             "(eq. 9 / Lemma 3 say exactly one)", exact=[show(q) for _, q in at_2r])
                if not at_2r:
                    continue
                jpiece, junction = at_2r[-1]
            counts["junction"] += 1
            if it.get("junction") is None:
                disagree(it_index, "junction", "no junction recorded", exact=show(junction))
                continue
            rj = pt(it["junction"], f"{w}.junction")
            if not close(rj, junction):
                disagree(it_index, "junction", f"recorded junction differs from the exact one (by "
                         f"{max(abs(K.to_float(rj[0] - junction[0])), abs(K.to_float(rj[1] - junction[1]))):.3g})",
                         recorded=show(rj), exact=show(junction))
            jp = it.get("junction_piece")
            if jp is not None and not (isinstance(jp, int) and 0 <= jp < len(gamma)
                                       and point_on_piece(K, junction, gamma[jp])):
                disagree(it_index, "junction_piece", f"the junction is not on piece {jp} of γ_{j}", recorded=jp,
                         exact=jpiece)
            expected = [Segment(starts[mover], junction)] + tail_after(K, gamma, jpiece, junction)
            if entry is not None:
                L5 = it.get("lemma5") or {}
                A, E, P, C = (pt(L5.get(n), f"{w}.lemma5.{n}") if L5.get(n) is not None else None for n in "AEPC")
                if None in (A, E, P, C) or not (close(A, tau) and close(E, entry) and close(P, junction)
                                                 and close(C, starts[mover])):
                    disagree(it_index, "lemma5", "recorded A, E, P, C are not τ, the entry point, γ_j(t), s_i",
                             recorded=[show(q) for q in (A, E, P, C)],
                             exact=[show(tau), show(entry), show(junction), show(starts[mover])])
            if (branch == "6a" or last_exit) and it.get("lemma2"):
                A, B = pt(it["lemma2"].get("A"), f"{w}.lemma2.A"), pt(it["lemma2"].get("B"), f"{w}.lemma2.B")
                if not (close(A, junction) and close(B, starts[mover])):
                    disagree(it_index, "lemma2", "recorded A, B are not γ_j(t), s_i", recorded=[show(A), show(B)],
                             exact=[show(junction), show(starts[mover])])
            if branch == "6b" and it.get("lemma4"):
                L4 = it["lemma4"]
                A, B, C = (pt(L4.get(n), f"{w}.lemma4.{n}") for n in "ABC")
                if not (close(A, tau) and close(B, junction) and close(C, starts[mover])):
                    disagree(it_index, "lemma4", "recorded A, B, C are not τ, γ_j(t'), s_i",
                             recorded=[show(A), show(B), show(C)], exact=[show(tau), show(junction),
                                                                          show(starts[mover])])

        # the move actually executed
        counts["move_path"] += 1
        mv = it.get("move") or {}
        if mv.get("agent") != mover or mv.get("goal") != g:
            disagree(it_index, "move", f"recorded move of agent {mv.get('agent')} to goal {mv.get('goal')}, exact: "
                     f"agent {mover} to goal {g}", recorded=[mv.get("agent"), mv.get("goal")], exact=[mover, g])
        pk = mv.get("path")
        if not (isinstance(pk, int) and 0 <= pk < len(paths)) or not same_path(K, paths[pk], expected, close):
            disagree(it_index, "move_path", f"the recorded move path is not the one step {branch} prescribes")
        if it.get("standing") is not None:
            filled = [goals[_index(q, len(goals), f"{w}.filled_goals")] for q in it.get("filled_goals", [])]
            want = [starts[k] for k in remaining if k != mover] + filled
            got = [pt(q, f"{w}.standing[{n}]") for n, q in enumerate(it["standing"])]
            if len(got) != len(want) or any(not any(close(a, b) for b in want) for a in got):
                disagree(it_index, "standing", "recorded standing centres are not the other remaining starts "
                         "and the filled goals")
    report.checked = counts
    _recheck_optimality(instance, trace, report, disagree)
    return report


#: a float planner's margin is a rounding-sized widening of the radius; more is not a margin
MAX_MARGIN = "1e-6"


def _at_planned_radius(instance, text):
    """The instance at the radius a float planner with a margin planned at (planner.algorithm.float_margin: r' =
    r + 2B): its decisions are re-checked where they were made; the plan itself is certified at r."""
    import dataclasses

    from ..numbers.reading import read_exact_rational

    wider = read_exact_rational(text, "trace: float_margin.planned_radius")
    r = instance.radius
    if not r <= wider <= r * (1 + read_exact_rational(MAX_MARGIN, "")):
        raise MalformedInput(f"planned radius {text} is not within a relative {MAX_MARGIN} above the instance "
                             f"radius", "trace: float_margin.planned_radius")
    return dataclasses.replace(instance, radius=wider)


def _recheck_optimality(instance, trace, report, disagree) -> None:
    """The assignment certificates (duals against rigorous length bounds): a rejected certificate or an
    iteration without a valid one is a disagreement; a tie the bounds cannot separate is reported, not one."""
    from .optimality import check_trace_certificates

    opt = check_trace_certificates(instance, trace)
    if opt.get("absent"):
        return
    for p in opt["problems"]:
        disagree(p["iteration"], "assignment_optimality", p["message"])
    for rep in opt["reports"]:
        if rep["verdict"] == "rejected":
            disagree(rep["iteration"], "assignment_optimality",
                     f"certificate {rep['certificate']} rejected: u + v exceeds the lower bound of "
                     f"{len(rep['violations'])} pair(s), e.g. agent/goal {rep['violations'][0]}")
    report.optimality = {k: opt[k] for k in ("certified", "undecided", "rejected")}
    report.optimality["ties"] = [{"certificate": r["certificate"], "iteration": r["iteration"], "pairs": r["ties"]}
                                 for r in opt["reports"] if r["verdict"] == "undecided"]
    report.optimality["max_gap"] = max((r["gap"][1] for r in opt["reports"] if r["gap"][1] is not None),
                                       default=None)
    report.optimality["attested_bounds_used"] = sum(r["attested_bounds_used"] for r in opt["reports"])
