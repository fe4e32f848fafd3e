"""The report model's own rules: its format, what the figures are drawn from, when an instance and a report are
certified, and what must be identical between two runs on the same inputs.  The pipeline
(:mod:`amapf_verify.pipeline`) fills the model; :mod:`.results` rebuilds it from stored results; both judge it here.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..model import Instance, Plan
from .values import strip_seconds

REPORT_FORMAT = "amapf-verify-report/1"

#: the lemmas ``prove all`` certifies universally (Lemma 3 is checked per run, on every 6(b) move)
UNIVERSAL_LEMMAS = ("lemma1", "lemma2", "lemma4", "lemma5")

@dataclass
class InstanceArtifacts:
    """What the figures are drawn from (never trusted for verdicts: the certificate is)."""

    instance: Instance
    plans: dict = field(default_factory=dict)  # kernel name → Plan
    traces: dict = field(default_factory=dict)  # kernel name → trace dict
    certificates: dict = field(default_factory=dict)  # "exact" / "float" (plan) → Certificate
    rechecks: dict = field(default_factory=dict)  # trace kernel → DecisionReport
    counterexample: "Instance | None" = None
    counterexample_state: "dict | None" = None
    timed_plan: "Plan | None" = None  # the certified concurrent schedule of the exact plan (issue 13)
    float_margin: "dict | None" = None  # the float planner's margin (planner.algorithm.float_margin), when it ran


def instance_certified(rec: dict) -> bool:
    """Certified: valid, solved under exact within the 4m bound, plan certified, decisions re-checked, lemmas held.

    The float run is informative (its disagreements are reported), never part of the verdict.
    """
    exact_plan = rec.get("plans", {}).get("exact", {})
    return (rec.get("validation", {}).get("status") == "ok"
            and exact_plan.get("status") == "ok"
            and rec.get("certificate", {}).get("status") == "certified"
            and rec.get("recheck", {}).get("status") == "ok"
            and rec.get("lemma_checks", {}).get("status") == "ok")


def report_certified(report: dict, require_search: bool = True, require_proofs: bool = True) -> bool:
    """Everything certified: a non-empty suite, every instance certified, every universal lemma certified, and
    the search found nothing."""
    instances = report.get("instances", [])
    if report.get("suite", {}).get("status") not in (None, "ok") or not instances:
        return False
    if not all(rec.get("certified") for rec in instances):
        return False
    if require_proofs:
        lemmas = {rec.get("lemma"): rec.get("status") for rec in report.get("lemmas", [])}
        if any(lemmas.get(lemma) != "certified" for lemma in UNIVERSAL_LEMMAS):
            return False
        if report.get("smt2_replay", {}).get("status") == "contradicted":  # a solver now disagrees with a file
            return False
    if require_search and report.get("search", {}).get("status") != "ok":
        return False
    return True


def proof_record(lemma: str, result: dict, sharp=None) -> dict:
    """The report's view of a prover result: the agreed fields, the parameters, which engines proved each case
    (cross-checked = every case proved by two engines), and the sharp constant.  Solver statistics and timings
    inside the cases are left out: they differ from run to run."""
    rec = {"lemma": result.get("lemma", lemma), "status": str(result.get("status", "unknown")),
           "method": result.get("method"), "params": result.get("params"),
           "counterexample": result.get("counterexample")}
    cases = result.get("cases")
    if isinstance(cases, list):
        rec["cases"] = [{"case": c.get("case"), "proved_by": c.get("proved_by"), "sat_by": c.get("sat_by")}
                        for c in cases if isinstance(c, dict)]
        rec["cross_checked"] = bool(rec["cases"]) and all(len(c["proved_by"] or []) >= 2 for c in rec["cases"])
    rec["sharp"] = sharp if sharp is not None else result.get("sharp")
    rec["trusted_base"] = result.get("trusted_base") or []
    whole = result.get("whole")
    if isinstance(whole, dict):  # the whole-statement formulas and each solver's answer (timings left out)
        rec["whole"] = {"status": whole.get("status"),
                        "formulas": {f.get("formula"): {s: a.get("answer") for s, a in (f.get("answers") or {}).items()}
                                     for f in whole.get("formulas") or []}}
    return rec


def comparable(report: dict, budget_dependent: bool = True) -> dict:
    """The part of a report that must be identical on the same inputs: every ``seconds`` key and the library
    versions removed.  With ``budget_dependent=False`` also what depends on how fast the machine is: which proof
    engines answered within their time budget (a lemma's ``method``, its ``cases``, ``cross_checked``, the
    counterexample found below a sharp constant, the claims' ``how`` for lemmas, the trusted bases, the
    whole-statement answers and the replay's per-file answers unless contradicted) — the verdicts stay."""
    out = strip_seconds(report)
    out.pop("versions", None)
    if not budget_dependent:
        for rec in out.get("lemmas", []):
            for key in ("method", "cases", "cross_checked", "trusted_base", "whole"):
                rec.pop(key, None)
            if isinstance(rec.get("sharp"), dict):  # which engine found the counterexample first
                rec["sharp"].pop("counterexample_below", None)
        for row in out.get("claims", []):
            if row.get("claim", "").startswith("Lemma") and row.get("claim") != "Lemma 3":
                row.pop("how", None)
            row.pop("trusted", None)  # which proofs answered in time
        replay = out.get("smt2_replay")
        if isinstance(replay, dict):  # a replay answer may time out on a slow machine; contradictions still show
            replay.pop("files", None)
            replay["claims"] = {c: v for c, v in (replay.get("claims") or {}).items() if v == "contradicted"}
            if replay.get("status") == "not reproduced":
                replay["status"] = "reproduced"
    return out
