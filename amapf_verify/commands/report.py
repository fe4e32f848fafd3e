"""`amapf-verify report RESULTS... [--out DIR]` — render a report from stored results.

RESULTS are files or folders: demo / certify report folders (their ``report.json`` and artifacts), plan
certificates (``check -o``), decision re-checks, proof results and certificates (``prove``), search summaries and
counterexample folders (``search --out``: instance + plan/trace).  Writes ``report.html`` (self-contained),
``report.md``, ``report.json`` and the figures into DIR.  Exit 0 when everything given is certified and no
counterexample is among the results, 1 otherwise, 2 when a result is malformed.
"""

from __future__ import annotations

from ..errors import EXIT_FAILED, EXIT_OK
from ..outputs import input_argument, output_argument
from ..report.results import load_results

DEFAULT_OUT = "reports/report"


def add_arguments(parser) -> None:
    input_argument(parser, "results", nargs="+", metavar="RESULTS",
                        help="result files or folders (reports, certificates, proofs, search counterexamples)")
    output_argument(parser, "--out", kind="dir", default=DEFAULT_OUT, metavar="DIR",
                        help=f"folder for report.html, report.md, report.json and the figures (default: {DEFAULT_OUT})")
    parser.add_argument("--title", default="amapf-verify report", help="title of the report")


def required_extras(args) -> list:
    return [("report", "report (its figures)")]


def run(args) -> int:
    from ..report.render import write_report

    report, artifacts, figures = load_results(args.results, title=args.title)
    paths = write_report(report, artifacts, args.out, extra_counterexamples=figures)
    verdict = "CERTIFIED" if report["certified"] else "NOT CERTIFIED"
    print(f"{verdict}: {len(report.get('results', []))} results, {len(report.get('instances', []))} instances, "
          f"{len(report.get('lemmas', []))} lemma proofs")
    print(f"report: {paths['html']}  (also {paths['md'].name}, {paths['json'].name} and "
          f"{len(paths['figures'])} figures)")
    return EXIT_OK if report["certified"] else EXIT_FAILED
