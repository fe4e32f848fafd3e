"""``amapf-verify check INSTANCE PLAN [--trace TRACE] [--kernel K] [--json] [-o CERT] [--junit-xml FILE]``, or
``check --batch DIR_OR_LIST [--junit-xml FILE]``: certify plans exactly.

Exit 0 when certified (and, with ``--trace``, every recorded decision is confirmed), 1 when not, 2 when the
instance, plan or trace is malformed (with ``--batch``: after every pair ran), 4 on an internal error.
See docs/certify.md.
"""

from __future__ import annotations

import builtins
import functools
import sys
import time
from pathlib import Path

from ..errors import EXIT_FAILED, EXIT_OK, EXIT_UNKNOWN, MalformedInput
from ..jsonio import dumps, load_exact, write_json
from ..junit import Case, write_junit
from ..model import load_plan
from ..model.snap import DEFAULT_TOLERANCE, TOLERANCE_LIMIT, end_offsets, parse_tolerance
from ..model.snap import summary as snap_summary
from ..outputs import STDOUT, input_argument, output_argument
from ..progress import counter
from . import add_json_argument, add_kernel_argument, read_instance, read_instance_and_plan


def add_arguments(parser) -> None:
    input_argument(parser, "instance", nargs="?", help="instance JSON file")
    input_argument(parser, "plan", nargs="?", help="plan JSON file")
    input_argument(parser, "--trace", help="planner trace JSON: re-check every recorded decision exactly")
    add_kernel_argument(parser)
    add_json_argument(parser)
    output_argument(parser, "-o", "--output", metavar="CERT", stdout=True,
                    help="write the certificate JSON to this file ('-': standard output)")
    input_argument(parser, "--batch", metavar="DIR_OR_LIST",
                   help="certify many (instance, plan) pairs: a folder (each NAME.plan.json with NAME.json beside "
                        "it, and each sub-folder holding instance.json and plan.json) or a text file of lines "
                        "'INSTANCE PLAN' (paths relative to the file; # comments)")
    output_argument(parser, "--junit-xml", metavar="FILE",
                    help="write JUnit XML: one test case per pair (with --batch) or for the one pair")
    output_argument(parser, "--figure", metavar="OUT.png",
                    help="draw the instance, the plan and a marked closest approach for each violation (PNG)")
    parser.add_argument("--snap", nargs="?", const=DEFAULT_TOLERANCE, default=None, metavar="TOL",
                        help="plans from other planners: snap path ends within TOL·r of the exact starts/goals onto "
                             "them, arc ends within TOL·r onto their circles, and a radius within TOL·r onto the "
                             f"instance's (exactly); report the largest move; certify the result (TOL in units of "
                             f"r, default {DEFAULT_TOLERANCE}; write --snap=TOL)")
    parser.add_argument("--tolerance", metavar="TOL", default=None, type=_tolerance_argument("--tolerance"),
                        help="when not certified exactly, also decide the labelled verdict 'certified within TOL·r': "
                             "agents ≥ (2 − TOL)·r apart, ≥ (1 − TOL)·r from obstacles, at most TOL·r ahead of the "
                             "speed bound (0 < TOL < 1; exit 0, never plain CERTIFIED)")



def _tolerance_argument(flag: str, zero_ok: bool = False):
    """argparse type: an exact number TOL in units of r, 0 ≤ TOL < 1 (0 < TOL for --tolerance; --snap has the
    model.snap reader)."""
    import argparse

    from ..numbers.reading import read_exact_number

    def parse(text):
        try:
            value = read_exact_number(str(text), flag)
        except MalformedInput as exc:
            raise argparse.ArgumentTypeError(f"{flag} takes a number (units of r): {exc.message}") from None
        if value < 0 or value >= 1 or (value == 0 and not zero_ok):
            raise argparse.ArgumentTypeError(f"{flag} takes a number {'0' if zero_ok else ''} ≤ TOL < 1 "
                                             f"(units of r), got {text}".replace("  ", " "))
        return value

    return parse


#: violations a float planner's rounding produces (ends off the exact points, arcs off their circles)
ROUNDING_CHECKS = ("continuity", "arc_off_circle", "wrong_goal", "move_path", "goals")


def _snap_tolerance(args):
    """The exact --snap tolerance, or None without --snap.  ``check --snap INSTANCE PLAN`` would give INSTANCE
    to --snap as its value (an optional value takes the next word): that is said, not guessed."""
    if args.snap is None:
        return None
    try:
        return parse_tolerance(args.snap)
    except MalformedInput:
        if not args.batch and not args.plan:
            raise MalformedInput(f"--snap took {args.snap!r} as its tolerance; write --snap=TOL, or put --snap "
                                 "after INSTANCE PLAN", "--snap") from None
        raise


def _durations_summary(changed: list) -> str:
    m, k, size = max(changed, key=lambda c: c[2])
    return (f"--snap made {len(changed)} duration(s) exactly length / max_speed, the largest change {size:.3g} "
            f"(move {m} piece {k})")


def snapped_plan(plan, instance, snap):
    """(plan, note): ``plan`` snapped with tolerance ``snap`` (units of r) — ends, arc ends and the radius
    (``model.snap_to_exact``), then a timed plan's straight sections' durations (``model.snap_durations``)."""
    from ..model import snap_durations, snap_to_exact

    moved = []
    snapped = snap_to_exact(plan, instance, tolerance=snap, moved=moved)
    note = snap_summary(moved, instance.radius, snap, end_offsets(snapped, instance))
    if snapped.kind == "timed":
        snapped, changed = snap_durations(snapped, snap * instance.radius)
        if changed:
            note += "; " + _durations_summary(changed)
    return snapped, note


def _certify_pair(instance_path: str, plan_path: str, trace_path, kernel: str, progress: bool = True,
                  snap=None, tolerance=None):
    """(certificate, ok) for one pair; malformed input raises MalformedInput naming the file.  With ``snap`` (a
    tolerance in units of r) the plan is snapped exactly first and ``cert.snap`` says what moved; without,
    ``cert.snap_hint`` says how much snapping would move when only rounding-sized end/arc violations are found.
    With ``tolerance``, a plan not certified exactly is certified again with the bounds lowered by tolerance·r:
    ``cert.within_tolerance`` is then True or False (the labelled verdict), and ``ok`` True when it holds."""
    from ..certify import certify, recheck_trace
    from ..certify.cost import cost_bound

    instance, plan = read_instance_and_plan(instance_path, plan_path)
    snap_note = None
    if snap is not None:
        plan, snap_note = snapped_plan(plan, instance, snap)
    trace = load_exact(trace_path, "trace file") if trace_path else None
    try:
        with counter(len(plan.moves), "certify", unit="move", min_total=200, enabled=progress) as tick:
            cert = certify(instance, plan, kernel=kernel, progress=lambda done, total: tick())
        cert.within_tolerance = None
        cert.cost = cost_bound(instance, plan)
        if tolerance is not None and not cert.certified:
            loose = certify(instance, plan, kernel=kernel, tolerance=tolerance)
            cert.tolerance, cert.within_tolerance = tolerance, loose.certified
        if trace is not None:
            cert.recheck = recheck_trace(instance, trace, kernel=kernel)
    except MalformedInput as exc:  # name the file, not just the document
        where = exc.where or ""
        for doc, path in (("plan", plan_path), ("trace", trace_path)):
            if path and where.startswith(doc):
                where = path + where[len(doc):]
        raise MalformedInput(exc.message, where) from None
    cert.snap = snap_note
    cert.snap_hint = None
    if snap is None and not cert.certified and any(v.check in ROUNDING_CHECKS for v in cert.violations):
        cert.snap_hint = _snap_hint(plan, instance, cert)
    return cert, (cert.certified or bool(cert.within_tolerance)) and (cert.recheck is None or cert.recheck.agrees)


def _snap_hint(plan, instance, cert) -> "str | None":
    """How far the path ends and arc ends are off, in units of r, and which --snap would move them."""
    from ..model import snap_to_exact
    from ..numbers import get_kernel

    E = get_kernel("exact")
    r = float(instance.radius)
    sizes = [E.to_float(d) for _m, _w, d in end_offsets(plan, instance)]
    moved = []
    snap_to_exact(plan, instance, tolerance=TOLERANCE_LIMIT - E.num("1e-9"), moved=moved)
    sizes += [t.distance_float for t in moved if t.what == "arc end"]
    size = max(sizes, default=0.0) / r
    if not 0 < size < TOLERANCE_LIMIT:  # a move of r or more is not rounding: no hint
        return None
    n = sum(1 for v in cert.violations if v.check in ROUNDING_CHECKS)
    if size <= float(parse_tolerance(None)):
        how = "rerun with --snap"
    else:
        how = f"rerun with --snap={_round_up(size)} (the default {DEFAULT_TOLERANCE} r does not reach them)"
    return (f"{n} violation(s) are path or arc ends off their exact points by up to {size:.3g} r; if that is "
            f"another planner's rounding, {how}")


def _round_up(x: float) -> str:
    """A tolerance text just above x: 1.2e-05 → 2e-05."""
    import math

    exp = math.floor(math.log10(x))
    lead = math.ceil(x / 10 ** exp * (1 + 1e-12))
    return f"{lead}e{exp}" if lead < 10 else f"1e{exp + 1}"


def required_extras(args) -> list:
    return [("report", "check --figure")] if args.figure else []


def run(args) -> int:
    tolerance = _snap_tolerance(args)
    if args.output == STDOUT and args.json:
        raise MalformedInput("-o - and --json both write to standard output; choose one", "-o")
    if args.batch:
        if args.instance or args.plan or args.trace or args.output or args.figure:
            raise MalformedInput("--batch takes the pairs from DIR_OR_LIST: give no INSTANCE, PLAN, --trace, -o or "
                                 "--figure",
                                 "--batch")
        return _run_batch(args)
    if not (args.instance and args.plan):
        raise MalformedInput("give INSTANCE and PLAN (or --batch DIR_OR_LIST)", "arguments")
    t0 = time.perf_counter()
    cert, ok = _certify_pair(args.instance, args.plan, args.trace, args.kernel, snap=tolerance,
                             tolerance=args.tolerance)
    out = certificate_json(cert)
    if args.figure:
        _figure(args, cert)
    if args.output:
        write_json(args.output, out)
    if args.junit_xml:
        write_junit(args.junit_xml, "amapf-verify check", [_case(args.plan, cert, ok, time.perf_counter() - t0)],
                    time.perf_counter() - t0)
    if args.json:
        sys.stdout.write(dumps(out))
    else:  # with -o - the certificate is standard output: the summary goes to stderr
        _summary(cert, out, sys.stderr if args.output == STDOUT else sys.stdout)
    return _exit_code(cert, ok)


def certificate_json(cert) -> dict:
    """The certificate JSON, with what --snap did and, under --tolerance, the labelled verdict."""
    out = cert.to_json()
    if cert.snap or cert.snap_hint:
        out["snap"] = cert.snap or cert.snap_hint
    if cert.cost is not None:
        out["cost_bound"] = cert.cost
    if cert.within_tolerance is not None:
        out["tolerance"] = str(cert.tolerance)
        out["verdict"] = "certified_within_tolerance" if cert.within_tolerance else out.get("verdict", "not_certified")
    return out


def _verdict_word(cert) -> str:
    if cert.certified:
        return "CERTIFIED"
    if cert.within_tolerance:
        return f"CERTIFIED WITHIN {float(cert.tolerance):.3g}·r (not exactly)"
    return "UNDECIDED" if cert.undecided else "NOT CERTIFIED"


def _exit_code(cert, ok: bool) -> int:
    """0 certified; 3 when nothing was found violated but something stayed undecided; 1 otherwise."""
    if ok:
        return EXIT_OK
    if cert.undecided and (cert.recheck is None or cert.recheck.agrees):
        return EXIT_UNKNOWN
    return EXIT_FAILED


def _figure(args, cert) -> None:
    from ..outputs import write_atomic
    from ..report.figures import png_bytes, violations_figure

    instance = read_instance(args.instance)
    plan = load_plan(args.plan)
    if args.snap is not None:
        plan, _ = snapped_plan(plan, instance, _snap_tolerance(args))
    word = "certified" if cert.certified else f"{len(cert.violations)} violation(s)"
    write_atomic(args.figure, png_bytes(violations_figure(instance, plan, cert.violations,
                                                          f"{Path(args.plan).name}: {word}")))


def _case(name: str, cert, ok: bool, seconds: float):
    if ok and not cert.certified:  # --tolerance: passed, and labelled as what it is
        return Case("check", name, "passed", f"{_verdict_word(cert)}: {len(cert.violations)} exact violation(s)",
                    seconds)
    if ok:
        return Case("check", name, "passed", seconds=seconds)
    lines = [f"[{v.check}] {v.message}" for v in cert.violations[:20]]
    if cert.recheck is not None and not cert.recheck.agrees:
        lines += [f"iteration {d['iteration']} [{d['decision']}]: {d['message']}" for d in cert.recheck.disagreements[:20]]
    head = f"not certified: {len(cert.violations)} violation(s)" + (f"; {lines[0]}" if lines else "")
    if getattr(cert, "snap_hint", None):
        head += f" ({cert.snap_hint})"
    return Case("check", name, "failure", head, seconds, "\n".join(lines))


def batch_pairs(spec: str) -> list:
    """The (name, instance, plan) pairs of a --batch folder or list file, in a deterministic order."""
    p = Path(spec)
    pairs = []
    if p.is_dir():
        for plan in sorted(p.rglob("*.plan.json")):
            inst = plan.with_name(plan.name[: -len(".plan.json")] + ".json")
            if not inst.is_file():
                raise MalformedInput(f"no instance {inst.name} beside {plan.name}", str(plan.parent))
            pairs.append((str(plan.relative_to(p)), str(inst), str(plan)))
        for inst in sorted(p.rglob("instance.json")):
            plan = inst.with_name("plan.json")
            if plan.is_file():
                pairs.append((str(plan.relative_to(p)), str(inst), str(plan)))
        if not pairs:
            raise MalformedInput("no NAME.plan.json (with NAME.json) and no instance.json + plan.json found", spec)
        return pairs
    if not p.is_file():
        raise MalformedInput("--batch folder or list file not found", spec)
    try:
        lines = p.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise MalformedInput(f"cannot read the list: {exc}", spec) from None
    for n, line in enumerate(lines, 1):
        text = line.split("#", 1)[0].strip()
        if not text:
            continue
        parts = text.split()
        if len(parts) != 2:
            raise MalformedInput(f"expected 'INSTANCE PLAN', got {text[:80]!r}", f"{spec}:{n}")
        inst, plan = (str((p.parent / q) if not Path(q).is_absolute() else Path(q)) for q in parts)
        pairs.append((parts[1], inst, plan))
    if not pairs:
        raise MalformedInput("the list names no pairs", spec)
    return pairs


def _run_batch(args) -> int:
    """Certify every pair; one line per pair; malformed pairs and crashes are recorded and the rest still run.
    Exit: 4 if a pair crashed, else 2 if one was malformed, else 1 if one is not certified, else 3 if one is
    undecided, else 0."""
    import traceback

    from ..errors import EXIT_INTERNAL, EXIT_MALFORMED, write_error_log

    pairs = batch_pairs(args.batch)
    tolerance = _snap_tolerance(args)
    t_all = time.perf_counter()
    cases, results, crashes = [], [], []
    with counter(len(pairs), "check --batch", unit="pair") as tick:
        for name, inst, plan in pairs:
            t0 = time.perf_counter()
            try:
                cert, ok = _certify_pair(inst, plan, None, args.kernel, progress=False, snap=tolerance,
                                         tolerance=args.tolerance)
                case = _case(name, cert, ok, time.perf_counter() - t0)
                code = _exit_code(cert, ok)
                status = _verdict_word(cert) if code == EXIT_OK else {EXIT_UNKNOWN: "UNDECIDED"}.get(code,
                                                                                                "NOT CERTIFIED")
                detail = case.message
                results.append({"name": name, "instance": inst, "plan": plan, "certified": ok,
                                "violations": len(cert.violations), **({"undecided": True} if code == EXIT_UNKNOWN
                                                                       else {})})
            except MalformedInput as exc:
                case = Case("check", name, "error", f"malformed input: {exc}", time.perf_counter() - t0)
                status, detail = "MALFORMED", str(exc)
                results.append({"name": name, "instance": inst, "plan": plan, "certified": False,
                                "malformed": str(exc)})
            except Exception as exc:  # noqa: BLE001 — one pair's crash must not hide the others' verdicts
                tb = "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
                crashes.append(f"== {name}\n{tb}")
                case = Case("check", name, "error", f"internal error: {type(exc).__name__}: {exc}",
                            time.perf_counter() - t0, tb)
                status, detail = "INTERNAL ERROR", f"{type(exc).__name__}: {exc}"
                results.append({"name": name, "instance": inst, "plan": plan, "certified": False,
                                "internal_error": f"{type(exc).__name__}: {exc}"})
            cases.append(case)
            if not args.json:
                print(f"{status}  {name}" + (f"  — {detail}" if detail else ""))
            tick()
    seconds = time.perf_counter() - t_all
    if args.junit_xml:
        write_junit(args.junit_xml, "amapf-verify check --batch", cases, seconds)
    counts = {o: sum(1 for c in cases if c.outcome == o) for o in ("passed", "failure", "error")}
    if args.json:
        sys.stdout.write(dumps({"pairs": results, "certified": counts["passed"], "total": len(cases)}))
    else:
        print(f"{counts['passed']}/{len(cases)} certified, {counts['failure']} not certified, "
              f"{counts['error']} malformed or crashed ({seconds:.1f} s)")
    if crashes:
        log = write_error_log("check", "\n".join(crashes))
        print(f"amapf-verify check: internal error on {len(crashes)} pair(s) (tracebacks in {log})", file=sys.stderr)
        return EXIT_INTERNAL
    if any(r.get("malformed") for r in results):
        return EXIT_MALFORMED
    if counts["passed"] == len(cases):
        return EXIT_OK
    undecided = sum(1 for r in results if r.get("undecided"))
    return EXIT_UNKNOWN if undecided == len(cases) - counts["passed"] else EXIT_FAILED


def _location(v) -> str:
    """' — move 0, piece 1 at t = 0.5, at (2.5, 3)': where to look (exact text in --json / -o)."""
    parts = []
    if v.move is not None:
        parts.append(f"move {v.move}")
    if v.piece is not None:
        parts.append(f"piece {v.piece}" + (f" at t = {v.parameter:.6g}" if v.parameter is not None else "")
                     + (f" (also piece{'s' if len(v.also_pieces) > 1 else ''} "
                        f"{', '.join(map(str, v.also_pieces))})" if v.also_pieces else ""))
    if v.time is not None:
        parts.append(f"time in [{v.time[0]:.6g}, {v.time[1]:.6g}]")
    text = ", ".join(parts)
    if v.point is not None:
        x, y = v.point["float"]
        text += f", at ({x:.9g}, {y:.9g})"
    return f" — {text}" if text else ""


def _short(text: str) -> str:
    return text if len(text) <= 80 else text[:60] + f"… ({len(text)} characters; see --json)"


def _summary(cert, out, stream=None) -> None:
    print = functools.partial(builtins.print, file=stream or sys.stdout)  # noqa: A001 — every line to one stream

    word = _verdict_word(cert)
    print(f"{word} ({out['kind']} plan, {out['counts']['moves']} moves, kernel {out['kernel']})")
    if getattr(cert, "snap", None):
        print(f"  {cert.snap}")
    # one vocabulary with certify and the report: the distance, and the gap = distance − required (< 0: violated)
    for label, key in (("closest agents", "min_agent_gap"), ("closest obstacle", "min_clearance")):
        m = out[key]
        if m is None:
            continue
        if m.get("exact", True):
            print(f"  {label}: distance {_short(m['distance'])} ≈ {m['distance_float']:.17g} (needs ≥ {m['required']}),"
                  f" gap {m['gap_float']:.6g}")
        else:
            lo, hi = m["distance_bounds_float"]
            glo, ghi = m["gap_bounds_float"]
            print(f"  {label}: distance in [{lo:.17g}, {hi:.17g}] (needs ≥ {m['required']}), gap in "
                  f"[{glo:.6g}, {ghi:.6g}] (rigorous float enclosure)")
    if getattr(cert, "cost", None):
        c = cert.cost
        rel = "" if c["relative_gap_float"] is None else f" ({100 * c['relative_gap_float']:.3g} %)"
        print(f"  cost (sum of arrival times from t = {_short(c['counted_from'])}): {c['cost_float']:.17g} ≥ certified "
              f"lower bound {c['lower_bound_float']:.17g} ({c['bound']}); gap ≤ {c['gap_float']:.6g}{rel}")
    for v in cert.violations[:20]:
        print(f"  violation [{v.check}]: {v.message}{_location(v)}")
    if len(cert.violations) > 20:
        print(f"  … {len(cert.violations) - 20} more (see --json)")
    if getattr(cert, "snap_hint", None):
        print(f"  hint: {cert.snap_hint}")
    if cert.recheck is not None:
        r = cert.recheck
        print(f"trace re-check ({r.trace_kernel} trace, {r.iterations} iterations): "
              + ("every decision confirmed" if r.agrees else f"{len(r.disagreements)} disagreement(s)")
              + (f" at the radius the float planner planned at, {_short(r.planned_radius)} (its margin)"
                 if getattr(r, "planned_radius", None) else ""))
        for d in r.disagreements[:20]:
            print(f"  iteration {d['iteration']} [{d['decision']}]: {d['message']}")
        if r.optimality is not None:
            o = r.optimality
            print(f"assignment optimality: {o['certified']} certificate(s) proved optimal, {o['undecided']} "
                  f"undecided (ties), {o['rejected']} rejected; largest gap {o['max_gap']}")
