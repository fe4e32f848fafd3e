"""`amapf-verify certify [--suite PATH] [--json] [--out DIR]` — the CI certification run.

For every instance of the suite (the embedded one by default; a folder of instance JSON files, or one file,
otherwise): plan with the relaxed algorithm under the exact kernel, certify the plan with the independent certifier,
re-check every planner decision exactly, run the per-run lemma checks; then ``prove all`` (Lemmas 1, 2, 4).
Prints a summary table (or, with ``--json``, the report model on stdout).  Exit 0 everything certified; 1 a failure,
a refuted claim or a part not available; 3 a lemma left unknown within its budget (and nothing failed).
"""

from __future__ import annotations

import sys

from ..errors import EXIT_FAILED, EXIT_INTERNAL, EXIT_OK, EXIT_UNKNOWN, write_error_log
from ..jsonio import dumps
from ..junit import Case, write_junit
from ..outputs import input_argument, output_argument
from ..pipeline import folder_suite, run_pipeline
from ..progress import Progress
from . import add_json_argument


def add_arguments(parser) -> None:
    input_argument(parser, "--suite", metavar="PATH", default=None,
                        help="folder of instance JSON files (or one file); default: the embedded instances")
    add_json_argument(parser)
    output_argument(parser, "--out", kind="dir", metavar="DIR", default=None,
                        help="also write the report folder (report.html/md/json and figures) here")
    parser.add_argument("--no-prove", action="store_true", help="skip the universal lemma proofs")
    output_argument(parser, "--junit-xml", metavar="FILE",
                    help="also write JUnit XML (one test case per instance, per claim and per lemma proof)")
    from ..engines import add_engine_arguments

    add_engine_arguments(parser)  # where the per-instance checks run; see docs/sweep.md


def required_extras(args) -> list:
    needs = [] if args.no_prove else [("proofs", "certify (the lemma proofs; or --no-prove)")]
    if getattr(args, "engine", "local") == "dask":
        needs.append(("sweep", "certify --engine dask"))
    return needs + ([("report", "certify --out (the report's figures)")] if args.out else [])


def run(args) -> int:
    from ..engines import engine_from_args, start
    from .. import pipeline

    suite = folder_suite(args.suite) if args.suite else None
    del pipeline.CRASHES[:]
    engine = engine_from_args(args)
    with start(engine), Progress() as progress:
        report, artifacts = run_pipeline(suite, kernels=("exact",), prove=not args.no_prove, sharp=False,
                                         search=False, progress=progress, title="amapf-verify certify",
                                         engine=engine if args.engine != "local" else None)
    if args.out:
        from ..report import write_report

        write_report(report, artifacts, args.out)
    if args.junit_xml:
        write_junit(args.junit_xml, "amapf-verify certify", junit_cases(report), report.get("seconds", 0.0))
    if args.json:
        print(dumps(report), end="")
    else:
        print(summary_table(report))
    crashed = crashed_stages(report)
    if crashed:  # a crash is an internal error (exit 4), never a refuted claim
        log = write_error_log("certify", "\n".join(f"== {label}\n{tb}" for label, tb in pipeline.CRASHES),
                              args.out)
        print(f"amapf-verify certify: internal error: {crashed[0]}"
              + (f" (and {len(crashed) - 1} more)" if len(crashed) > 1 else "")
              + f" (tracebacks in {log}; the claims these runs bear on are reported as \"error\")", file=sys.stderr)
        return EXIT_INTERNAL
    return exit_code(report)


_STAGES = (("validation", "validation"), ("certificate", "certificate"), ("recheck", "decision re-check"),
           ("lemma_checks", "per-run lemma checks"))
_CLAIM_OUTCOME = {"certified": "passed", "holds on every run": "passed", "refuted": "failure",
                  "fails on a run": "failure", "error": "error"}


def junit_cases(report: dict) -> list:
    """The report as JUnit cases: instances (certified or which stage failed), claims, lemma proofs."""
    cases = []
    for rec in report.get("instances", []):
        stages = [(f"plan ({k})", v) for k, v in rec.get("plans", {}).items() if k == "exact"]
        stages += [(label, rec.get(key) or {}) for key, label in _STAGES]
        bad = [(label, st) for label, st in stages if st.get("status") not in ("ok", "certified")]
        crashed = any(st.get("status") == "error" for _, st in bad)
        message = "; ".join(f"{label}: {st.get('status')}" + (f" — {st.get('message') or st.get('error')}"
                                                              if st.get("message") or st.get("error") else "")
                            for label, st in bad)
        outcome = "passed" if rec.get("certified") else "error" if crashed else "failure"
        cases.append(Case("certify.instances", str(rec.get("name")), outcome, message if outcome != "passed" else "",
                          sum(float(st.get("seconds") or 0) for _, st in stages)))
    for c in report.get("claims", []):
        outcome = _CLAIM_OUTCOME.get(c.get("verdict"), "skipped")
        evidence = c.get("evidence") if c.get("evidence") not in (None, "", "—") else c.get("how", "")
        cases.append(Case("certify.claims", str(c.get("claim")), outcome,
                          "" if outcome == "passed" else f"{c.get('verdict')}: {evidence}"))
    replay = report.get("smt2_replay")
    if replay:
        outcome = {"reproduced": "passed", "contradicted": "failure", "error": "error"}.get(replay.get("status"),
                                                                                        "skipped")
        cases.append(Case("certify.smt2", "replay", outcome,
                          "" if outcome == "passed" else f"{replay.get('status')}: {replay.get('message', '')}",
                          sum(float(f.get("seconds") or 0) for f in replay.get("files") or [])))
    for lem in report.get("lemmas", []):
        status = lem.get("status")
        outcome = {"certified": "passed", "refuted": "failure", "error": "error"}.get(status, "skipped")
        cases.append(Case("certify.lemmas", str(lem.get("lemma")), outcome,
                          "" if outcome == "passed" else f"{status}: {lem.get('method') or lem.get('message') or ''}",
                          float(lem.get("seconds") or 0)))
    return cases


def crashed_stages(report: dict) -> list:
    """One phrase per stage that crashed: "the planner crashed on instance X: ..." (not a refuted claim)."""
    out = []
    for rec in report.get("instances", []):
        stages = [(f"plan ({k})", v) for k, v in rec.get("plans", {}).items()]
        stages += [(key, rec.get(key) or {}) for key in ("validation", "certificate", "recheck", "float_recheck",
                                                          "float_certificate", "lemma_checks", "error")]
        for label, st in stages:
            if isinstance(st, dict) and st.get("status") == "error":
                who = ("the planner" if label.startswith("plan") else "the engine's worker" if label == "error"
                       else f"stage {label}")
                out.append(f"{who} crashed on instance {rec.get('name')}: {st.get('message', '')[:200]}"
                           + (f" at {st['where']}" if st.get("where") else ""))
    for lem in report.get("lemmas", []):
        if lem.get("status") == "error":
            out.append(f"the prover crashed on {lem.get('lemma')}: {str(lem.get('message', ''))[:200]}")
    return out


def exit_code(report: dict) -> int:
    if report["certified"]:
        return EXIT_OK
    lemma_status = {r.get("status") for r in report.get("lemmas", [])}
    everything_else_ok = (all(r.get("certified") for r in report.get("instances", [])) and report.get("instances")
                          and lemma_status <= {"certified", "unknown"})
    return EXIT_UNKNOWN if everything_else_ok and "unknown" in lemma_status else EXIT_FAILED


def _table(rows: list) -> str:
    widths = [max(len(str(r[i])) for r in rows) for i in range(len(rows[0]))]
    lines = ["  ".join(str(c).ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def summary_table(report: dict) -> str:
    rows = [["instance", "m", "steps 5/6a/6b", "plan", "certificate", "re-check", "lemma checks", "min agent gap",
             "certified"]]
    for rec in report.get("instances", []):
        plan = rec.get("plans", {}).get("exact", {})
        steps = plan.get("steps") or {}
        gap = rec.get("certificate", {}).get("min_agent_gap")
        rows.append([rec["name"], rec["m"],
                     f"{steps.get('5', 0)}/{steps.get('6a', 0)}/{steps.get('6b', 0)}" if steps else "—",
                     plan.get("status", "—"), rec.get("certificate", {}).get("status", "—"),
                     rec.get("recheck", {}).get("status", "—"), rec.get("lemma_checks", {}).get("status", "—"),
                     f"{gap['float']:.10g}" if gap else "—", "yes" if rec.get("certified") else "NO"])
    out = [_table(rows)] if len(rows) > 1 else ["no instances: " + str(report.get("suite", {}).get("message", ""))]
    if report.get("lemmas"):
        lrows = [["lemma", "status", "method", "seconds"]]
        lrows += [[r.get("lemma"), r.get("status"), r.get("method") or r.get("message") or "—",
                   f"{r.get('seconds', 0):.2f}"] for r in report["lemmas"]]
        out += ["", _table(lrows)]
    replay = report.get("smt2_replay")
    if replay:
        files = replay.get("files") or []
        out += ["", f"SMT-LIB2 replay of {replay.get('folder', 'proofs/smt2')} with the solver executables: "
                    f"{replay.get('status')}" + (f" ({sum(f['status'] == 'reproduced' for f in files)}/{len(files)} "
                                                 "files reproduced)" if files else "")
                + (f" — {replay['message']}" if replay.get("message") else "")]
    crows = [["claim", "verdict"]] + [[c["claim"], c["verdict"]] for c in report.get("claims", [])]
    out += ["", _table(crows), "", ("CERTIFIED" if report["certified"] else "NOT CERTIFIED") +
            f" ({report.get('seconds', 0):.1f} s)"]
    return "\n".join(out)
