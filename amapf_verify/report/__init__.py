"""Reports: the report model (``report.json``), figures, and the Markdown / self-contained HTML renderers.

Public API::

    from amapf_verify.report import run_pipeline, write_report
    report, artifacts = run_pipeline()          # the embedded suite: plan, certify, re-check, lemmas, search
    write_report(report, artifacts, "reports/demo")

``run_pipeline`` calls the real parts (planner, certifier, proofs, search, validation); a part that is not built
yet makes its stage "not available" and the report not certified.  :func:`comparable` strips what may differ
between two runs on the same inputs (every ``seconds`` key, the library versions).
"""

from .pipeline import (REPORT_FORMAT, InstanceArtifacts, NotAvailable, Progress, check_instance, comparable,
                       embedded_suite, folder_suite, report_certified, run_pipeline)
from .render import render_html, render_markdown, write_report
from .values import number, strip_seconds, versions

__all__ = ["REPORT_FORMAT", "InstanceArtifacts", "NotAvailable", "Progress", "check_instance", "comparable",
           "embedded_suite", "folder_suite", "number", "render_html", "render_markdown", "report_certified",
           "run_pipeline", "strip_seconds", "versions", "write_report"]
