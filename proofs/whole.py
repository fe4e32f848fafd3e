"""Whole statements: the negation of each polynomial lemma as one existential formula over the reals, no case split.

A lemma "hypotheses ⇒ dist(P, [X, Y]) ≥ d" is refuted by points where the hypotheses hold and, for some
t ∈ [0, 1], |P − (X + t(Y − X))|² < d².  Written with every point a pair of real variables (after the symmetries a
formula states in its own text) and t a further variable, the set of counterexamples is one formula ∃x̄ φ(x̄),
φ a quantifier-free conjunction/disjunction of polynomial inequalities.  z3 (nlsat) and cvc5 (cylindrical algebraic
coverings, ``--nl-cov``) are complete for this fragment: ``unsat`` proves the lemma with nothing of ours between
the statement and the solver; ``sat`` comes with a model, which is only believed after an exact check of the
original statement (``Lemma.check_counterexample``).

The formulas go to the solvers as SMT-LIB2 files (:mod:`proofs.smtlib`, :func:`smt2_text`); ``prove`` runs the
same bytes that ``prove --export-smt2`` writes and ``prove --replay`` re-runs (:mod:`proofs.replay`).

To add a lemma: write its builder (params → list of :class:`Formula`) and its model lift, and :func:`register`
one :class:`WholeStatement` under the lemma's name.  Export, replay and the trusted-base table pick it up.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import sympy as sp

from . import smtlib
from .lemmas import value_text


def _S(name: str):
    return sp.Symbol(name, real=True)


def _sq(p):
    return sp.expand(p[0] ** 2 + p[1] ** 2)


def _sub(p, q):
    return (p[0] - q[0], p[1] - q[1])


def _on(X, Y, t):
    """The point X + t(Y − X) of segment [X, Y] at parameter t."""
    return (X[0] + t * (Y[0] - X[0]), X[1] + t * (Y[1] - X[1]))


def _unit(t):
    return [t >= 0, t <= 1]


@dataclass(frozen=True)
class Formula:
    """One existential formula: its free variables are existentially quantified (SMT-LIB ``declare-const``)."""
    name: str  # file stem: "<lemma>" or "<lemma>.<part>"
    words: str  # what a model of the formula is, in words
    symmetries: str  # the symmetries used to fix points (each preserves every hypothesis and the conclusion)
    variables: tuple[str, ...]
    body: object  # sympy Boolean
    points: Callable[[dict], dict] | None = None  # model (exact rationals) -> the lemma's points

    def text(self) -> str:
        return smtlib.formula(self.body)


@dataclass(frozen=True)
class WholeStatement:
    lemma: str  # key of proofs.lemmas.LEMMAS
    build: Callable[[dict], list]  # params -> [Formula]; the lemma holds iff every formula is unsat
    note: str = ""  # what the split into several formulas is (a disjunction of the conclusion's parts), if any
    #: False when the solvers are known not to decide it in a useful time (``hard`` says what was measured): ``prove``
    #: then runs it only when asked (``--whole-timeout``); it is still exported, with ``replay-with: none``
    run_by_default: bool = True
    hard: str = ""


WHOLE: dict[str, WholeStatement] = {}


def register(ws: WholeStatement) -> WholeStatement:
    WHOLE[ws.lemma] = ws
    return ws


# ----------------------------------------------------------------------------------------------------------------
# Lemma 1
# ----------------------------------------------------------------------------------------------------------------
def _lemma1(P):
    c, R, r = P["clearance"], P["reach"], P["radius"]
    a, b, h, t = (_S(n) for n in ("a", "b", "h", "t"))
    o, v, x = (0, 0), (a, h), (b, h)
    body = sp.And(h >= 0, _sq(_sub(v, o)) >= c**2, _sq(_sub(x, o)) >= r**2, _sq(_sub(v, x)) <= R**2, *_unit(t),
                  _sq(_sub(o, _on(v, x, t))) < r**2)
    return [Formula("lemma1", "points v, x with |v−o| ≥ clearance, |x−o| ≥ radius, |v−x| ≤ reach and a point "
                    "v + t(x−v), t ∈ [0,1], of [v,x] closer than radius to o",
                    "translation: o = (0,0); rotation about o: [v,x] horizontal, v = (a,h), x = (b,h); "
                    "reflection in the x-axis: h >= 0", ("a", "b", "h", "t"), body,
                    lambda m: {"o": (0, 0), "v": (m["a"], m["h"]), "x": (m["b"], m["h"])})]


register(WholeStatement("lemma1", _lemma1))


# ----------------------------------------------------------------------------------------------------------------
# Lemma 2
# ----------------------------------------------------------------------------------------------------------------
def _lemma2(P):
    ab, ac, sep, d = P["ab"], P["ac"], P["sep"], P["dist"]
    x, y, t = _S("x"), _S("y"), _S("t")
    A, B, C = (0, 0), (ab, 0), (x, y)
    body = sp.And(_sq(_sub(C, A)) >= ac**2, _sq(_sub(C, B)) >= sep**2, *_unit(t), _sq(_sub(C, _on(A, B, t))) < d**2)
    return [Formula("lemma2", "a point C with |AC| ≥ ac, |BC| ≥ sep and a point A + t(B−A), t ∈ [0,1], of [A,B] "
                    "closer than dist to C",
                    "rigid motion: A = (0,0), B = (ab,0)", ("x", "y", "t"), body,
                    lambda m: {"A": (0, 0), "B": (ab, 0), "C": (m["x"], m["y"])})]


register(WholeStatement("lemma2", _lemma2))


# ----------------------------------------------------------------------------------------------------------------
# Lemma 4
# ----------------------------------------------------------------------------------------------------------------
def _lemma4(P):
    ab, bc, sep, d = P["ab"], P["bc"], P["sep"], P["dist"]
    cx, cy, dx, dy, t = (_S(n) for n in ("cx", "cy", "dx", "dy", "t"))
    A, B, C, D = (0, 0), (ab, 0), (cx, cy), (dx, dy)
    hyp = [_sq(_sub(C, B)) <= bc**2, _sq(_sub(C, A)) >= sep**2, _sq(_sub(D, A)) >= sep**2,
           _sq(_sub(C, D)) >= sep**2, *_unit(t)]
    pts = lambda m: {"A": (0, 0), "B": (ab, 0), "C": (m["cx"], m["cy"]), "D": (m["dx"], m["dy"])}  # noqa: E731
    sym = "rigid motion: A = (0,0), B = (ab,0); reflection in the line AB: cy >= 0"
    names = ("cx", "cy", "dx", "dy", "t")
    return [Formula("lemma4.BC", "points C, D with |BC| ≤ bc, |AC|, |AD|, |CD| ≥ sep and a point B + t(C−B), "
                    "t ∈ [0,1], of [B,C] closer than dist to D", sym, names,
                    sp.And(*hyp, cy >= 0, _sq(_sub(D, _on(B, C, t))) < d**2), pts),
            Formula("lemma4.AB", "points C, D with |BC| ≤ bc, |AC|, |AD|, |CD| ≥ sep and a point A + t(B−A), "
                    "t ∈ [0,1], of [A,B] closer than dist to D", sym, names,
                    sp.And(*hyp, cy >= 0, _sq(_sub(D, _on(A, B, t))) < d**2), pts)]


register(WholeStatement("lemma4", _lemma4, note="the conclusion is a conjunction (dist to [B,C] and to [A,B]); "
                                                "its negation, a disjunction, is one formula per disjunct",
                        run_by_default=False,
                        hard="z3 and cvc5 give no answer within 300 s on either formula (bench/bench_smt2.py; "
                             "also with B = (0,0), C = (L,0) for [B,C]); the case split is the proof of record"))


# ----------------------------------------------------------------------------------------------------------------
# Theorem 5's lemmas
# ----------------------------------------------------------------------------------------------------------------
def _t5_key(P):
    sep, d = P["sep"], P["block"]
    L, x, y, u = (_S(n) for n in ("L", "x", "y", "u"))
    s, t, tp = (0, 0), (L, 0), (x, y)
    body = sp.And(L >= 0, _sq(_sub(t, s)) >= sep**2, _sq(_sub(tp, t)) >= sep**2, *_unit(u),
                  _sq(_sub(tp, _on(s, t, u))) < d**2, _sq(_sub(tp, s)) >= _sq(_sub(t, s)))
    return [Formula("t5_key", "points s, t, t′ with |st| ≥ sep, |tt′| ≥ sep, a point s + u(t−s), u ∈ [0,1], of [s,t] "
                    "closer than block to t′, and |st′| ≥ |st|",
                    "rigid motion: s = (0,0), t = (L,0) with L >= 0", ("L", "x", "y", "u"), body,
                    lambda m: {"s": (0, 0), "t": (m["L"], 0), "tp": (m["x"], m["y"])})]


def _t5_tangent(P):
    c, rho, R = P["clearance"], P["radius"], P["reach"]
    px, py, tx, ty = (_S(n) for n in ("px", "py", "tx", "ty"))
    o, p, t = (0, 0), (px, py), (tx, ty)
    tangent = sp.expand((tx - px) * px + (ty - py) * py)
    body = sp.And(_sq(_sub(t, o)) >= c**2, sp.Eq(_sq(_sub(p, o)), rho**2), sp.Eq(tangent, 0),
                  _sq(_sub(t, p)) < R**2)
    return [Formula("t5_tangent", "points p, t with |t−o| ≥ clearance, |p−o| = radius, (t−p)·(p−o) = 0 and "
                    "|t−p| < reach", "translation: o = (0,0)", ("px", "py", "tx", "ty"), body,
                    lambda m: {"o": (0, 0), "p": (m["px"], m["py"]), "t": (m["tx"], m["ty"])})]


def _t5_entry(P):
    sep, d = P["sep"], P["block"]
    ax, ay, tx, ty = (_S(n) for n in ("ax", "ay", "tx", "ty"))
    tp, x0, t = (0, 0), (ax, ay), (tx, ty)
    enters = sp.expand((tx - ax) * (0 - ax) + (ty - ay) * (0 - ay))
    body = sp.And(sp.Eq(_sq(_sub(x0, tp)), d**2), _sq(_sub(t, tp)) >= sep**2, enters > 0, _sq(_sub(t, x0)) <= d**2)
    return [Formula("t5_entry", "points x0, t with |x0−t′| = block, |t−t′| ≥ sep, (t−x0)·(t′−x0) > 0 and "
                    "|t−x0| ≤ block", "translation: t′ = (0,0)", ("ax", "ay", "tx", "ty"), body,
                    lambda m: {"tp": (0, 0), "x0": (m["ax"], m["ay"]), "t": (m["tx"], m["ty"])})]


register(WholeStatement("t5_key", _t5_key))
register(WholeStatement("t5_tangent", _t5_tangent))
register(WholeStatement("t5_entry", _t5_entry))


# ----------------------------------------------------------------------------------------------------------------
# the SMT-LIB2 file
# ----------------------------------------------------------------------------------------------------------------
def smt2_text(f: Formula, *, lemma, params: dict, expected: str, claim: str, solvers: dict, extra: str = "") -> str:
    """The standalone SMT-LIB2 file of one formula, with its statement, parameters, expected answer and the
    solver command lines in comments.  Deterministic: the same formula gives the same bytes."""
    body, pins = smtlib.pin_constants(f.body)
    par = ", ".join(f"{k} = {value_text(sp.sympify(v))}" for k, v in params.items())
    head = [
        f"amapf-verify whole statement {f.name}",
        f"lemma: {lemma.name} ({lemma.title}): {lemma.statement}",
        f"parameters: {par}",
        f"claim: {claim}",
        "",
        "This file is the NEGATION of the statement: a model is a counterexample.",
        f"A model is: {f.words}.",
        f"Symmetries used (each preserves every hypothesis and the conclusion): {f.symmetries}.",
    ]
    if extra:
        head += extra.splitlines()
    head += [
        "",
        f"expected: {expected}",
        "(unsat = the statement holds for these parameters; sat = a counterexample exists)",
        "solvers:",
    ]
    head += [f"  {name}: {cmd}" for name, cmd in solvers.items()]
    lines = [smtlib.comment("\n".join(head)), "(set-logic QF_NRA)"]
    lines += [f"(declare-const {v} Real)" for v in f.variables]
    for name, value, mp, lo, hi in pins:
        lines += [f"; {name} = {value}", f"(declare-const {name} Real)", f"(assert {mp})", f"(assert {lo})",
                  f"(assert {hi})"]
    lines += [f"(assert {smtlib.formula(body)})", "(check-sat)", "(exit)"]
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------------------------------------------
# the case split's cases as formulas (exported beside the whole statements: they depend on our reduction)
# ----------------------------------------------------------------------------------------------------------------
def _slug(text: str) -> str:
    import re

    return re.sub(r"[^A-Za-z0-9]+", "-", text).strip("-")


def case_formula(lemma, case, index: int) -> Formula:
    """One case of the hand reduction (:mod:`proofs.lemmas`) as a formula: the conjunction of its constraints."""
    body = sp.And(*[(c.expr > 0) if c.strict else (c.expr >= 0) for c in case.constraints])
    return Formula(f"{lemma.name}.case{index}-{_slug(case.name)}",
                   f"a point of case {case.name!r} of the case split ({case.note})",
                   "those of the reduction in proofs/lemmas.py (not a whole statement: a reader trusts that "
                   "the cases cover every counterexample" + ("" if case.exact else "; this case is a weakening") + ")",
                   case.variables, body)


# ----------------------------------------------------------------------------------------------------------------
# deciding formulas with the solver executables
# ----------------------------------------------------------------------------------------------------------------
def _sexp(text: str):
    """A tiny s-expression reader for solver model values (numbers, (/ p q), (- x))."""
    tokens = text.replace("(", " ( ").replace(")", " ) ").split()
    pos = 0

    def read():
        nonlocal pos
        tok = tokens[pos]
        pos += 1
        if tok == "(":
            out = []
            while tokens[pos] != ")":
                out.append(read())
            pos += 1
            return out
        return tok

    return read()


def _value(e):
    if isinstance(e, str):
        return sp.Rational(e.rstrip("?"))
    if e and e[0] == "/" and len(e) == 3:
        return _value(e[1]) / _value(e[2])
    if e and e[0] == "-" and len(e) == 2:
        return -_value(e[1])
    raise ValueError(f"not a rational model value: {e}")


def parse_model(output: str, variables) -> dict:
    """``{name: exact rational text}`` from a ``(get-model)`` answer (z3 with pp.decimal gives decimal
    approximations of algebraic values, marked ``?``: the exact check of the original statement decides)."""
    import re

    out = {}
    for name in variables:
        m = re.search(r"\(define-fun\s+" + re.escape(name) + r"\s+\(\)\s+Real\s+", output)
        if not m:
            continue
        depth, i = 0, m.end()
        start = i
        while i < len(output):
            ch = output[i]
            depth += ch == "("
            depth -= ch == ")"
            if depth < 0 or (depth == 0 and ch in " \n" and i > start):
                break
            i += 1
        try:
            out[name] = str(_value(_sexp(output[start:i].strip())))
        except (ValueError, TypeError, IndexError):
            pass
    return out


def decide(formulas, lemma, params, solvers=("z3", "cvc5"), timeout: float = 20.0, pool=None,
           race: bool = True) -> dict:
    """Run every formula through the solver executables (:func:`proofs.replay.run_file`, one child process each).

    ``{"status": "unsat" | "sat" | "unknown", "formulas": [...], "counterexample": points | None}``: ``unsat`` when
    every formula is unsat for some solver and sat for none; ``sat`` when a model lifts to an exact counterexample
    of the original statement (checked by ``lemma.check_counterexample``); otherwise ``unknown``.  ``race``: the
    first definite answer on a formula stops the other solver (``race=False`` lets both finish, for an export
    whose files say which solvers decide them)."""
    import tempfile
    import threading
    from concurrent.futures import ThreadPoolExecutor
    from pathlib import Path

    from .replay import SolverMissing, run_file, solver_command

    own = pool is None
    pool = pool or ThreadPoolExecutor(max_workers=2)
    commands, missing = {}, {}
    for s in solvers:
        try:
            commands[s] = solver_command(s)[0]
        except SolverMissing as exc:
            missing[s] = str(exc)
    rows, counterexample = [], None
    with tempfile.TemporaryDirectory(prefix="amapf-whole-") as tmp:
        futs = []
        for f in formulas:
            path = Path(tmp) / f"{f.name}.smt2"
            path.write_text(smt2_text(f, lemma=lemma, params=params, expected="?", claim="-", solvers={}))
            done = threading.Event()  # the first definite answer stops the other solver on this formula

            def one(s, path=path, done=done):
                r = run_file(path, s, timeout, commands[s], cancel=done)
                if race and r["answer"] in ("sat", "unsat"):
                    done.set()
                return r

            futs.append((f, path, {s: pool.submit(one, s) for s in commands}))
        for f, path, fs in futs:
            answers = {s: fu.result() for s, fu in fs.items()}
            row = {"formula": f.name, "answers": {s: {k: r[k] for k in ("answer", "seconds", "reason") if k in r}
                                                   for s, r in answers.items()}}
            row["answers"].update({s: {"answer": "unknown", "reason": why} for s, why in missing.items()})
            if counterexample is None and f.points is not None and any(r["answer"] == "sat" for r in answers.values()):
                counterexample = _model_counterexample(f, path, lemma, params, timeout)
                row["model_checked"] = counterexample is not None
            rows.append(row)
    if own:
        pool.shutdown()
    got = [{a["answer"] for a in r["answers"].values()} for r in rows]
    if counterexample is not None:
        status = "sat"
    elif rows and all("unsat" in g and "sat" not in g for g in got):
        status = "unsat"
    else:
        status = "unknown"
    return {"status": status, "formulas": rows, "counterexample": counterexample, "timeout": timeout}


def _model_counterexample(f: Formula, path, lemma, params, timeout):
    """z3's model of a sat formula, lifted to the lemma's points and checked exactly; None if it does not check."""
    from .replay import run_file, z3_command

    text = path.read_text().replace("(check-sat)", "(set-option :pp.decimal true)\n(set-option :pp.decimal_precision 40)"
                                    "\n(check-sat)\n(get-model)")
    mpath = path.with_name(path.stem + ".model.smt2")
    mpath.write_text("(set-option :produce-models true)\n" + text)
    r = run_file(mpath, "z3", timeout, z3_command())
    if r["answer"] != "sat":
        return None
    model = parse_model(r["output"], f.variables)
    if set(model) != set(f.variables):
        return None
    q = {k: sp.Rational(v) for k, v in model.items()}
    pts = {k: (str(sp.sympify(x)), str(sp.sympify(y))) for k, (x, y) in f.points(q).items()}
    ok, _ = lemma.check_counterexample(params, pts)
    return pts if ok else None


# ----------------------------------------------------------------------------------------------------------------
# export: one standalone file per formula
# ----------------------------------------------------------------------------------------------------------------
SOLVER_LINES = {"z3": "z3 -smt2 FILE   (the z3-solver wheel installs .venv/bin/z3; nlsat is z3's QF_NRA default)",
                "cvc5": "cvc5 --nl-cov FILE   (cylindrical algebraic coverings; the cvc5 wheel has no executable: "
                        "python3 cvc5_smtlib.py --nl-cov FILE)"}


def claim_text(lemma_name: str, params: dict) -> str:
    return f"{lemma_name}(" + ", ".join(f"{k}={value_text(sp.sympify(v))}" for k, v in sorted(params.items())) + ")"


def _expected(status: str) -> str:
    return {"certified": "unsat", "refuted": "sat"}.get(status, "unknown")


def export(folder, runs) -> list:
    """Write the formulas of ``runs`` — ``[(lemma, params, result, part_of | None)]`` from ``prove`` — into
    ``folder``: every whole-statement formula, and for a certified lemma every case of its case split, each a
    standalone SMT-LIB2 file (:func:`smt2_text`); plus ``cvc5_smtlib.py`` (:data:`proofs.replay.CVC5_FRONTEND`).
    A file's ``replay-with`` line names the solvers that gave the expected answer when it was written (none: not
    decided within the budget; the other proof of the claim is the one of record).  Returns the file names."""
    from amapf_verify.outputs import make_output_dir, write_atomic

    from .replay import CVC5_FRONTEND

    out = make_output_dir(folder)
    claims: dict = {}
    for lemma, params, result, part_of in runs:  # one claim once, with every chain it is part of
        entry = claims.setdefault(claim_text(lemma.name, params), [lemma, params, result, []])
        if part_of and part_of not in entry[3]:
            entry[3].append(part_of)
    names = []
    for k, (claim, (lemma, params, result, parts)) in enumerate(claims.items()):
        expected = _expected(result.get("status"))
        files = []
        if lemma.name in WHOLE:
            answers = {r["formula"]: r["answers"] for r in (result.get("whole") or {}).get("formulas", [])}
            for f in WHOLE[lemma.name].build(params):
                by = [s for s, a in answers.get(f.name, {}).items() if a.get("answer") == expected]
                files.append((f, "whole statement", by, WHOLE[lemma.name].note))
        if result.get("status") == "certified":
            for i, (case, cr) in enumerate(zip(lemma.build(params), result.get("cases") or [])):
                # z3 only: the case engine ran z3 through its API (the executable answers alike); cvc5's answer came
                # through its API with default options, not through this file with --nl-cov
                by = ["z3"] if "z3" in (cr.get("proved_by") or []) else []
                files.append((case_formula(lemma, case, i), "case split (reduction in proofs/lemmas.py)", by, ""))
        for f, proof, by, note in files:
            extra = [f"proof: {proof}"] + ([f"part-of: {'; '.join(parts)}"] if parts else []) + ([note] if note else [])
            extra.append("replay-with: " + (" ".join(sorted(by)) or "none (undecided within the budget when "
                                                                    "exported; not replayed by default)"))
            name = f"{k:02d}-{f.name}.smt2"
            write_atomic(out / name, smt2_text(f, lemma=lemma, params=params, expected=expected, claim=claim,
                                               solvers=SOLVER_LINES, extra="\n".join(extra)))
            names.append(name)
    write_atomic(out / "cvc5_smtlib.py", CVC5_FRONTEND)
    return names
