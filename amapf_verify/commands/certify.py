"""`amapf-verify certify [--suite PATH] [--json] [--out DIR]` — the CI certification run.

For every instance of the suite (the embedded one by default; a folder of instance JSON files, or one file,
otherwise): plan with the relaxed algorithm under the exact kernel, certify the plan with the independent certifier,
re-check every planner decision exactly, run the per-run lemma checks; then ``prove all`` (Lemmas 1, 2, 4).
Prints a summary table (or, with ``--json``, the report model on stdout).  Exit 0 everything certified; 1 a failure,
a refuted claim or a part not available; 3 a lemma left unknown within its budget (and nothing failed).
"""

from __future__ import annotations

from ..errors import EXIT_FAILED, EXIT_OK, EXIT_UNKNOWN
from ..jsonio import dumps
from ..report import Progress, folder_suite, run_pipeline, write_report
from . import add_json_argument


def add_arguments(parser) -> None:
    parser.add_argument("--suite", metavar="PATH", default=None,
                        help="folder of instance JSON files (or one file); default: the embedded instances")
    add_json_argument(parser)
    parser.add_argument("--out", metavar="DIR", default=None,
                        help="also write the report folder (report.html/md/json and figures) here")
    parser.add_argument("--no-prove", action="store_true", help="skip the universal lemma proofs")
    from ..engines import add_engine_arguments

    add_engine_arguments(parser)  # where the per-instance checks run; see docs/sweep.md


def run(args) -> int:
    from ..engines import engine_from_args, start

    suite = folder_suite(args.suite) if args.suite else None
    engine = engine_from_args(args)
    with start(engine):
        report, artifacts = run_pipeline(suite, kernels=("exact",), prove=not args.no_prove, sharp=False,
                                         search=False, progress=Progress(), title="amapf-verify certify",
                                         engine=engine if args.engine != "local" else None)
    if args.out:
        write_report(report, artifacts, args.out)
    if args.json:
        print(dumps(report), end="")
    else:
        print(summary_table(report))
    return exit_code(report)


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
    crows = [["claim", "verdict"]] + [[c["claim"], c["verdict"]] for c in report.get("claims", [])]
    out += ["", _table(crows), "", ("CERTIFIED" if report["certified"] else "NOT CERTIFIED") +
            f" ({report.get('seconds', 0):.1f} s)"]
    return "\n".join(out)
