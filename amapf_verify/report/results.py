"""Reading stored results for ``amapf-verify report RESULTS...``.

A RESULT is a file or a folder.  Files are recognised by their content (never by their name):

* a report folder or its ``report.json`` (``"format": "amapf-verify-report/1"``, from ``demo`` / ``certify --out``)
  — its instances, lemma proofs and search are taken over, its figures redrawn from its artifacts;
* a plan certificate (``check -o``: an object with ``"certified"`` and ``"violations"``);
* a decision re-check (``"agrees"`` and ``"disagreements"``);
* proof results (``prove --json``: ``{"results": [...]}``) or one proof certificate (``"lemma"`` and ``"status"``);
* a search summary (``search --json``: ``"target"`` and ``"counterexamples"``);
* instances, plans and traces — a folder holding an instance (and optionally its plan / trace) is drawn as a
  counterexample when it comes from a search store, else as an instance.

Anything else is malformed input (exit 2), named with its file.
"""

from __future__ import annotations

import json
from pathlib import Path

from ..errors import MalformedInput
from ..jsonio import load_exact
from ..model import Instance, Plan
from .record import REPORT_FORMAT, InstanceArtifacts, proof_record, report_certified
from .values import versions

TRACE_PREFIX = "amapf-verify-trace/"
LEMMA_CERTIFICATE_PREFIX = "amapf-verify-lemma-certificate/"


def classify(obj) -> str:
    """The kind of a stored result: report, certificate, recheck, proofs, proof, search, trace, plan, instance."""
    if not isinstance(obj, dict):
        return "unknown"
    fmt = str(obj.get("format", ""))
    if fmt == REPORT_FORMAT:
        return "report"
    if fmt.startswith(TRACE_PREFIX):
        return "trace"
    if "certified" in obj and "violations" in obj:
        return "certificate"
    if "agrees" in obj and "disagreements" in obj:
        return "recheck"
    if isinstance(obj.get("results"), list) and all(isinstance(r, dict) and "lemma" in r for r in obj["results"]):
        return "proofs"
    if fmt.startswith(LEMMA_CERTIFICATE_PREFIX) or ("lemma" in obj and "status" in obj):
        return "proof"
    if "target" in obj and "counterexamples" in obj:
        return "search"
    if "target" in obj and "found" in obj and "summary" in obj:
        return "search verdict"  # one stored counterexample's verdict (search --out …/counterexamples/…)
    if "checked" in obj and "violations" in obj and "lemma_failures" in obj:
        return "lemma checks"  # proofs.per_run's report on one trace
    if "moves" in obj:
        return "plan"
    if "starts" in obj and "goals" in obj:
        return "instance"
    return "unknown"


def _check_input(kind: str, obj, path: Path) -> None:
    """Instances and plans given as results are read by the same readers as every command (malformed: exit 2),
    whether or not a figure is drawn from them."""
    if kind == "plan":
        Plan.from_json(obj, str(path))
    elif kind == "instance":
        from ..model.validation import check_well_formed
        from ..numbers import get_kernel

        check_well_formed(get_kernel("exact"), Instance.from_json(obj, str(path)), str(path))


def _files(path: Path) -> list:
    if path.is_file():
        return [path]
    if path.is_dir():
        if (path / "report.json").is_file():
            return [path / "report.json"]
        return sorted(p for p in path.rglob("*.json") if p.is_file() and "artifacts" not in p.relative_to(path).parts)
    raise MalformedInput("result not found", str(path))


def _plain(obj):
    """A result's JSON as the report model holds it (already plain: read with :func:`_load_plain`)."""
    return obj


def _load_plain(path: Path):
    """Results that are summaries (reports, certificates, proofs, searches) hold their exact values as strings;
    their floats are for display, so they are read as plain JSON.  Instances, plans and traces are re-read
    exactly (:func:`load_exact`) before anything is drawn from them."""
    load_exact(path, "result file")  # the same well-formedness rules (no NaN, valid JSON) as every input
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise MalformedInput(f"cannot read result: {exc}", str(path)) from None


def _load_report_artifacts(report: dict, folder: Path) -> dict:
    arts = {}
    for rec in report.get("instances", []):
        files = rec.get("artifacts") or {}
        if "instance" not in files:
            continue
        art = InstanceArtifacts(Instance.from_json(load_exact(folder / files["instance"], "instance artifact"),
                                                   str(folder / files["instance"])))
        for key, rel in files.items():
            if key.startswith("plan_"):
                art.plans[key[5:]] = Plan.from_json(load_exact(folder / rel, "plan artifact"), str(folder / rel))
            elif key.startswith("trace_"):
                art.traces[key[6:]] = load_exact(folder / rel, "trace artifact")
            elif key == "counterexample":
                art.counterexample = Instance.from_json(load_exact(folder / rel, "counterexample"), str(folder / rel))
        arts[rec["name"]] = art
    return arts


def load_results(paths: list, title: str = "amapf-verify report"):
    """Merge stored results into one report model; returns ``(report, artifacts, counterexample figure specs)``."""
    report: dict = {"format": REPORT_FORMAT, "title": title, "certified": False, "instances": [], "lemmas": [],
                    "results": []}
    artifacts: dict = {}
    figures: list = []
    searches = []
    if not paths:
        raise MalformedInput("give at least one result file or folder", "RESULTS")
    for raw in paths:
        root = Path(raw)
        folders: dict = {}
        for f in _files(root):
            obj = _load_plain(f)
            kind = classify(obj)
            rel = str(f)
            if kind == "unknown":
                raise MalformedInput("not a result amapf-verify writes (report, certificate, proof, search, instance, "
                                     "plan or trace)", rel)
            if kind == "report":
                sub = _plain(obj)
                seen = {r["name"] for r in report["instances"]}
                arts = _load_report_artifacts(sub, f.parent)
                for rec in sub.get("instances", []):
                    orig = rec["name"]
                    name = orig if orig not in seen else f"{orig} ({f.parent.name})"
                    seen.add(name)
                    rec = dict(rec, name=name)
                    rec.pop("artifacts", None)
                    report["instances"].append(rec)
                    if orig in arts:
                        artifacts[name] = arts[orig]
                report["lemmas"] += sub.get("lemmas", [])
                if sub.get("search") and sub["search"].get("status") != "skipped":
                    searches.append(sub["search"])
                report["results"].append({"file": rel, "kind": "report", "status": "certified" if sub.get("certified")
                                          else "failed", "detail": sub.get("title", "")})
            elif kind == "certificate":
                ok = bool(obj.get("certified"))
                n = len(obj.get("violations") or [])
                report["results"].append({"file": rel, "kind": "plan certificate",
                                          "status": "certified" if ok else "failed",
                                          "detail": f"{n} violations"})
                if n:  # drawn with its instance and plan when they sit beside it (_folder_figures)
                    folders.setdefault(f.parent, {}).setdefault("certificate", []).append((f, obj))
            elif kind == "recheck":
                ok = bool(obj.get("agrees"))
                n = len(obj.get("disagreements") or [])
                report["results"].append({"file": rel, "kind": "decision re-check", "status": "ok" if ok else "failed",
                                          "detail": f"{n} disagreements"})
            elif kind in ("proofs", "proof"):
                for r in (obj["results"] if kind == "proofs" else [obj]):
                    r = _plain(r)
                    status, detail = str(r.get("status")), f"{r.get('lemma')}: {r.get('method')}"
                    if str(r.get("format", "")).startswith(LEMMA_CERTIFICATE_PREFIX):
                        status, detail = _recheck_lemma_certificate(r, status, detail)
                        r = dict(r, status=status)
                    report["lemmas"].append(proof_record(str(r.get("lemma")), r))
                    report["results"].append({"file": rel, "kind": "proof", "status": status, "detail": detail})
            elif kind == "search":
                s = _plain(obj)
                found = s.get("counterexamples") or []
                searches.append({"status": "ok" if not found else "failed", "target": s.get("target"),
                                 "seed": s.get("seed"), "examined": s.get("examined"), "found": len(found),
                                 "max_examples": s.get("max_examples"), "counterexamples": found[:10]})
                report["results"].append({"file": rel, "kind": "search", "status": "ok" if not found else "failed",
                                          "detail": f"target {s.get('target')}: {len(found)} counterexamples in "
                                                    f"{s.get('examined')} examined"})
            elif kind == "lemma checks":
                bad = list(obj.get("violations") or []) + list(obj.get("lemma_failures") or [])
                n = sum(int(v) for v in (obj.get("checked") or {}).values())
                report["results"].append({"file": rel, "kind": "per-run lemma checks",
                                          "status": "ok" if not bad else "failed",
                                          "detail": f"{n - len(bad)}/{n} held" + (f": {bad[0]}" if bad else "")})
            elif kind == "search verdict":
                folders.setdefault(f.parent, {}).setdefault(kind, []).append((f, obj))
            else:
                exact_obj = load_exact(f, kind)
                _check_input(kind, exact_obj, f)
                folders.setdefault(f.parent, {}).setdefault(kind, []).append((f, exact_obj))
        for folder, kinds in sorted(folders.items(), key=lambda kv: str(kv[0])):
            figures += _folder_figures(folder, kinds, report, root)
    if searches:
        report["search"] = _merge_searches(searches)
    report["versions"] = versions()
    problems = [r for r in report["results"] if r["status"] not in ("ok", "certified")]
    report["certified"] = not problems and not any(f.get("found_counterexample") for f in figures)
    if report["instances"]:
        report["certified"] = report["certified"] and report_certified(
            report, require_search=bool(searches), require_proofs=bool(report["lemmas"]))
    elif report["lemmas"]:
        report["certified"] = report["certified"] and all(r.get("status") == "certified" for r in report["lemmas"])
    if report["instances"] or report["lemmas"]:
        from .claims import claims

        report["claims"] = claims(report)
    return report, artifacts, figures


def _recheck_lemma_certificate(cert: dict, status: str, detail: str):
    """A lemma certificate is re-verified by the prover's small separate checker (no search is re-run)."""
    from proofs.certificate import check_certificate

    ok, messages = check_certificate(cert)
    if not ok:
        return "failed", detail + " — certificate re-check failed: " + "; ".join(map(str, messages))[:300]
    return status, detail + " (certificate re-checked)"


def _merge_searches(searches: list) -> dict:
    if len(searches) == 1:
        return searches[0]
    found = sum(int(s.get("found") or 0) for s in searches)
    return {"status": "ok" if not found else "failed", "target": ", ".join(str(s.get("target")) for s in searches),
            "seed": ", ".join(str(s.get("seed")) for s in searches),
            "examined": sum(int(s.get("examined") or 0) for s in searches), "found": found,
            "max_examples": None, "counterexamples": [c for s in searches for c in s.get("counterexamples", [])][:10]}


def _folder_figures(folder: Path, kinds: dict, report: dict, root: Path) -> list:
    """Instances (with their plan when the folder has exactly one) → figure specs and result rows."""
    out = []
    plans = kinds.get("plan", [])
    traces = kinds.get("trace", [])
    for f, obj in kinds.get("instance", []):
        inst = Instance.from_json(obj, str(f))
        plan = Plan.from_json(plans[0][1], str(plans[0][0])) if len(plans) == 1 else None
        verdicts = kinds.get("search verdict", [])
        # a counterexample: its search verdict says found, or it sits in a store's counterexamples/ folder (only
        # the part of the path below the RESULT given counts, never where that RESULT happens to live)
        below = folder.relative_to(root) if root.is_dir() and folder.is_relative_to(root) else Path()
        stored = (any(v.get("found") for _, v in verdicts) or "counterexamples" in below.parts)
        title = f"{'Counterexample' if stored else 'Instance'} {inst.name or f.stem} ({folder.name})"
        trace = traces[0][1] if len(traces) == 1 else None
        certs = kinds.get("certificate", [])
        violations = (certs[0][1].get("violations") or []) if len(certs) == 1 and plan is not None else []
        if violations:
            title = f"Violations of {plans[0][0].name} ({folder.name})"
        out.append({"title": title, "instance": inst, "plan": plan, "trace": trace, "found_counterexample": stored,
                    "violations": violations,
                    "caption": (verdicts[0][1].get("summary", "") + ". " if verdicts else "") + f"From {f}"
                               + (f" with plan {plans[0][0].name}" if plan is not None else "")
                               + (f"; trace {traces[0][0].name}" if traces else "") + "."})
        report["results"].append({"file": str(f), "kind": "counterexample" if stored else "instance",
                                  "status": "failed" if stored else "ok",
                                  "detail": f"m = {inst.m}, {len(inst.obstacle_shapes())} obstacles"})
    if not kinds.get("instance"):
        for f, _ in plans + traces:
            report["results"].append({"file": str(f), "kind": "plan" if (f, _) in plans else "trace",
                                      "status": "ok", "detail": "no instance beside it: not drawn"})
    return out
