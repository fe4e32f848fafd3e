"""`amapf-verify demo [--out DIR]` — the main job on the embedded instances, written as a certified report.

validate → plan (relaxed; float and exact kernels) → exact certification and decision re-check → per-run lemma
checks → ``prove all`` → a short seeded adversarial search near 2√3 → ``report.html`` / ``report.md`` /
``report.json`` and the figures in DIR.  Exit 0 only if everything is certified.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import EXIT_FAILED, EXIT_OK, MalformedInput
from ..outputs import output_argument
from ..pipeline import DEFAULT_SEARCH_EXAMPLES, DEFAULT_SEED, run_pipeline
from ..progress import Progress

DEFAULT_OUT = "reports/demo"


def add_arguments(parser) -> None:
    output_argument(parser, "--out", kind="dir", default=DEFAULT_OUT, metavar="DIR",
                        help=f"folder for report.html, report.md, report.json and the figures (default: {DEFAULT_OUT})")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED, help=f"seed of the search (default: {DEFAULT_SEED})")
    parser.add_argument("--search-examples", type=int, default=DEFAULT_SEARCH_EXAMPLES, metavar="N",
                        help=f"instances the adversarial search examines (default: {DEFAULT_SEARCH_EXAMPLES})")
    parser.add_argument("--no-search", action="store_true", help="skip the adversarial search (the verdict then covers the other stages)")
    parser.add_argument("--title", default="amapf-verify demo: the embedded suite", help="title of the report")


def required_extras(args) -> list:
    needs = [("proofs", "demo (the lemma proofs)"), ("report", "demo (the report's figures)")]
    return needs + ([] if args.no_search else [("search", "demo (the adversarial search; or --no-search)")])


def run(args) -> int:
    if args.search_examples < 1:
        raise MalformedInput("must be at least 1", "--search-examples")
    from ..report import write_report

    with Progress() as progress:
        report, artifacts = run_pipeline(search=not args.no_search, seed=args.seed,
                                         search_examples=args.search_examples, search_out=Path(args.out) / "search",
                                         progress=progress, title=args.title)
    paths = write_report(report, artifacts, args.out)
    print(summary_line(report))
    print(f"report: {paths['html']}  (also {paths['md'].name}, {paths['json'].name} and "
          f"{len(paths['figures'])} figures in {paths['html'].parent})")
    return EXIT_OK if report["certified"] else EXIT_FAILED


def summary_line(report: dict) -> str:
    inst = report.get("instances", [])
    ok = sum(1 for r in inst if r.get("certified"))
    lemmas = ", ".join(f"{r.get('lemma')} {r.get('status')}" for r in report.get("lemmas", []))
    search = report.get("search", {})
    s = search.get("status")
    if s in ("ok", "failed"):
        s = f"{search.get('found', 0)} counterexamples in {search.get('examined')} examined"
    verdict = "CERTIFIED" if report.get("certified") else "NOT CERTIFIED"
    return f"{verdict}: {ok}/{len(inst)} instances certified; {lemmas or 'no lemma proofs'}; search: {s}"

