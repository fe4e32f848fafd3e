"""Run the engines on a lemma's cases and combine their answers into a sound verdict.

certified — every case proved empty by at least one engine (B&B/symbolic, z3, cvc5); refuted — an exact
counterexample of the *original* statement was verified by exact substitution (exact kernel); unknown otherwise.
A counterexample candidate (SMT model or numeric search) is never believed before that exact check.
"""

from __future__ import annotations

import random
import time
from concurrent.futures import ThreadPoolExecutor

import sympy as sp

from .bnb import run_bnb
from .lemmas import LEMMAS, Lemma, value_text
from .smt import solve_case

#: per solver call on a whole-statement formula, in seconds (docs/proofs.md has the times measured)
WHOLE_TIMEOUT = 10.0


def _rational(text):
    try:
        return sp.Rational(text)
    except (TypeError, ValueError):
        return None


def exact_point_in_case(case, model: dict) -> bool:
    """All constraints of the case hold at the rational model (exact substitution)."""
    subs = {sp.Symbol(v, real=True): model[v] for v in case.variables}
    for c in case.constraints:
        val = sp.simplify(c.expr.subs(subs))
        try:  # a pre-filter only: the verdict comes from the exact kernel check of the original statement
            ok = bool((val > 0) if c.strict else (val >= 0))
        except TypeError:
            return False
        if not ok:
            return False
    return True


def try_counterexample(lemma: Lemma, params, case, model_text: dict):
    """Exact counterexample (points as exact strings) from a model, or None."""
    if not case.exact or case.lift is None or model_text is None:
        return None
    model = {}
    for v in case.variables:
        q = _rational(model_text.get(v)) if model_text.get(v) is not None else None
        if q is None:
            return None
        model[v] = q
    if not exact_point_in_case(case, model):
        return None
    pts = {k: (str(sp.sympify(x)), str(sp.sympify(y))) for k, (x, y) in case.lift(model).items()}
    ok, _ = lemma.check_counterexample(params, pts)
    return pts if ok else None


def numeric_search(lemma, params, case, seeds=(), tries: int = 40, rng_seed: int = 0):
    """Float search for a point deep inside the case, then rationalised and verified exactly.  Floats only propose."""
    import numpy as np
    from scipy.optimize import minimize

    if not case.exact:
        return None
    syms = case.symbols
    fs = [sp.lambdify(syms, c.expr, "math") for c in case.constraints]
    lo = np.array([float(case.box[v][0]) for v in case.variables])
    hi = np.array([float(case.box[v][1]) for v in case.variables])

    def margin(z):
        z = np.clip(z, lo, hi)
        return min(f(*z) for f in fs)

    rnd = random.Random(rng_seed)
    starts = [np.array(s, dtype=float) for s in seeds]
    starts.append((lo + hi) / 2)
    starts += [lo + (hi - lo) * np.array([rnd.random() for _ in syms]) for _ in range(tries)]
    for z0 in starts:
        r = minimize(lambda z: -margin(z), z0, method="Nelder-Mead", options={"xatol": 1e-13, "fatol": 1e-15,
                                                                             "maxiter": 4000})
        if -r.fun <= 0:
            continue
        z = np.clip(r.x, lo, hi)
        for den in (10**3, 10**6, 10**9, 10**12, 10**15):
            model = {v: str(sp.Rational(round(float(x) * den), den)) for v, x in zip(case.variables, z)}
            pts = try_counterexample(lemma, params, case, model)
            if pts is not None:
                return pts
    return None


def prove(lemma: Lemma, params: dict, engines=("bnb", "z3", "cvc5"), timeout: float = 30.0,
          search: bool = True, pool: ThreadPoolExecutor | None = None, bnb_time: float = 5.0,
          whole: bool = True, whole_timeout: float = WHOLE_TIMEOUT, whole_forced: bool = False,
          race: bool = True) -> dict:
    """The lemma at ``params``: the case split (B&B, z3, cvc5 per case) and, when the lemma has a whole-statement
    formula (:mod:`proofs.whole`) and ``whole``, that formula through the z3 and cvc5 executables
    (``whole_timeout`` per solver call; a formula registered ``run_by_default=False`` only with ``whole_forced``;
    ``race``: the first solver to decide a formula stops the other).
    Either proof suffices; ``trusted_base`` says what each one rests on."""
    from .whole import WHOLE, decide

    t0 = time.perf_counter()
    cases = lemma.build(params)
    own_pool = pool is None
    pool = pool or ThreadPoolExecutor(max_workers=2)
    solvers = tuple(e for e in engines if e in ("z3", "cvc5"))
    whole_fut = whole_exec = None
    if whole and solvers and lemma.name in WHOLE and (WHOLE[lemma.name].run_by_default or whole_forced):
        formulas = WHOLE[lemma.name].build(params)
        whole_exec = ThreadPoolExecutor(max_workers=1)  # decide() waits on its solver jobs in `pool`
        whole_fut = whole_exec.submit(decide, formulas, lemma, params, solvers, min(whole_timeout, timeout), pool,
                                      race)
    futs = {}
    for i, c in enumerate(cases):
        for e in engines:
            if e in ("z3", "cvc5"):
                futs[(i, e)] = pool.submit(solve_case, c, e, timeout)
    results = []
    counterexample = None
    for i, c in enumerate(cases):
        per = {e: futs[(i, e)].result() for e in engines if (i, e) in futs}
        if counterexample is None:
            for e, r in per.items():
                if r["status"] == "sat":
                    counterexample = try_counterexample(lemma, params, c, r.get("model"))
                    if counterexample is not None:
                        break
        refuted_here = counterexample is not None and any(r["status"] == "sat" for r in per.values())
        if "bnb" in engines and not refuted_here:  # no point bisecting a case with a verified counterexample
            per["bnb"] = run_bnb(c, time_limit=min(timeout, bnb_time))
        results.append(per)
    whole_res = whole_fut.result() if whole_fut is not None else None
    if whole_exec is not None:
        whole_exec.shutdown()
    if own_pool:
        pool.shutdown()
    case_reports = []
    all_cert = True
    for i, (c, per) in enumerate(zip(cases, results)):
        proved = [e for e, r in per.items() if r["status"] in ("certified", "unsat")]
        sat = [e for e, r in per.items() if r["status"] == "sat"]
        if not proved:
            all_cert = False
        case_reports.append({"case": c.name, "exact": c.exact, "proved_by": proved, "sat_by": sat, "engines": per})
    if not all_cert and counterexample is None and search:
        for i, c in enumerate(cases):
            if not case_reports[i]["proved_by"]:
                seeds = []
                for e in case_reports[i]["sat_by"]:
                    m = results[i][e].get("model") or {}
                    try:
                        seeds.append([float(sp.Rational(m[v])) for v in c.variables])
                    except (TypeError, ValueError, KeyError):
                        pass
                counterexample = numeric_search(lemma, params, c, seeds)
                if counterexample is not None:
                    break
    whole_unsat = whole_res is not None and whole_res["status"] == "unsat"
    if counterexample is None and whole_res is not None and whole_res["counterexample"] is not None:
        counterexample = whole_res["counterexample"]
    if (all_cert or whole_unsat) and counterexample is not None:  # both can't be right: a bug; report neither
        status = "unknown"
        method = "INCONSISTENT engines (bug): certified and refuted"
    elif all_cert or whole_unsat:
        status = "certified"
        parts = []
        if whole_unsat:
            parts.append("whole-statement SMT (" + ", ".join(
                s for s in solvers if all(r["answers"].get(s, {}).get("answer") == "unsat"
                                          for r in whole_res["formulas"])) + ")")
        if all_cert:
            parts.append("case split " + "+".join(sorted({e for cr in case_reports for e in cr["proved_by"]})))
        method = "; ".join(parts)
    elif counterexample is not None:
        status = "refuted"
        method = "exact counterexample"
    else:
        status = "unknown"
        method = "budget exhausted"
    out = {"lemma": lemma.name, "status": status, "method": method,
           "params": {k: value_text(v) for k, v in params.items()},
           "seconds": round(time.perf_counter() - t0, 3), "counterexample": counterexample, "cases": case_reports}
    if whole_res is not None:
        out["whole"] = whole_res
    out["trusted_base"] = trusted_base(out)
    return out


def trusted_base(result: dict) -> list:
    """Each independent proof of a certified lemma result: which engine, and what a reader must trust for it.

    ``[{"engine": ..., "trusts": [...]}]``, strongest (smallest trusted base) first; empty unless certified.  A
    refutation rests on the exact check of the original statement only (``proofs/lemmas.py`` ``check_counterexample``
    and the exact kernel)."""
    if result.get("status") == "refuted":
        return [{"engine": "exact counterexample",
                 "trusts": ["the exact check of the original statement (proofs/lemmas.py, exact kernel)"]}]
    if result.get("status") != "certified":
        return []
    out = []
    whole = result.get("whole") or {}
    if whole.get("status") == "unsat":
        for s in ("z3", "cvc5"):
            if all(r["answers"].get(s, {}).get("answer") == "unsat" for r in whole["formulas"]):
                out.append({"engine": f"whole-statement SMT ({s})",
                            "trusts": [f"{s}", "the formula's encoding of the statement (proofs/whole.py; "
                                              "each .smt2 file states it and its symmetries)"]})
    cases = result.get("cases") or []
    if cases and all(c.get("proved_by") for c in cases):
        reduction = "our reduction to cases (proofs/lemmas.py, proofs/theorem5.py)"
        for s in ("z3", "cvc5"):
            if all(s in c["proved_by"] for c in cases):
                out.append({"engine": f"case split, SMT ({s})", "trusts": [s, reduction]})
        if all("bnb" in c["proved_by"] for c in cases):
            out.append({"engine": "case split, B&B with a replayable certificate",
                        "trusts": [reduction, "our certificate checker (proofs/certificate.py, proofs/rational_interval.py; "
                                              "sympy for a symbolic concave certificate)",
                                   "z3 for the outer boxes (proofs/smt.py box_justified)"]})
        if not out or all(not o["engine"].startswith("case split") for o in out):
            out.append({"engine": "case split, engines per case", "trusts": [reduction, "every engine named per case"]})
    return out


def cross_checked(res: dict) -> bool:
    """Every case proved by ≥ 2 engines (where a second one answered)."""
    return all(len(c["proved_by"]) >= 2 for c in res["cases"])


def sharpness(lemma: Lemma, params: dict, name: str, lo=None, hi=None, steps: int = 14, timeout: float = 10.0,
              engines=("bnb", "z3", "cvc5")) -> dict:
    """Bisect parameter ``name`` between a refuted (lo) and a certified (hi) value; identify a closed form."""
    t0 = time.perf_counter()
    P = dict(params)

    def verdict(v):
        P[name] = v
        return prove(lemma, P, engines=engines, timeout=timeout, bnb_time=1.0, whole=False)  # a bracket search

    hi = params[name] if hi is None else hi
    lo = sp.Integer(1) if lo is None else lo
    rh, rl = verdict(hi), verdict(lo)
    if rh["status"] != "certified" or rl["status"] != "refuted":
        return {"param": name, "status": "no bracket", "lo": value_text(lo), "lo_status": rl["status"],
                "hi": value_text(hi), "hi_status": rh["status"]}
    lo_ce = rl["counterexample"]
    lo_q = sp.Rational(sp.floor(sp.sympify(lo) * 2**20), 2**20)
    if verdict(lo_q)["status"] == "refuted":
        lo = lo_q
    unknown_at = []
    for _ in range(steps):
        mid = sp.Rational(sp.floor((sp.sympify(lo) + sp.sympify(hi)) / 2 * 2**30), 2**30)
        r = verdict(mid)
        if r["status"] == "certified":
            hi = mid
        elif r["status"] == "refuted":
            lo, lo_ce = mid, r["counterexample"]
        else:
            unknown_at.append(value_text(mid))
            break
    out = {"param": name, "status": "bracketed", "refuted_at": value_text(lo), "certified_at": value_text(hi),
           "interval": [float(lo), float(hi)], "counterexample_at_refuted": lo_ce, "unknown_at": unknown_at,
           "paper_value": value_text(params[name])}
    # identify the sharp value: the simplest p/q·√k inside the bracket that is certified while a rational just
    # below it is refuted (the bracket's float midpoint only orders the candidates; verdicts are exact)
    for guess in _closed_forms(lo, hi)[:3]:
        g = verdict(guess)
        below = sp.Rational(sp.floor(guess * 10**6) - 1, 10**6)  # a rational just below the closed form
        b = verdict(below)
        out["closed_form"] = value_text(guess)
        out["closed_form_status"] = g["status"]
        out["just_below"] = {"value": value_text(below), "status": b["status"], "counterexample": b["counterexample"]}
        if g["status"] == "certified" and b["status"] == "refuted":
            break
    pv = params[name]
    out["paper_value_sharp"] = bool("closed_form" in out and out["closed_form_status"] == "certified"
                                    and out["just_below"]["status"] == "refuted"
                                    and sp.simplify(sp.sympify(out["closed_form"]) - pv) == 0)
    out["seconds"] = round(time.perf_counter() - t0, 3)
    return out


def _closed_forms(lo, hi):
    """Simple closed forms p/q·√k in (lo, hi], simplest first."""
    lo, hi = sp.sympify(lo), sp.sympify(hi)
    out = []
    for k in (1, 2, 3, 5, 6, 7, 10):
        for q in (1, 2, 3, 4):
            for p in range(1, 17):
                c = sp.Rational(p, q) * sp.sqrt(k)
                if bool(c > lo) and bool(c <= hi) and c not in out:
                    out.append(c)
    mid = (lo + hi) / 2
    return sorted(out, key=lambda c: (sp.count_ops(c), abs(float(c - mid))))


def get_lemma(name: str) -> Lemma:
    return LEMMAS[name]
