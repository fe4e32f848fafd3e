"""Reports: the report model (``report.json``), figures, and the Markdown / self-contained HTML renderers.

Public API::

    from amapf_verify.pipeline import run_pipeline
    from amapf_verify.report import write_report
    report, artifacts = run_pipeline()          # the embedded suite: plan, certify, re-check, lemmas, search
    write_report(report, artifacts, "reports/demo")

The pipeline (:mod:`amapf_verify.pipeline`, a floor above) fills the model; this package owns its rules
(:mod:`.record`): :func:`comparable` strips what may differ between two runs on the same inputs (every ``seconds``
key, the library versions).
"""

from .record import REPORT_FORMAT, InstanceArtifacts, comparable, instance_certified, report_certified
from .values import number, strip_seconds, versions

_RENDER = ("render_html", "render_markdown", "write_report")


def __getattr__(name):
    # the renderers draw figures with matplotlib (the [report] extra): imported on first use, so the core install
    # can run the pipeline (certify --no-prove) without it
    if name in _RENDER:
        from . import render

        return getattr(render, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

__all__ = ["REPORT_FORMAT", "InstanceArtifacts", "comparable", "instance_certified", "number", "render_html",
           "render_markdown", "report_certified", "strip_seconds", "versions", "write_report"]
