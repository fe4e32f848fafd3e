"""Certificate files and their small, separate checker (the de Bruijn criterion).

A certificate (JSON, ``amapf-verify-lemma-certificate/1``) records the lemma, parameters, the reduction text, and
per case: its variables, box, constraints (as text), the B&B proof tree or the symbolic certificate, and the SMT
answers (solver, version, time).  :func:`check_certificate` re-verifies it **without re-running any search**:
  * it rebuilds the cases from the statement and insists the recorded constraints and boxes are identical;
  * B&B: it replays the recorded tree — every leaf box must close by the recorded rule under exact rational
    interval arithmetic (its own ~20-line evaluator over sympy trees, shared only with :mod:`proofs.rational_interval`);
  * symbolic: it recomputes Φ = Σλg, checks Hessian ⪯ 0 and max Φ ≤ 0 with sympy;
  * a refutation: it substitutes the exact counterexample into the original statement (exact kernel).
SMT answers are recorded for information; the checker does not trust them (they carry no proof object).
The one exception is stated openly: that a case's outer box contains the whole case is re-checked with z3
(:func:`proofs.smt.box_justified`, linear-ish and instant) besides the docstring's hand argument.
"""

from __future__ import annotations

import json

import sympy as sp

from .bnb import certificate_expr, concave_max, _is_nonpositive
from .rational_interval import compile_expr, to_mpq
from .lemmas import LEMMAS, parse_value, value_text

FORMAT = "amapf-verify-lemma-certificate/1"


def make_certificate(lemma, params, result: dict) -> dict:
    cases = lemma.build(params)
    out_cases = []
    for c, cr in zip(cases, result["cases"]):
        b = cr["engines"].get("bnb", {})
        proof = None
        if b.get("status") == "certified":
            if b.get("method", "").startswith("symbolic"):
                proof = {"kind": "symbolic", "certificate": b["certificate"]}
            else:
                proof = {"kind": "bnb", "tree": "".join(t + " " for t in b["tree"]).strip(),
                         "box_check": b.get("box_check")}
        smt = {e: {k: r.get(k) for k in ("solver", "version", "status", "seconds")}
               for e, r in cr["engines"].items() if e in ("z3", "cvc5")}
        if proof is not None:
            proof["engine"] = "proofs.bnb (exact rational interval arithmetic)"
            proof["seconds"] = round(b.get("seconds", 0.0), 3)
            proof["boxes"] = b.get("boxes")
        out_cases.append({
            "case": c.name, "variables": list(c.variables), "exact": c.exact,
            "box": {v: [str(c.box[v][0]), str(c.box[v][1])] for v in c.variables},
            "constraints": [k.text() for k in c.constraints],
            "certificates": [{str(i): str(l) for i, l in cert.items()} for cert in c.certificates],
            "proof": proof, "smt": smt, "note": c.note,
        })
    import platform

    from .smt import versions

    return {"format": FORMAT, "lemma": lemma.name, "versions": {**versions(), "sympy": sp.__version__,
                                                                  "python": platform.python_version()}, "statement": lemma.statement,
            "params": {k: value_text(v) for k, v in params.items()}, "status": result["status"],
            "method": result["method"], "reduction": lemma.reduction, "seconds": result["seconds"],
            "counterexample": result.get("counterexample"), "cases": out_cases}


def _replay(case, tree: list[str]) -> tuple[bool, str]:
    fs = [compile_expr(k.expr) for k in case.constraints]
    ks = {}
    for j, cert in enumerate(case.certificates):
        try:
            ks[j] = compile_expr(certificate_expr(case, cert))
        except ValueError:
            pass
    names = case.variables
    box0 = {v: (to_mpq(case.box[v][0]), to_mpq(case.box[v][1])) for v in names}
    pos = 0
    stack = [box0]
    while stack:
        box = stack.pop()
        if pos >= len(tree):
            return False, "proof tree ends early"
        tok = tree[pos]
        pos += 1
        kind, idx = tok[0], int(tok[1:]) if tok[1:].isdigit() else -1
        if kind == "s" and not 0 <= idx < len(names):
            return False, f"bad split variable {tok!r}"
        if kind == "s":
            v = names[idx]
            lo, hi = box[v]
            mid = (lo + hi) / 2
            a, b = dict(box), dict(box)
            a[v], b[v] = (lo, mid), (mid, hi)
            stack.append(b)
            stack.append(a)
        elif kind == "c":
            h = fs[idx](box)[1]
            if not (h < 0 or (case.constraints[idx].strict and h <= 0)):
                return False, f"box {box} does not close by constraint {idx}"
        elif kind == "k":
            if idx not in ks or ks[idx](box)[1] > 0:
                return False, f"box {box} does not close by certificate {idx}"
        else:
            return False, f"bad token {tok!r}"
    if pos != len(tree):
        return False, "proof tree has extra tokens"
    return True, "ok"


def check_certificate(cert: dict) -> tuple[bool, list[str]]:
    """Re-verify a certificate; (ok, messages)."""
    msgs = []
    if cert.get("format") != FORMAT:
        return False, [f"not a {FORMAT} file"]
    lemma = LEMMAS.get(cert.get("lemma"))
    if lemma is None:
        return False, [f"unknown lemma {cert.get('lemma')!r}"]
    params = {k: parse_value(v) for k, v in cert["params"].items()}
    if set(params) != {p.name for p in lemma.params}:
        return False, ["parameter names do not match the lemma"]
    if cert["status"] == "refuted":
        ok, why = lemma.check_counterexample(params, cert["counterexample"])
        return ok, [f"counterexample: {why}"]
    if cert["status"] != "certified":
        return False, [f"status {cert['status']!r} certifies nothing"]
    cases = lemma.build(params)
    if len(cases) != len(cert["cases"]):
        return False, ["case list differs from the statement's"]
    ok_all = True
    for c, rec in zip(cases, cert["cases"]):
        if rec["case"] != c.name or rec["constraints"] != [k.text() for k in c.constraints] or rec["box"] != {
                v: [str(c.box[v][0]), str(c.box[v][1])] for v in c.variables}:
            return False, [f"case {c.name}: recorded constraints/box differ from the statement"]
        proof = rec.get("proof")
        if proof is None:
            ok_all = False
            msgs.append(f"case {c.name}: no checkable proof (SMT only: {sorted(rec.get('smt', {}))})")
            continue
        if proof["kind"] == "bnb":
            ok, why = _replay(c, proof["tree"].split())
            if ok:
                from .smt import box_justified

                ok, why2 = box_justified(c)
                why = f"{why}; {why2}"
        elif proof["kind"] == "symbolic":
            j = int(proof["certificate"])
            try:
                phi = certificate_expr(c, c.certificates[j])
                m = concave_max(phi, c.symbols)
                ok = m is not None and _is_nonpositive(m)
                why = f"concave certificate max = {m}"
            except (ValueError, IndexError) as exc:
                ok, why = False, str(exc)
        else:
            ok, why = False, f"unknown proof kind {proof['kind']!r}"
        msgs.append(f"case {c.name}: {'ok' if ok else 'FAILED'} ({proof['kind']}: {why})")
        ok_all = ok_all and ok
    return ok_all, msgs


def dump(cert: dict) -> str:
    return json.dumps(cert, indent=1, sort_keys=True)
