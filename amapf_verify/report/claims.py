"""The claims table: every lemma and theorem of the paper (sections 4.1 and 4.3), its verdict, how, and evidence.

Verdicts, strongest first:

* ``certified`` — proven for every configuration by a sound engine (``proofs``);
* ``holds on every run`` — checked exactly on every instance of the suite (not a universal proof);
* ``not exercised`` — the suite never reached the case the claim is about (e.g. no 6(b) move);
* ``refuted`` / ``fails on a run`` — a proof engine found an exact counterexample / a run violated the claim;
* ``undecided`` — the prover's budget ran out (``prove`` says status ``unknown``, exit 3);
* ``skipped`` — not requested (``certify --no-prove``); ``not available`` — the part that checks it is missing;
  ``error`` — it crashed (exit 4; never read as a refutation).

Built from the report model only, so ``report`` renders the same table from stored results.
"""

from __future__ import annotations

import re

from ..model.constants import RELAXED_SEPARATION

STATEMENTS = {
    "Theorem 1": "Definition of a standalone goal (eq. 6): no other path of Γ comes within 2r of it.",
    "Lemma 1": "v ≥ √5·r from the obstacles, B_r(v) ∩ B_r(x) ≠ ∅ ⇒ the segment [v, x] lies in F.",
    "Theorem 2": "A min-sum assignment Γ always has a standalone goal.",
    "Lemma 2": "|AB| = 2, |AC| ≥ 2, |BC| ≥ 2√3 ⇒ dist(C, [A, B]) ≥ 2.",
    "Theorem 3": "A step-6(a) move causes no conflict with other agents.",
    "Lemma 3": "In 6(b) γ_j has exactly one point at distance 2r from τ and runs straight from it to τ.",
    "Lemma 4": "|AB| = 2, |BC| ≤ 2, |AC|, |CD|, |AD| ≥ 2√3 ⇒ dist(D, [B, C]) ≥ 2 and dist(D, [A, B]) ≥ 2.",
    "Theorem 4": "A step-6(b) move causes no conflict with other agents.",
    "Theorem 5": "With separation 2√3·r a standalone goal always exists.",
    "Theorem 6": "With separation 2√3·r and clearance √5·r the relaxed algorithm is complete, cost ≤ OPT + 4mr.",
    "Lemma 5": "(the toolkit's) |AE| = 2, P ∈ [A, E], |CP| ≤ 2, |AC| ≥ 2√2 ⇒ |EC| ≤ 2.",
    "Theorem 6′": "(the toolkit's) With separation 2√2·r and clearance √5·r the last-exit algorithm (step 6 always "
                  "joins at the last exit) is complete, cost ≤ OPT + 4mr.",
}

ORDER = ("Lemma 1", "Theorem 1", "Theorem 2", "Lemma 2", "Theorem 3", "Lemma 3", "Lemma 4", "Theorem 4",
         "Theorem 5", "Theorem 6", "Lemma 5", "Theorem 6′")


def _lemma_number(key: str) -> "int | None":
    m = re.search(r"([1-5])", str(key))
    return int(m.group(1)) if m else None


def _aggregate(report: dict) -> dict:
    """Counts over the suite: what ran, what held."""
    agg = {"instances": 0, "iterations": 0, "steps": {"5": 0, "6a": 0, "6b": 0}, "solved": 0, "certified": 0,
           "within_bound": 0, "recheck_ok": 0, "lemma_checked": {1: 0, 2: 0, 3: 0, 4: 0, 5: 0},
           "lemma_failed": {1: 0, 2: 0, 3: 0, 4: 0, 5: 0}, "missing": set(), "standalone_missing": 0, "crashed": []}
    for rec in report.get("instances", []):
        agg["instances"] += 1
        plan = rec.get("plans", {}).get("exact", {})
        for stage, key in ((plan, "plan"), (rec.get("certificate", {}), "certify"), (rec.get("recheck", {}), "recheck"),
                           (rec.get("lemma_checks", {}), "lemma checks"), (rec.get("error") or {}, "engine")):
            if stage.get("status") == "not available":
                agg["missing"].add(key)
            elif stage.get("status") == "error":  # a crash is no evidence either way: never "fails on a run"
                agg["crashed"].append(f"the {'planner' if key == 'plan' else key} crashed on instance "
                                      f"{rec.get('name')} ({stage.get('message', '')[:120]})")
        if plan.get("solved"):
            agg["solved"] += 1
            for k, v in plan.get("steps", {}).items():
                agg["steps"][k] = agg["steps"].get(k, 0) + int(v)
        if plan.get("counterexample"):
            agg["standalone_missing"] += 1
        if plan.get("within_bound"):
            agg["within_bound"] += 1
        if rec.get("certificate", {}).get("certified"):
            agg["certified"] += 1
        rc = rec.get("recheck", {})
        if rc.get("status") == "ok":
            agg["recheck_ok"] += 1
            agg["iterations"] += int(rc.get("iterations") or 0)
        for key, entry in (rec.get("lemma_checks", {}).get("by_lemma") or {}).items():
            n = _lemma_number(key)
            if n:
                agg["lemma_checked"][n] += int(entry.get("checked", 0))
                agg["lemma_failed"][n] += int(entry.get("failed", 0))
    return agg


def _proof(report: dict, lemma: str) -> dict:
    for rec in report.get("lemmas", []):
        if rec.get("lemma") == lemma:
            return rec
    return {}


def sharp_text(sharp) -> str:
    """The sharp constant as a phrase: the closed form found by bisection (and whether the paper's value is it),
    else the bracketing interval, else what the prover said."""
    if sharp is None:
        return ""
    if not isinstance(sharp, dict):
        return str(sharp)
    name = sharp.get("param", "constant")
    paper = sharp.get("paper_value")
    if sharp.get("below") is not None:  # the report's own two-sided check (pipeline.sharp_constant)
        family = sharp.get("below_all") or {}
        if sharp.get("sharp_status") == "proven for all below":
            text = (f"{name} = {sharp['closed_form']} is sharp: certified at {sharp['closed_form']}, refuted for "
                    f"every {name} in {family.get('interval')} by a counterexample family proven symbolically "
                    f"({', '.join(family.get('proven_by') or [])}; proofs/families.py)")
            return text + f"; the paper's {paper} is {'sharp' if sharp.get('paper_value_sharp') else 'not sharp'}"
        if sharp.get("bracketed"):
            text = (f"{name} in ({sharp['below']}, {sharp['closed_form']}]: certified at {sharp['closed_form']}, "
                    f"refuted at {sharp['below']} (bracketed)")
            return text + f"; the paper's {paper} is {'sharp' if sharp.get('paper_value_sharp') else 'not sharp'}"
        return (f"{name}: {sharp['closed_form']} {sharp.get('closed_form_status')}, {sharp['below']} "
                f"{sharp.get('below_status')} (not bracketed)")
    if isinstance(sharp.get("sharp"), dict) and "free_space" in sharp["sharp"]:  # Theorem 5 (proofs/theorem5.py)
        return theorem5_sharp_text(sharp)
    if sharp.get("closed_form") is not None:  # the prover's bisection (prove --sharp)
        text = f"{name} = {sharp['closed_form']} ({sharp.get('closed_form_status', '?')})"
        if paper is not None:
            text += f"; paper {paper}: {'sharp' if sharp.get('paper_value_sharp') else 'not sharp'}"
        return text
    if sharp.get("refuted_at") is not None and sharp.get("certified_at") is not None:
        return f"{name} in ({sharp['refuted_at']}, {sharp['certified_at']}]" + (f"; paper {paper}" if paper else "")
    return f"{name}: {sharp.get('status', 'unknown')}"


def theorem5_sharp_text(sharp: dict) -> str:
    """Theorem 5's sharp separation: exact in free space, a bracket with obstacles."""
    f, o = sharp["sharp"].get("free_space", {}), sharp["sharp"].get("obstacles", {})
    text = (f"sep = {f.get('value')} ≈ {float(f.get('value_float') or 0):.6f} in free space (certified at "
            f"{f.get('certified_at') or '—'}, refuted at {f.get('refuted_at') or '—'} by an exact hexagram instance)")
    family = f.get("below_all") or {}
    if f.get("sharp_status") == "proven for all below":
        text += (f"; sharp: proven for every sep in {family.get('interval')} (the hexagram family, "
                 f"{', '.join(family.get('proven_by') or [])})")
    text += f"; with obstacles in [{o.get('lower')}, {o.get('upper') or '?'}] (bracketed"
    if o.get("lower_kind") == "state":
        text += ", the lower end by an exact state with two filled goals"
    poly = o.get("polygons_only") or {}
    text += (f"; polygons only: [{poly.get('lower')}, {poly.get('upper')}])" if poly else ")")
    return text + f"; paper {sharp.get('paper_value', RELAXED_SEPARATION)}: not sharp"


def theorem5_tight(report: dict):
    """(instance, plan, caption) of Theorem 5's tight configuration — the hexagram just below the free-space
    bound with its optimal assignment as straight paths — or None when the prover did not produce it."""
    from ..model import load_instance, load_plan

    sharp = _proof(report, "theorem5").get("sharp") or {}
    ce = ((sharp.get("sharp") or {}).get("free_space") or {}).get("counterexample") or {}
    data = ce.get("instance")
    opt = ((ce.get("check") or {}).get("optimal_assignments") or [None])[0]
    if not isinstance(data, dict) or not opt:
        return None
    inst = load_instance(data)
    moves = [{"agent": a, "goal": g, "path": {"start": data["starts"][a], "pieces": [{"line": data["goals"][g]}]}}
             for a, g in enumerate(opt["assignment"])]
    plan = load_plan({"radius": 1, "kind": "sequential", "moves": moves})
    blocked = ", ".join(f"goal {b['goal']} by agent {b['by_path_of_agent']}" for b in opt["blocked"])
    caption = (f"Separation {sharp['sharp']['free_space'].get('refuted_at')}: an optimal assignment (straight "
               f"paths) in which no goal is standalone ({blocked}); each goal lies at height ≈ 1.9999995r over "
               "another path. At 4/√3 the height is exactly 2r and the theorem holds (certified).")
    return inst, plan, caption


def _sharp_text(sharp) -> str:
    text = sharp_text(sharp)
    return f"sharp constant: {text}" if text else ""


def _run_verdict(agg: dict, ok: bool, exercised: bool, needs: tuple) -> str:
    if agg["crashed"]:
        return "error"
    if any(n in agg["missing"] for n in needs):
        return "not available"
    if agg["instances"] == 0:
        return "not available"
    if not ok:
        return "fails on a run"
    return "holds on every run" if exercised else "not exercised"


def _universal(report: dict, agg: dict, lemma: str, n: int, claim: str) -> dict:
    proof = _proof(report, lemma)
    status = proof.get("status")
    verdict = {"certified": "certified", "refuted": "refuted", "unknown": "undecided", "error": "error"}.get(
        status, "not available" if status in (None, "not available") else str(status))
    how = proof.get("method") or ("prove " + lemma + ": " + (proof.get("message") or "not run"))
    if not proof and (report.get("proofs") or {}).get("status") == "skipped":
        verdict, how = "skipped", f"prove {lemma}: skipped (--no-prove); not part of the verdict"
    evidence = []
    if proof.get("counterexample"):
        evidence.append(f"counterexample {proof['counterexample']}")
    sharp = _sharp_text(proof.get("sharp"))
    if sharp and lemma == "lemma5":  # the toolkit's own lemma: its stated constant, not a paper's
        sharp = sharp.replace("the paper's", "its stated")
    if sharp:
        evidence.append(sharp)
    checked, failed = agg["lemma_checked"][n], agg["lemma_failed"][n]
    if checked:
        evidence.append(f"per run: {checked - failed}/{checked} instances of the lemma held on the actual points")
    if failed and verdict == "certified":
        verdict = "fails on a run"  # a certified lemma whose hypotheses failed on a run: the planner broke them
    return {"claim": claim, "statement": STATEMENTS[claim], "verdict": verdict, "how": how,
            "evidence": "; ".join(evidence) or "—"}


#: what a reader trusts for a claim checked on runs (not by a prover)
RUN_TRUST = {
    "Theorem 1": "the exact decision re-check (amapf_verify/certify) and the exact kernel (amapf_verify/numbers)",
    "Theorem 2": "the planner's standalone search, re-checked exactly (amapf_verify/certify, amapf_verify/numbers)",
    "Theorem 3": "the independent exact certifier (amapf_verify/certify) and the exact kernel",
    "Lemma 3": "the per-run exact checks (proofs/per_run.py) and the exact kernel",
    "Theorem 4": "the independent exact certifier (amapf_verify/certify) and the exact kernel",
    "Theorem 6": "the independent exact certifier (amapf_verify/certify), the exact kernel and the lower bound's "
                 "assignment (LP duals made feasible exactly)",
}


def trusted_text(base) -> str:
    """A prover's trusted base (``[{"engine", "trusts"}]``, strongest first) as one phrase per proof."""
    return " | ".join(f"{b.get('engine')}: {'; '.join(b.get('trusts') or [])}" for b in base or []
                      if isinstance(b, dict)) or "—"


def claims(report: dict) -> list:
    """One row per claim of the paper, in the paper's order; ``trusted`` says what a reader must trust for it."""
    agg = _aggregate(report)
    n, it, steps = agg["instances"], agg["iterations"], agg["steps"]
    all_solved = agg["solved"] == n
    all_certified = agg["certified"] == n
    search = report.get("search", {})
    search_text = ""
    if search.get("status") in ("ok", "failed"):
        search_text = (f"; adversarial search (target {search.get('target')}, seed {search.get('seed')}): "
                       f"{search.get('found', 0)} counterexamples in {search.get('examined')} instances")
    rows = {}
    rows["Lemma 1"] = _universal(report, agg, "lemma1", 1, "Lemma 1")
    rows["Lemma 2"] = _universal(report, agg, "lemma2", 2, "Lemma 2")
    rows["Lemma 4"] = _universal(report, agg, "lemma4", 4, "Lemma 4")
    rows["Theorem 1"] = {
        "claim": "Theorem 1", "statement": STATEMENTS["Theorem 1"],
        "verdict": _run_verdict(agg, agg["recheck_ok"] == n, it > 0, ("recheck",)),
        "how": "exact re-check of every recorded standalone test (eq. 6) in the planner's trace",
        "evidence": f"{it} iterations on {n} instances re-decided exactly"}
    standalone = f"a standalone goal existed in all {it} iterations ({n} instances, min-sum assignments)"
    rows["Theorem 2"] = {
        "claim": "Theorem 2", "statement": STATEMENTS["Theorem 2"],
        "verdict": _run_verdict(agg, agg["standalone_missing"] == 0 and all_solved, it > 0, ("plan", "recheck")),
        "how": "every planner iteration looks for a standalone goal; the exact re-check confirms it",
        "evidence": standalone}
    rows["Theorem 5"] = _theorem5_row(report, rows["Theorem 2"]["verdict"],
                                      standalone + (search_text if search.get("target") == "theorem5" else ""))
    rows["Theorem 3"] = {
        "claim": "Theorem 3", "statement": STATEMENTS["Theorem 3"],
        "verdict": _run_verdict(agg, all_certified, steps.get("6a", 0) > 0, ("plan", "certify")),
        "how": "the independent exact certifier checks every 6(a) move along its continuous path; "
               "the paper's argument is Lemma 2",
        "evidence": f"{steps.get('6a', 0)} 6(a) moves in {agg['certified']}/{n} certified plans"}
    l3_checked, l3_failed = agg["lemma_checked"][3], agg["lemma_failed"][3]
    rows["Lemma 3"] = {
        "claim": "Lemma 3", "statement": STATEMENTS["Lemma 3"],
        "verdict": _run_verdict(agg, l3_failed == 0, l3_checked > 0, ("lemma checks",)),
        "how": "checked exactly on every 6(b) move of every run (not universal: it depends on the planner's paths)",
        "evidence": f"{l3_checked - l3_failed}/{l3_checked} checks held ({steps.get('6b', 0)} 6(b) moves)"}
    rows["Theorem 4"] = {
        "claim": "Theorem 4", "statement": STATEMENTS["Theorem 4"],
        "verdict": _run_verdict(agg, all_certified, steps.get("6b", 0) > 0, ("plan", "certify")),
        "how": "the independent exact certifier checks every 6(b) move; the paper's argument is Lemmas 3 and 4",
        "evidence": f"{steps.get('6b', 0)} 6(b) moves in {agg['certified']}/{n} certified plans"}
    rows["Theorem 6"] = {
        "claim": "Theorem 6", "statement": STATEMENTS["Theorem 6"],
        "verdict": _run_verdict(agg, all_solved and all_certified and agg["within_bound"] == n, n > 0,
                                ("plan", "certify")),
        "how": "every instance solved, its plan certified exactly, cost − lower bound ≤ 4mr checked "
               "(lower bound: the first optimal assignment, ≤ OPT)",
        "evidence": f"{agg['solved']}/{n} solved, {agg['certified']}/{n} certified, "
                    f"{agg['within_bound']}/{n} within the 4mr bound" + search_text}
    rows["Lemma 5"] = _universal(report, agg, "lemma5", 5, "Lemma 5")
    chain = _proof(report, "last-exit")
    rows["Theorem 6′"] = {
        "claim": "Theorem 6′", "statement": STATEMENTS["Theorem 6′"],
        "verdict": {"certified": "certified", "refuted": "refuted", "unknown": "undecided", "error": "error"}.get(
            chain.get("status"), "skipped" if (report.get("proofs") or {}).get("status") == "skipped"
            else "not available"),
        "how": "lemma chain at 2√2 (docs/proofs.md, 'The last-exit algorithm'): Lemma 2 for the move, Lemma 1 "
               "(√5, 2, 1) and (2√2, 2, 2), Lemma 5 for the cost detour; Theorem 5 with obstacles at 2√2",
        "evidence": ", ".join(f"{p.get('lemma')} {p.get('status')}" for p in chain.get("chain") or []) or "—"}
    for key, row in rows.items():
        if key in RUN_TRUST:
            row["trusted"] = RUN_TRUST[key]
        else:
            lemma = {"Lemma 1": "lemma1", "Lemma 2": "lemma2", "Lemma 4": "lemma4", "Theorem 5": "theorem5",
                     "Lemma 5": "lemma5", "Theorem 6′": "last-exit"}[key]
            base = _proof(report, lemma).get("trusted_base")
            row["trusted"] = trusted_text(base) if base else (RUN_TRUST["Theorem 2"] if key == "Theorem 5" else "—")
    for row in rows.values():  # an "error" verdict says what crashed, not what failed
        if row["verdict"] == "error" and agg["crashed"]:
            row["evidence"] = "; ".join(agg["crashed"][:3]) + (f" (and {len(agg['crashed']) - 3} more)"
                                                                 if len(agg["crashed"]) > 3 else "")
    return [rows[c] for c in ORDER]


def _theorem5_row(report: dict, run_verdict: str, run_evidence: str) -> dict:
    """Theorem 5: the certified lemma chain (``prove theorem5``) when the prover ran, else the per-run evidence."""
    proof = _proof(report, "theorem5")
    if proof.get("status") not in ("certified", "refuted", "unknown"):
        return {"claim": "Theorem 5", "statement": STATEMENTS["Theorem 5"], "verdict": run_verdict,
                "how": "as Theorem 2, on instances valid at separation 2√3·r (validated exactly)",
                "evidence": run_evidence}
    scopes = proof.get("scopes") or {}
    how = ("lemma chain (docs/proofs.md): a blocking cycle would give a cheaper assignment; free space by t5_key, "
           "obstacles (clearance √5, filled goals) by lemma 1, t5_tangent, t5_entry — "
           + ", ".join(f"{k} {v}" for k, v in scopes.items()))
    evidence = [run_evidence]
    sharp = sharp_text(proof.get("sharp"))
    if sharp:
        evidence.append(f"sharp separation: {sharp}")
    return {"claim": "Theorem 5", "statement": STATEMENTS["Theorem 5"], "verdict": proof["status"], "how": how,
            "evidence": "; ".join(evidence)}
