"""``amapf-verify prove [lemma1|lemma2|lemma3|lemma4|lemma5|theorem5|last-exit|all] [--set NAME=VALUE ...] [--sharp NAME] [--json]``.

Exit 0 every requested lemma certified (lemma 3 skipped counts as nothing), 1 one refuted, 3 unknown, 2 bad
arguments.  See docs/proofs.md.
"""

from __future__ import annotations

import json
import sys
import time
from concurrent.futures import ThreadPoolExecutor

from amapf_verify.errors import EXIT_FAILED, EXIT_OK, EXIT_UNKNOWN, MalformedInput
from amapf_verify.outputs import input_argument, output_argument

CHOICES = ("lemma1", "lemma2", "lemma3", "lemma4", "lemma5", "theorem5", "last-exit", "all")


def add_arguments(parser) -> None:
    parser.add_argument("lemma", nargs="?", default="all", help="lemma1 | lemma2 | lemma3 | lemma4 | lemma5 | theorem5 | last-exit | all (default)")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="override a parameter with an exact value (2.9, 7/2, 2*sqrt(3)); repeatable")
    parser.add_argument("--sharp", metavar="NAME", help="bisect parameter NAME for its sharp value")
    parser.add_argument("--json", action="store_true", help="print {\"results\": [...]} as JSON")
    parser.add_argument("--timeout", type=float, default=30.0, help="per-solver-call budget in seconds (default 30)")
    parser.add_argument("--engines", default="bnb,z3,cvc5", help="comma list of bnb, z3, cvc5 (default all)")
    parser.add_argument("--no-search", action="store_true", help="no numeric counterexample search (SMT models only)")
    output_argument(parser, "--certificate", kind="dir", metavar="DIR", help="write one certificate JSON per lemma into DIR")
    input_argument(parser, "--check-certificate", metavar="FILE", help="re-check a certificate file and exit")
    parser.add_argument("--whole-timeout", type=float, default=None, metavar="S",
                        help="per-solver budget on a whole-statement formula (default 10 s); given, also the formulas "
                             "known to be too slow for the solvers (Lemma 4) are run")
    output_argument(parser, "--export-smt2", kind="dir", metavar="DIR",
                    help="write every formula of the run as a standalone SMT-LIB2 file into DIR")
    input_argument(parser, "--replay", metavar="DIR",
                   help="run the solver executables on every .smt2 file of DIR, compare the answers, and exit")
    parser.add_argument("--all-solvers", action="store_true",
                        help="--replay: run every solver on every file (default: those named by its replay-with)")
    parser.add_argument("--free-space", action="store_true",
                        help="theorem5: only the obstacle-free statement (geodesics are segments)")
    input_argument(parser, "--trace", metavar="FILE", help="lemma3: check a planner trace (needs --instance)")
    input_argument(parser, "--instance", metavar="FILE", help="lemma3: the trace's instance")


def _parse_sets(items):
    out = {}
    for it in items:
        if "=" not in it:
            raise MalformedInput(f"expected NAME=VALUE, got {it!r}", where="--set")
        k, v = it.split("=", 1)
        if not k.strip() or not v.strip():
            raise MalformedInput(f"expected NAME=VALUE, got {it!r}", where="--set")
        out[k.strip()] = v.strip()
    return out


def _lemma3(args) -> dict:
    """Lemma 3 on traces: given --trace/--instance, else the planner's exact traces of every embedded instance."""
    from proofs import per_run

    if args.trace:
        if not args.instance:
            raise MalformedInput("--trace needs --instance", where="--trace")
        from amapf_verify.model.reading import read_instance

        read_instance(args.instance)  # the instance reader every command uses (refuses what validate refuses)
        rep = per_run.check_files(args.trace, args.instance)
        return per_run.as_result(rep)
    from planner import plan

    from ..model import embedded

    def hook():
        """The exact-kernel traces of the relaxed algorithm on every embedded instance."""
        for name in embedded.names():
            inst = embedded.load(name)
            result = plan(inst, algorithm="relaxed", kernel="exact")
            if result.trace is not None:
                yield inst.to_json(), result.trace

    started = time.perf_counter()
    reps = [per_run.check_trace(trace, inst) for inst, trace in hook()]
    result = per_run.as_result(per_run.merge(reps))
    result["seconds"] = round(time.perf_counter() - started, 3)
    return result


def required_extras(args) -> list:
    # even --engines bnb needs z3: it machine-checks that each case's box is implied by its constraints
    if args.check_certificate or args.replay or args.lemma == "lemma3":
        return []
    return [("proofs", "prove (the SMT solvers; lemma3 and --check-certificate run without them)")]


def run(args) -> int:
    from proofs.certificate import check_certificate, dump, make_certificate
    from proofs.engine import prove, sharpness
    from proofs.lemmas import LEMMAS, UNIVERSAL, resolve_params

    if args.check_certificate:
        from amapf_verify.jsonio import load_strict

        cert = load_strict(args.check_certificate, "certificate")
        try:
            ok, msgs = check_certificate(cert)
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            ok, msgs = False, [f"malformed certificate: {exc}"]
        for m in msgs:
            print(m)
        print("certificate OK" if ok else "certificate REJECTED")
        return EXIT_OK if ok else EXIT_FAILED
    if args.replay:
        return _replay(args)
    if args.lemma not in CHOICES:
        raise MalformedInput(f"unknown lemma {args.lemma!r} (choose from {', '.join(CHOICES)})", where="prove")
    engines = tuple(e.strip() for e in args.engines.split(",") if e.strip())
    bad = [e for e in engines if e not in ("bnb", "z3", "cvc5")]
    if bad or not engines:
        raise MalformedInput(f"unknown engine(s) {bad} (choose from bnb, z3, cvc5)", where="--engines")
    if args.timeout <= 0:
        raise MalformedInput("must be positive", where="--timeout")
    sets = _parse_sets(args.set)
    names = list(UNIVERSAL) if args.lemma == "all" else [args.lemma]
    want3 = args.lemma in ("all", "lemma3")
    want5 = args.lemma in ("all", "theorem5")
    want_le = args.lemma in ("all", "last-exit")
    names = [n for n in names if n not in ("lemma3", "theorem5", "last-exit")]
    sep5 = _theorem5_sep(sets) if want5 else None
    sep_le = _last_exit_sep(sets) if want_le else None
    if sets:
        known = {p.name for n in names for p in LEMMAS[n].params} | ({"sep"} if want5 or want_le else set())
        unknown = sorted(set(sets) - known)
        if unknown:
            raise MalformedInput(f"no requested lemma has parameter(s) {', '.join(unknown)}", where="--set")
    plans = []
    for n in names:
        lem = LEMMAS[n]
        own = {k: v for k, v in sets.items() if k in {p.name for p in lem.params}}
        plans.append((lem, resolve_params(lem, own)))
    if args.sharp:
        targets = [(lem, P) for lem, P in plans if args.sharp in P]
        if not targets and not ((want5 or want_le) and args.sharp == "sep"):
            raise MalformedInput(f"no requested lemma has parameter {args.sharp!r}", where="--sharp")
    if args.whole_timeout is not None and args.whole_timeout <= 0:
        raise MalformedInput("must be positive", where="--whole-timeout")
    from proofs.engine import WHOLE_TIMEOUT

    whole_timeout = args.whole_timeout or WHOLE_TIMEOUT
    results, sharp, runs = [], [], []
    with ThreadPoolExecutor(max_workers=2) as pool:
        for lem, P in plans:
            r = prove(lem, P, engines=engines, timeout=args.timeout, pool=pool, search=not args.no_search,
                      whole_timeout=whole_timeout, whole_forced=args.whole_timeout is not None,
                      race=not args.export_smt2)  # an export records every solver that decides a file
            results.append(r)
            runs.append((lem, P, r, None))
            if args.certificate:
                from amapf_verify.outputs import make_output_dir, write_atomic

                write_atomic(make_output_dir(args.certificate) / f"{lem.name}.json",
                             dump(make_certificate(lem, P, r)) + "\n")
        if want5:
            proved = {(r["lemma"], tuple(sorted(r["params"].items()))): r for r in results if "params" in r}
            results.append(_theorem5(args, sep5, engines, pool, proved, runs, whole_timeout))
        if want_le:
            proved = {(r["lemma"], tuple(sorted(r["params"].items()))): r for r in results if "cases" in r
                      and r["lemma"] in LEMMAS}
            for r in results:  # Theorem 5's chain proves lemma 1 at (σ, 2, 2) too
                for lem, P, res in r.get("_raw_chain", ()):
                    proved.setdefault((res["lemma"], tuple(sorted(res["params"].items()))), res)
            results.append(_last_exit(args, sep_le, engines, pool, proved))
    for r in results:
        r.pop("_raw_chain", None)
    if want3:
        results.append(_lemma3(args))
    if args.sharp:
        if want5 and args.sharp == "sep":
            from proofs.theorem5 import sharp_theorem5

            sharp.append(sharp_theorem5(engines=engines, timeout=min(args.timeout, 10.0)))
        for lem, P in targets:
            s = sharpness(lem, P, args.sharp, timeout=min(args.timeout, 10.0))
            s["lemma"] = lem.name
            _below_all(s, lem.name)
            sharp.append(s)
        if want_le and args.sharp == "sep" and args.lemma == "last-exit":
            from proofs.last_exit import chain

            # the chain's separation is sharp where its sharpest lemma is: bracket each lemma that depends on it
            for _role, lem, P in chain(sep_le):
                name = next((k for k, v in P.items() if v is sep_le and k in ("sep", "clearance")), None)
                if name is None:
                    continue
                s = sharpness(lem, P, name, timeout=min(args.timeout, 10.0))
                s["lemma"] = f"last-exit/{lem.name}"
                sharp.append(s)
    if args.export_smt2:
        from proofs.families import FAMILIES
        from proofs.families import export as export_families
        from proofs.whole import export

        export(args.export_smt2, runs)
        ran = {lem.name for lem, _, _, _ in runs} | ({"theorem5"} if want5 else set())
        export_families(args.export_smt2, [n for n in FAMILIES if n in ran])
    statuses = [r["status"] for r in results]
    code = EXIT_FAILED if "refuted" in statuses else EXIT_UNKNOWN if "unknown" in statuses else EXIT_OK
    if args.json:
        out = {"results": [{k: r.get(k) for k in ("lemma", "status", "method", "seconds", "counterexample",
                                                  "trusted_base")}
                           | ({"whole": _whole_summary(r["whole"])} if r.get("whole") else {})
                           | ({"scopes": r["scopes"]} if "scopes" in r else {})
                           | ({"params": r["params"], "cases": [{"case": c["case"], "proved_by": c["proved_by"]}
                                                               for c in r["cases"]]} if "cases" in r else {})
                           for r in results]}
        if sharp:
            out["sharp"] = sharp
        print(json.dumps(out, sort_keys=True))
    else:
        for r in results:
            par = ", ".join(f"{k}={v}" for k, v in r.get("params", {}).items())
            how = f" by {r['method']}" if r["status"] != "skipped" else f" ({r['method']})"
            status = r["status"]
            if r["lemma"] == "lemma3" and status == "certified":  # per-run checks: the report's word for them
                status = "holds on every run checked (not a universal proof)"
            print(f"{r['lemma']}: {status}{how} in {r['seconds']:.2f}s" + (f" ({par})" if par else ""))
            if r.get("whole"):
                for f in r["whole"]["formulas"]:
                    print(f"  whole statement {f['formula']}: " + ", ".join(
                        f"{s} stopped (decided by the other solver)" if str(a.get("reason", "")).startswith("cancel")
                        else f"{s} {a['answer']} ({a['seconds']:.2f}s)" if "seconds" in a else f"{s} {a['answer']}"
                        for s, a in f["answers"].items()))
            for c in r.get("cases", []):
                print(f"  case {c['case']}: proved by {', '.join(c['proved_by']) or '-'}")
            for tb in r.get("trusted_base") or []:
                print(f"  trusted base [{tb['engine']}]: " + "; ".join(tb["trusts"]))
            if r.get("scopes"):
                print("  scopes: " + ", ".join(f"{k} {v}" for k, v in r["scopes"].items()))
            if r.get("lemma") == "theorem5" and (r.get("counterexample") or {}).get("filled_goals"):
                ce = r["counterexample"]
                print(f"  counterexample state (exact, checked; goals {ce['filled_goals']} filled, their agents gone; "
                      "reachability by the planner not shown): " + json.dumps(ce["instance"]))
            elif r.get("lemma") == "theorem5" and r.get("counterexample"):
                print("  counterexample instance (exact, checked): " + json.dumps(r["counterexample"]["instance"]))
            elif r.get("counterexample"):
                pts = ", ".join(f"{k}=({x}, {y})" for k, (x, y) in r["counterexample"].items())
                print(f"  counterexample (exact): {pts}")
            for v in r.get("violations", [])[:20]:
                print(f"  {v}")
        for s in sharp:
            if s.get("lemma") == "theorem5":
                _print_theorem5_sharp(s)
                continue
            if s["status"] != "bracketed":
                print(f"sharp {s['lemma']}.{s['param']}: no bracket (lo {s['lo']}: {s['lo_status']}, "
                      f"hi {s['hi']}: {s['hi_status']})")
                continue
            print(f"sharp {s['lemma']}.{s['param']}: refuted at {s['refuted_at']}, certified at {s['certified_at']} "
                  f"(interval [{s['interval'][0]:.9f}, {s['interval'][1]:.9f}])")
            if "closed_form" in s:
                print(f"  closed form {s['closed_form']}: {s['closed_form_status']}; paper value {s['paper_value']} "
                      f"{'is' if s['paper_value_sharp'] else 'is not'} sharp")
            if s.get("below_all"):
                print(f"  {s['below_all']['text']} [{s['sharp_status']}]")
                jb = s.get("just_below")
                if jb:
                    line = f"  just below, {s['param']}={jb['value']}: {jb['status']}"
                    if jb.get("counterexample"):
                        line += " with " + ", ".join(f"{k}=({x}, {y})" for k, (x, y) in jb["counterexample"].items())
                    print(line)
    sys.stdout.flush()
    return code


def _theorem5_sep(sets):
    """Theorem 5's separation: ``--set sep=VALUE`` or the paper's 2√3 (exact, positive)."""
    from proofs.lemmas import parse_set_value

    from ..model.constants import RELAXED_SEPARATION

    return parse_set_value("sep", sets.get("sep", RELAXED_SEPARATION))


def _theorem5(args, sep, engines, pool, known=None, runs=None, whole_timeout=None) -> dict:
    """Theorem 5 by its lemma chain (proofs/theorem5.py); certificates of every lemma of the chain with
    ``--certificate``; the chain's lemma runs appended to ``runs`` (for ``--export-smt2``)."""
    from proofs.certificate import dump, make_certificate
    from proofs.theorem5 import prove_theorem5
    from proofs.whole import claim_text

    scopes = ("free_space",) if args.free_space else ("free_space", "obstacles")
    r = prove_theorem5(sep, engines=engines, timeout=args.timeout, pool=pool, search=not args.no_search,
                       scopes=scopes, known=known, whole_timeout=whole_timeout, race=not args.export_smt2)
    raw = r.pop("_raw")
    r["_raw_chain"] = raw
    if runs is not None:
        part = claim_text("theorem5", {"sep": sep}) if r["status"] == "certified" else None
        runs.extend((lem, P, res, part) for lem, P, res in raw if res.get("cases"))
    if args.certificate:
        from amapf_verify.outputs import make_output_dir, write_atomic

        folder = make_output_dir(args.certificate)
        for k, (lem, P, res) in enumerate(raw):
            write_atomic(folder / f"theorem5.{k}.{lem.name}.json", dump(make_certificate(lem, P, res)) + "\n")
    return r


def _last_exit_sep(sets):
    """The last-exit algorithm's separation: ``--set sep=VALUE`` or its requirement 2√2 (exact, positive)."""
    from proofs.lemmas import parse_set_value

    return parse_set_value("sep", sets.get("sep", "2*sqrt(2)"))


def _last_exit(args, sep, engines, pool, known=None) -> dict:
    """The last-exit algorithm's lemma chain (proofs/last_exit.py); certificates with ``--certificate``."""
    from proofs.certificate import dump, make_certificate
    from proofs.last_exit import prove_last_exit

    r = prove_last_exit(sep, engines=engines, timeout=args.timeout, pool=pool, search=not args.no_search, known=known)
    raw = r.pop("_raw")
    if args.certificate:
        from amapf_verify.outputs import make_output_dir, write_atomic

        folder = make_output_dir(args.certificate)
        for k, (lem, P, res) in enumerate(raw):
            write_atomic(folder / f"last-exit.{k}.{lem.name}.json", dump(make_certificate(lem, P, res)) + "\n")
    return r


def _below_all(s: dict, name: str) -> None:
    """Sharpness for every value below (proofs/families.py) beside the bracket, when the lemma has a family for
    the parameter bisected: ``s["below_all"]`` and ``s["sharp_status"]`` ("proven for all below" / "bracketed")."""
    from proofs.families import FAMILIES, prove_family

    if name in FAMILIES and FAMILIES[name]().param == s.get("param"):
        fam = prove_family(name)
        s["below_all"] = fam
        at = s.get("closed_form") if s.get("closed_form_status") == "certified" else None
        s["sharp_status"] = ("proven for all below" if fam["status"] == "proven" and at == fam["constant"]
                             else "bracketed" if s.get("status") == "bracketed" else "not settled")


def _whole_summary(whole: dict) -> dict:
    """The whole-statement answers for --json: per formula and solver, the answer and the seconds."""
    return {"status": whole["status"], "timeout": whole["timeout"],
            "formulas": [{"formula": f["formula"], "answers": f["answers"]} for f in whole["formulas"]]}


def _replay(args) -> int:
    """``prove --replay DIR``: every .smt2 file through the solver executables (proofs/replay.py)."""
    from pathlib import Path

    from proofs.replay import SolverMissing, replay

    folder = Path(args.replay)
    if not folder.is_dir():
        raise MalformedInput("not a folder", where=str(folder))
    if not list(folder.glob("*.smt2")):
        raise MalformedInput("no .smt2 files in the folder", where=str(folder))
    engines = tuple(e.strip() for e in args.engines.split(",") if e.strip() in ("z3", "cvc5"))
    try:
        rep = replay(folder, solvers=engines or ("z3", "cvc5"), timeout=args.timeout, all_solvers=args.all_solvers)
    except SolverMissing as exc:
        raise MalformedInput(str(exc), where="--replay") from None
    if args.json:
        print(json.dumps(rep, sort_keys=True))
    else:
        for s, how in rep["solvers"].items():
            print(f"{s}: {how}")
        for f in rep["files"]:
            ans = ", ".join(f"{s} {a['answer']} ({a['seconds']:.2f}s)" for s, a in f["answers"].items()) or "not run"
            print(f"{f['file']}: expected {f['expected']}; {ans}: {f['status']}")
        for c, v in rep["claims"].items():
            print(f"claim {c}: {v['status']}" + (f" by {'; '.join(v['by'])}" if v["by"] else ""))
        print(f"replay: {rep['status']}")
    return {"reproduced": EXIT_OK, "contradicted": EXIT_FAILED}.get(rep["status"], EXIT_UNKNOWN)


def _print_theorem5_sharp(s) -> None:
    f, o = s["sharp"]["free_space"], s["sharp"]["obstacles"]
    print(f"sharp theorem5.sep (free space): {f['value']} = {f['value_float']:.9f}; certified at {f['certified_at']}, "
          f"refuted at {f['refuted_at']} by an exact counterexample instance")
    kb = f["key_lemma_bracket"]
    if kb.get("interval"):
        print(f"  key-lemma bisection: ({kb['interval'][0]:.9f}, {kb['interval'][1]:.9f}], closed form "
              f"{kb.get('closed_form')} ({kb.get('closed_form_status')})")
    print(f"sharp theorem5.sep (obstacles, clearance sqrt(5)): in [{o['lower']}, {o['upper']}] "
          f"(upper: {o['upper_status']}; just below it: {', '.join(o['below_upper']['failing_lemmas']) or '-'} fail)")
    if o.get("lower_kind") == "state":
        print(f"  lower: {o['lower_evidence']}")
    if o.get("polygons_only"):
        p = o["polygons_only"]
        print(f"  polygons only (no filled goal): in [{p['lower']}, {p['upper']}]")
    if o.get("key_inequality_one_disc"):
        k = o["key_inequality_one_disc"]
        print(f"  key inequality with one filled goal: fails below {k['supremum']} = {k['float']:.6f}")
    for key in ("below_all", "key_below_all"):
        if f.get(key):
            print(f"  {'theorem' if key == 'below_all' else 't5_key'}: {f[key]['text']}")
    print(f"  paper value 2*sqrt(3) is not sharp ({s['seconds']:.1f}s)")
