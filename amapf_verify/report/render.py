"""Writing a report folder: ``report.json`` (the model), ``report.md`` and ``report.html`` (for people), the figures
as PNG files, and the artifacts the figures were drawn from (instances, plans, traces) so that ``amapf-verify
report`` can re-render the folder later.

``report.html`` is one self-contained file: styles inline, figures embedded as base64 PNG.  Every output is written
atomically (temporary file + rename).
"""

from __future__ import annotations

import base64
import html
import math
import re
from pathlib import Path

from ..jsonio import dumps, write_atomic
from ..model import plan_output_json
from . import figures as F
from .animation import animate, schedule_figure
from .claims import sharp_text, theorem5_tight
from .values import jsonable, kernel_of  # noqa: F401  (jsonable re-exported)

VERDICT_CLASS = {"certified": "ok", "holds on every run": "ok", "not exercised": "warn", "unknown": "warn", "undecided": "warn", "skipped": "warn",
                 "not available": "warn", "refuted": "bad", "fails on a run": "bad", "error": "bad"}


def safe_name(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", str(name)).strip("_") or "instance"


# ----- artifacts and figures ---------------------------------------------------------------------------------
def write_artifacts(report: dict, artifacts: dict, out: Path) -> None:
    """Instances, plans and traces beside the report; each instance record gets the relative paths."""
    for rec in report.get("instances", []):
        art = artifacts.get(rec["name"])
        if art is None:
            continue
        base = Path("artifacts") / safe_name(rec["name"])
        files = {"instance": str(base / "instance.json")}
        write_atomic(out / files["instance"], dumps(art.instance.to_json()))
        for kernel, plan in sorted(art.plans.items()):
            files[f"plan_{kernel}"] = str(base / f"plan-{kernel}.json")
            write_atomic(out / files[f"plan_{kernel}"], dumps(plan_output_json(plan, art.instance)))
        for kernel, trace in sorted(art.traces.items()):
            files[f"trace_{kernel}"] = str(base / f"trace-{kernel}.json")
            write_atomic(out / files[f"trace_{kernel}"], dumps(jsonable(trace)))
        for key, cert in sorted(art.certificates.items()):
            files[f"certificate_{key}"] = str(base / f"certificate-{key}.json")
            write_atomic(out / files[f"certificate_{key}"], dumps(jsonable(cert)))
        for key, rc in sorted(art.rechecks.items()):
            files[f"recheck_{key}"] = str(base / f"recheck-{key}.json")
            write_atomic(out / files[f"recheck_{key}"], dumps(jsonable(rc)))
        if getattr(art, "timed_plan", None) is not None:
            files["plan_timed"] = str(base / "plan-timed.json")
            write_atomic(out / files["plan_timed"], dumps(art.timed_plan.to_json("exact")))
        if art.counterexample is not None:
            files["counterexample"] = str(base / "counterexample.json")
            write_atomic(out / files["counterexample"], dumps(art.counterexample.to_json()))
        if art.counterexample_state is not None:
            files["counterexample_state"] = str(base / "counterexample-state.json")
            write_atomic(out / files["counterexample_state"], dumps(jsonable(art.counterexample_state)))
        rec["artifacts"] = {k: v.replace("\\", "/") for k, v in files.items()}


def _excess_rows(report: dict) -> list:
    rows = []
    for rec in report.get("instances", []):
        plan = rec.get("plans", {}).get("exact", {})
        if plan.get("excess") and plan.get("bound"):
            rows.append((rec["name"], plan["excess"]["float"], plan["bound"]["float"]))
    return rows


def make_figures(report: dict, artifacts: dict, counterexamples: "list | None" = None) -> list:
    """``[(file name, title, caption, Figure)]`` in the order they appear in the report."""
    out = [("lemmas.png", "The lemma configurations at their tight points",
            "Lemma 1 (clearance √5), Lemma 2 (Fig. 4: the two empty discs cover the 6(a) move) and Lemma 4 "
            "(Fig. 5: the cap where the blocking start lies in 6(b), corners C, D = (3, ±√3) for A = (0, 0), "
            "B = (2, 0)); unit radius.", F.lemma_figure())]
    tight = theorem5_tight(report)
    if tight is not None:
        out.append(("theorem5-tight.png", "Theorem 5: the tight configuration (hexagram)", tight[2],
                    F.counterexample_figure("Theorem 5 fails just below 4/√3·r", instance=tight[0], plan=tight[1])))
    rows = _excess_rows(report)
    if rows:
        out.append(("cost.png", "Theorem 6: cost − lower bound vs 4mr",
                    "Per instance, the relaxed plan's cost above the first optimal assignment (a lower bound on "
                    "the optimum) against the paper's bound 4mr.", F.cost_figure(rows)))
    for rec in report.get("instances", []):
        art = artifacts.get(rec["name"])
        if art is None:
            continue
        name = safe_name(rec["name"])
        out.append((f"instance-{name}.png", f"Instance {rec['name']}",
                    f"{rec['m']} agents, {rec['obstacles']} obstacles: start discs (green), goal discs (violet), "
                    "the √5·r clearance band (dashed) and the √3·r circles (dotted; disjoint exactly when the "
                    "separation is ≥ 2√3·r).",
                    F.instance_figure(art.instance, f"Instance {rec['name']} (m = {rec['m']})")))
        plan = art.plans.get("exact") or art.plans.get("float")
        if plan is not None:
            kernel = "exact" if "exact" in art.plans else "float"
            trace = art.traces.get(kernel)
            steps = rec.get("plans", {}).get(kernel, {}).get("steps", {})
            out.append((f"plan-{name}.png", f"Plan for {rec['name']} (relaxed, {kernel} kernel)",
                        f"Paths coloured by branch — step 5: {steps.get('5', 0)}, 6(a): {steps.get('6a', 0)}, "
                        f"6(b): {steps.get('6b', 0)}; the segment each 6(a)/6(b) move adds is drawn thick, its "
                        "junction marked ✕.",
                        F.plan_figure(art.instance, plan, trace, f"Plan for {rec['name']} (relaxed, {kernel})")))
        if getattr(art, "timed_plan", None) is not None:
            sched = rec.get("schedule", {})
            out.append((f"schedule-{name}.png", f"Concurrent schedule for {rec['name']}",
                        f"The same paths, every robot starting as early as it safely can; paths coloured by start "
                        f"time (dark first), discs at four instants of the makespan (dark blue: moving). Makespan "
                        f"{sched.get('makespan', {}).get('float', 0):.4g} against max|γ| "
                        f"{sched.get('lower_bound_float', 0):.4g} and Σ|γ| {sched.get('sequential_time_float', 0):.4g};"
                        " the timed plan is certified exactly in space-time.",
                        schedule_figure(art.instance, art.timed_plan, f"Concurrent schedule: {rec['name']}")))
        if art.counterexample is not None:
            out.append((f"counterexample-{name}.png", f"Counterexample state from {rec['name']}",
                        "The planner's saved state where no standalone goal exists.",
                        F.counterexample_figure(f"No standalone goal: {rec['name']}", instance=art.counterexample)))
    for ce in (report.get("search") or {}).get("counterexamples") or []:
        if isinstance(ce, dict) and isinstance(ce.get("instance"), dict):
            from ..model import Instance

            inst = Instance.from_json(ce["instance"], "search counterexample")
            name = safe_name(ce.get("id", "search"))[:40]
            out.append((f"search-counterexample-{name}.png", f"Search counterexample {ce.get('id', '')}",
                        f"{ce.get('kind', '')}: {ce.get('summary', '')}",
                        F.counterexample_figure(f"Search counterexample ({ce.get('kind', '')})", instance=inst)))
    for k, ce in enumerate(counterexamples or []):
        if ce.get("violations") and ce.get("plan") is not None:  # a certificate's violations, at their places
            out.append((f"violations-{k}.png", ce["title"], ce.get("caption", "") + " Red: each violation's closest "
                        "approach (the moving disc), numbered as in the certificate.",
                        F.violations_figure(ce["instance"], ce["plan"], ce["violations"], ce["title"])))
            continue
        out.append((f"counterexample-{k}.png", ce["title"], ce.get("caption", ""),
                    F.counterexample_figure(ce["title"], instance=ce.get("instance"), points=ce.get("points"),
                                            plan=ce.get("plan"), trace=ce.get("trace"))))
    return out


def schedule_rows(report: dict) -> list:
    """The makespan table: per instance, sequential time Σ|γ|, makespan, lower bound max|γ|, ratio."""
    rows = [["instance", "m", "Σ|γ| (sequential)", "makespan", "max|γ| (lower bound)", "makespan / max|γ|",
             "speed-up", "timed plan", "undecided"]]
    for rec in report.get("instances", []):
        s = rec.get("schedule")
        if not s or "makespan" not in s:
            continue
        rows.append([rec["name"], rec["m"], f"{s['sequential_time_float']:.4f}", f"{s['makespan']['float']:.4f}",
                     f"{s['lower_bound_float']:.4f}", f"{s['ratio_float']:.4f}", f"{s['speedup_float']:.2f}×",
                     "certified" if s.get("certified") else "NOT certified", s.get("undecided", 0)])
    return rows


SCHEDULE_NOTE = ("Concurrent schedules (`amapf-verify schedule`): the certified plan's paths, every robot starting "
                 "as early as it safely can, unit speed up to rational piece durations ≥ the lengths (within "
                 "10⁻⁹); every time exact, the timed plan certified exactly in space-time before it is kept. "
                 "Σ|γ| is the sequential plan's execution time; no schedule beats the longest path max|γ|.")


def lemma_counterexamples(report: dict) -> list:
    """Refuted lemmas with exact counterexample points → figure specs."""
    out = []
    for rec in report.get("lemmas", []):
        ce = rec.get("counterexample")
        if isinstance(ce, dict):
            pts = {k: v for k, v in ce.items() if isinstance(v, (list, tuple)) and len(v) == 2}
            if pts:
                out.append({"title": f"Counterexample to {rec.get('lemma')}", "points": pts,
                            "caption": f"{rec.get('lemma')} refuted ({rec.get('method')}): the exact points."})
    return out


# ----- markdown ------------------------------------------------------------------------------------------------
def _num(rec, digits: int = 10) -> str:
    if not rec:
        return "—"
    return f"{rec['float']:.{digits}g}"


def _exact(rec) -> str:
    if not rec:
        return "—"
    text = str(rec["exact"])
    return text if len(text) <= 36 else text[:33] + "…"


def _status(stage: "dict | None") -> str:
    if not stage:
        return "—"
    return str(stage.get("status", "—"))


def instance_rows(report: dict) -> list:
    """Per-instance table rows (header first): shared by markdown and HTML."""
    head = ["instance", "m", "obstacles", "valid", "steps 5/6a/6b", "cost", "lower bound", "cost − lb", "4mr",
            "min agent gap", "min clearance", "kernel disagreements", "certified"]
    rows = [head]
    for rec in report.get("instances", []):
        plan = rec.get("plans", {}).get("exact", {})
        steps = plan.get("steps") or {}
        cert = rec.get("certificate", {})
        val = rec.get("validation", {})
        valid = "yes" if val.get("valid") else ("no" if val.get("status") == "failed" else _status(val))
        dis = rec.get("kernel_disagreements")
        by = (rec.get("float_recheck") or {}).get("by_decision") or {}
        if dis and by:
            dis = f"{dis}: " + ", ".join(f"{k} {v}" for k, v in by.items())
        rows.append([rec["name"], str(rec["m"]), str(rec["obstacles"]), valid,
                     f"{steps.get('5', 0)}/{steps.get('6a', 0)}/{steps.get('6b', 0)}" if steps else _status(plan),
                     _num(plan.get("cost"), 8), _num(plan.get("lower_bound"), 8), _num(plan.get("excess"), 6),
                     _num(plan.get("bound"), 6), _gap_cell(cert.get("min_agent_gap")),
                     _gap_cell(cert.get("min_clearance")),
                     str(dis) if dis is not None else _status(rec.get("float_recheck")),
                     "yes" if rec.get("certified") else "no"])
    return rows


def _gap_cell(rec) -> str:
    if not rec:
        return "—"
    if rec.get("float") is None:
        return _exact(rec)
    if rec["float"] == 0.0:
        return f"0 (touching: {_exact(rec)})" if rec["exact"] != "0" else "0 (touching)"
    return f"{_exact(rec)} (≈ {rec['float']:.10g})"


def stage_problems(report: dict) -> list:
    """Every stage that did not pass, as (where, status, message)."""
    out = []
    if report.get("suite", {}).get("status") not in (None, "ok"):
        out.append(("suite", report["suite"]["status"], report["suite"].get("message", "")))
    for rec in report.get("instances", []):
        stages = [("validation", rec.get("validation"))]
        stages += [(f"plan ({k})", v) for k, v in rec.get("plans", {}).items()]
        stages += [("certificate", rec.get("certificate")), ("re-check (exact trace)", rec.get("recheck")),
                   ("lemma checks", rec.get("lemma_checks"))]
        for label, st in stages:
            if st and st.get("status") not in ("ok", "certified"):
                if label == "plan (float)":
                    continue  # the float run is informative (see informative_problems), never the verdict
                out.append((f"{rec['name']}: {label}", st.get("status"), st.get("message") or st.get("error") or ""))
    for rec in report.get("lemmas", []):
        if rec.get("status") != "certified":
            out.append((f"prove {rec.get('lemma')}", rec.get("status"), rec.get("message") or ""))
    s = report.get("search", {})
    if s and s.get("status") not in ("ok", "skipped"):
        out.append(("search", s.get("status"), s.get("message") or f"{s.get('found', 0)} counterexamples"))
    for item in report.get("results", []):
        if item.get("status") not in ("ok", "certified"):
            out.append((item.get("file", "result"), item.get("status"), item.get("message", "")))
    return out


def float_violations(fc: dict) -> str:
    """What the float plan's violations are and how big: a float planner's rounding (arc ends off their circles,
    contacts short by ~10⁻¹⁶), which is what the exact kernel is for."""
    listed = fc.get("violation_list") or []
    by: dict = {}
    worst = None
    for v in listed:
        by[v.get("check", "other")] = by.get(v.get("check", "other"), 0) + 1
        g = v.get("gap_float")
        if isinstance(g, (int, float)) and g < 0 and (worst is None or -g > worst):
            worst = -g
    kinds = ", ".join(f"{n} {k}" for k, n in sorted(by.items()))
    more = f" (first {len(listed)} listed)" if fc.get("violations", 0) > len(listed) else ""
    size = f"; the largest contact shortfall is {worst:.2g}" if worst is not None else ""
    return (f"{fc.get('violations', 0)} violations{more}: {kinds}{size} — the float planner's rounding, not a "
            "defect of the algorithm; the verdict rests on the exact kernel's plan, and `check --snap` "
            "snaps a float plan's ends exactly")


def informative_problems(report: dict) -> list:
    """What went wrong in the float-kernel run (never part of the verdict: the exact run is certified)."""
    out = []
    for rec in report.get("instances", []):
        plan = rec.get("plans", {}).get("float")
        if plan and plan.get("status") not in ("ok", None):
            out.append((f"{rec['name']}: plan (float)", plan.get("status"), plan.get("error") or plan.get("message", "")))
        fc = rec.get("float_certificate")
        if fc and fc.get("status") == "needs the exact kernel":  # tight: no margin for the float planner
            out.append((f"{rec['name']}: float plan, certified exactly", fc.get("status"), fc.get("message", "")))
        elif fc and fc.get("status") not in ("certified", None):
            out.append((f"{rec['name']}: float plan, certified exactly", fc.get("status"), float_violations(fc)))
        fr = rec.get("float_recheck")
        if fr and fr.get("disagreements"):
            by = ", ".join(f"{k} {v}" for k, v in (fr.get("by_decision") or {}).items())
            out.append((f"{rec['name']}: float trace, re-checked exactly", "disagrees",
                        f"{fr['disagreements']} decisions ({by})"))
    return out


def lemma_rows(report: dict) -> list:
    rows = [["lemma", "status", "method", "seconds", "sharp constant"]]
    for rec in report.get("lemmas", []):
        method = str(rec.get("method") or rec.get("message") or "—")
        if rec.get("cross_checked"):
            method += " (every case by two engines)"
        rows.append([str(rec.get("lemma")), str(rec.get("status")), method, f"{float(rec.get('seconds') or 0):.2f}",
                     sharp_text(rec.get("sharp")) or "—"])
    return rows


def claim_rows(report: dict) -> list:
    rows = [["claim", "statement", "verdict", "how", "evidence", "trusted base"]]
    for c in report.get("claims", []):
        rows.append([c["claim"], c["statement"], c["verdict"], c["how"], c["evidence"], c.get("trusted", "—")])
    return rows


def search_lines(report: dict) -> list:
    s = report.get("search") or {}
    if not s or s.get("status") == "skipped":
        return ["Not run."]
    if s.get("status") in ("not available", "error"):
        return [f"{s['status']}: {s.get('message', '')}"]
    lines = [f"Target `{s.get('target')}` with seed {s.get('seed')}: examined {s.get('examined')} instances "
             f"(budget {s.get('max_examples')} examples), {s.get('found', 0)} counterexamples found."]
    if s.get("closest_margin") is not None:
        lines.append(f"Closest approach to a violation among them (the margin the search minimises): "
                     f"{s['closest_margin']:.6g} (a counterexample has a margin below 0; 0 is touching, which is "
                     "allowed).")
    for ce in s.get("counterexamples", []):
        lines.append(f"- counterexample: {ce if not isinstance(ce, dict) else ce.get('path') or ce.get('margin') or ce}")
    return lines


def _md_table(rows: list) -> str:
    def cell(x):
        return str(x).replace("|", "\\|").replace("\n", " ")

    out = ["| " + " | ".join(cell(c) for c in rows[0]) + " |", "|" + "---|" * len(rows[0])]
    out += ["| " + " | ".join(cell(c) for c in r) + " |" for r in rows[1:]]
    return "\n".join(out)


def verdict_line(report: dict) -> str:
    return "CERTIFIED" if report.get("certified") else "NOT CERTIFIED"


def render_markdown(report: dict, figs: list) -> str:
    parts = [f"# {report.get('title', 'amapf-verify report')} — {verdict_line(report)}", ""]
    parts.append("Everything below is decided in exact arithmetic unless a column says float; timings are wall-clock "
                 "seconds of this run. Machine-readable: `report.json`.")
    problems = stage_problems(report)
    if problems:
        parts += ["", "## What did not pass", ""]
        parts += [f"- **{w}**: {s}" + (f" — {m}" if m else "") for w, s, m in problems]
    info = informative_problems(report)
    if info:
        parts += ["", "## The float-kernel run (informative, not part of the verdict)", ""]
        parts += [f"- **{w}**: {s}" + (f" — {m}" if m else "") for w, s, m in info]
    if report.get("claims"):
        parts += ["", "## Claims of the paper", "", _md_table(claim_rows(report))]
    if report.get("instances"):
        parts += ["", "## Instances (relaxed algorithm, exact kernel)", "", _md_table(instance_rows(report)), "",
                  "Kernel disagreements: decisions of the float-kernel run that the exact re-check overturns. "
                  "min agent gap / min clearance: as the certifier reports them, exact text and float."]
    if len(schedule_rows(report)) > 1:
        parts += ["", "## Concurrent schedules", "", _md_table(schedule_rows(report)), "", SCHEDULE_NOTE]
        if report.get("animation"):
            parts += ["", f"Animation of {report['animation']['instance']}: `{report['animation']['file']}`."]
    if report.get("lemmas"):
        parts += ["", "## Lemma proofs", "", _md_table(lemma_rows(report))]
    if report.get("search") or report.get("instances"):
        parts += ["", "## Adversarial search", ""] + search_lines(report)
    if report.get("results"):
        parts += ["", "## Stored results", "", _md_table(result_rows(report))]
    if figs:
        parts += ["", "## Figures", ""]
        for fname, title, caption, _ in figs:
            parts += [f"### {title}", "", f"![{title}]({fname})", "", caption, ""]
    parts += ["", "## Versions", "", ", ".join(f"{k} {v}" for k, v in report.get("versions", {}).items())]
    return "\n".join(parts).rstrip() + "\n"


def result_rows(report: dict) -> list:
    rows = [["file", "kind", "status", "detail"]]
    for item in report.get("results", []):
        rows.append([item.get("file", ""), item.get("kind", ""), item.get("status", ""), item.get("detail", "")])
    return rows


# ----- HTML ----------------------------------------------------------------------------------------------------
CSS = """
body{font-family:-apple-system,Segoe UI,Helvetica,Arial,sans-serif;margin:24px auto;max-width:1180px;color:#222;
line-height:1.4;padding:0 16px}
h1{font-size:1.6em}h2{border-bottom:1px solid #ddd;padding-bottom:4px;margin-top:1.8em}
table{border-collapse:collapse;margin:8px 0;font-size:.86em;width:100%}
th,td{border:1px solid #d0d0d0;padding:4px 6px;vertical-align:top;text-align:left}
td.x{overflow-wrap:anywhere;min-width:9em}td.nw{white-space:nowrap}
th{background:#f2f2f2}tr:nth-child(even) td{background:#fafafa}
td.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
.badge{display:inline-block;padding:2px 10px;border-radius:10px;color:#fff;font-weight:600}
.ok{background:#2e7d32}.warn{background:#b26a00}.bad{background:#c62828}
td.v-ok{color:#1b5e20;font-weight:600}td.v-warn{color:#8a5300;font-weight:600}td.v-bad{color:#b71c1c;font-weight:700}
figure{margin:18px 0}figure img{max-width:100%;border:1px solid #e0e0e0}figcaption{font-size:.88em;color:#444}
code{background:#f4f4f4;padding:0 3px}.small{font-size:.85em;color:#555}
"""


def _html_table(rows: list, verdict_col: "int | None" = None, numeric=(), exact_cols=(), nowrap=()) -> str:
    e = html.escape
    out = ["<table><thead><tr>" + "".join(f"<th>{e(str(c))}</th>" for c in rows[0]) + "</tr></thead><tbody>"]
    for r in rows[1:]:
        cells = []
        for i, c in enumerate(r):
            cls = []
            if i == verdict_col:
                cls.append("v-" + VERDICT_CLASS.get(str(c), "warn"))
            if i in numeric:
                cls.append("num")
            if i in exact_cols:
                cls.append("x")  # long exact expressions may break anywhere; words elsewhere never do
            if i in nowrap or i == verdict_col:
                cls.append("nw")
            attr = f' class="{" ".join(cls)}"' if cls else ""
            cells.append(f"<td{attr}>{e(str(c))}</td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</tbody></table>")
    return "\n".join(out)


def render_html(report: dict, figs: list, pngs: dict) -> str:
    e = html.escape
    ok = report.get("certified")
    parts = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
             f"<title>{e(report.get('title', 'amapf-verify report'))}</title>", f"<style>{CSS}</style></head><body>",
             f"<h1>{e(report.get('title', 'amapf-verify report'))} "
             f"<span class=\"badge {'ok' if ok else 'bad'}\">{verdict_line(report)}</span></h1>",
             "<p class=\"small\">Every verdict is decided in exact arithmetic (floats are shown for reading only). "
             "Machine-readable: <code>report.json</code>; the figures are also PNG files beside this page.</p>"]
    for title, problems in (("What did not pass", stage_problems(report)),
                            ("The float-kernel run (informative, not part of the verdict)",
                             informative_problems(report))):
        if problems:
            parts.append(f"<h2>{title}</h2><ul>")
            parts += [f"<li><b>{e(str(w))}</b>: {e(str(s))}" + (f" — {e(str(m))}" if m else "") + "</li>"
                      for w, s, m in problems]
            parts.append("</ul>")
    if report.get("claims"):
        parts += ["<h2>Claims of the paper</h2>", _html_table(claim_rows(report), verdict_col=2, nowrap=(0,))]
    if report.get("instances"):
        parts += ["<h2>Instances (relaxed algorithm, exact kernel)</h2>",
                  _html_table(instance_rows(report), numeric=(1, 2, 5, 6, 7, 8), exact_cols=(9, 10, 11),
                               nowrap=(0, 3, 4, 12)),
                  "<p class=\"small\">Kernel disagreements: decisions of the float-kernel run overturned by the exact "
                  "re-check. Gaps and clearances as the certifier reports them: exact text (≈ float).</p>"]
    if len(schedule_rows(report)) > 1:
        parts += ["<h2>Concurrent schedules</h2>", _html_table(schedule_rows(report), numeric=(1, 2, 3, 4, 5, 6, 8)),
                  f"<p class=\"small\">{e(SCHEDULE_NOTE)}</p>"]
        if report.get("animation"):
            parts.append(f"<p>Animation of {e(report['animation']['instance'])}: "
                         f"<a href=\"{e(report['animation']['file'])}\">{e(report['animation']['file'])}</a>.</p>")
    if report.get("lemmas"):
        parts += ["<h2>Lemma proofs</h2>", _html_table(lemma_rows(report), numeric=(3,), nowrap=(0, 1))]
    if report.get("search") or report.get("instances"):
        parts.append("<h2>Adversarial search</h2>")
        parts += [f"<p>{e(line)}</p>" for line in search_lines(report)]
    if report.get("results"):
        parts += ["<h2>Stored results</h2>", _html_table(result_rows(report))]
    if figs:
        parts.append("<h2>Figures</h2>")
        for fname, title, caption, _ in figs:
            data = base64.b64encode(pngs[fname]).decode("ascii")
            parts.append(f"<figure><img alt=\"{e(title)}\" src=\"data:image/png;base64,{data}\">"
                         f"<figcaption><b>{e(title)}</b> ({e(fname)}). {e(caption)}</figcaption></figure>")
    parts.append("<h2>Versions</h2><p class=\"small\">" +
                 e(", ".join(f"{k} {v}" for k, v in report.get("versions", {}).items())) + "</p>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"


# ----- the folder ----------------------------------------------------------------------------------------------
def _write_animation(report: dict, artifacts: dict, out: Path) -> None:
    """One animation (GIF) of a timed plan: the instance with the most moves (ties: the first in the report)."""
    best = None
    for rec in report.get("instances", []):
        art = artifacts.get(rec["name"])
        timed = getattr(art, "timed_plan", None) if art is not None else None
        if timed is not None and (best is None or len(timed.moves) > len(best[1].timed_plan.moves)):
            best = (rec, art)
    if best is None:
        report.pop("animation", None)
        return
    rec, art = best
    fname = f"animation-{safe_name(rec['name'])}.gif"
    animate(art.instance, art.timed_plan, out / fname, certificate=art.certificates.get("timed"), frames=30,
            fps=10, title=f"{rec['name']}: concurrent schedule")
    report["animation"] = {"file": fname, "instance": rec["name"], "frames": 30}



def write_report(report: dict, artifacts: dict, out: "str | Path", extra_counterexamples: "list | None" = None) -> dict:
    """Write the whole report folder; returns ``{"json", "md", "html", "figures"}`` paths."""
    from .claims import claims

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    if report.get("instances") or report.get("lemmas"):
        report["claims"] = claims(report)  # always from the model itself, so the table cannot drift from the data
    else:
        report.pop("claims", None)  # stored certificates alone say nothing about the paper's claims
    write_artifacts(report, artifacts, out)
    figs = make_figures(report, artifacts, lemma_counterexamples(report) + list(extra_counterexamples or []))
    pngs = {}
    for fname, _, _, fig in figs:
        pngs[fname] = F.png_bytes(fig)
        write_atomic(out / fname, pngs[fname])
    report["figures"] = [{"file": f, "title": t, "caption": c} for f, t, c, _ in figs]
    _write_animation(report, artifacts, out)
    write_atomic(out / "report.json", dumps(report))
    write_atomic(out / "report.md", render_markdown(report, figs))
    write_atomic(out / "report.html", render_html(report, figs, pngs))
    return {"json": out / "report.json", "md": out / "report.md", "html": out / "report.html",
            "figures": [out / f for f, _, _, _ in figs]}

