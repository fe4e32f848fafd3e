"""Engine (b): SMT for nonlinear real arithmetic (z3's nlsat, cvc5's coverings), one case per solver call.

``unsat`` proves the case empty; ``sat`` yields a model (a candidate counterexample, re-verified exactly before it
is believed); anything else is ``unknown``.  Each call runs in a child process (``python -m proofs.smt``) so a
solver that ignores its own time limit is stopped by the parent's hard timeout — and only that child is killed.
Irrational constants (a parameter whose square is irrational) become a fresh variable pinned by its minimal
polynomial and a rational isolating interval, so the encoding stays exact.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time


def _constants(exprs):
    import sympy as sp

    out = set()
    for e in exprs:
        for c in sp.expand(e).atoms(sp.Pow):
            if c.is_number and not c.is_Rational:
                out.add(c)
    return sorted(out, key=sp.sstr)


def _tree(e):
    """sympy polynomial -> prefix JSON tree (so the child needs no sympy)."""
    import sympy as sp

    if e.is_Symbol:
        return ["v", e.name]
    if e.is_Rational:
        return ["q", f"{e.p}/{e.q}"]
    if isinstance(e, sp.Add):
        return ["+"] + [_tree(a) for a in e.args]
    if isinstance(e, sp.Mul):
        return ["*"] + [_tree(a) for a in e.args]
    if isinstance(e, sp.Pow) and e.exp.is_Integer and e.exp > 0:
        return ["^", _tree(e.base), int(e.exp)]
    raise ValueError(f"cannot encode {e}")


def encode(case) -> dict:
    """JSON-able job: variables, constraints (prefix trees), irrational constants with minpoly + isolating interval."""
    import sympy as sp

    exprs = [sp.expand(c.expr) for c in case.constraints]
    consts = []
    subs = {}
    for i, c in enumerate(_constants(exprs)):
        k = sp.Symbol(f"_k{i}", real=True)
        mp = sp.minimal_polynomial(c, k)
        from .rational_interval import enclose

        lo, hi = enclose(c)
        consts.append({"name": k.name, "minpoly": _tree(sp.expand(mp)), "lo": str(lo), "hi": str(hi)})
        subs[c] = k
    cons = [{"expr": _tree(sp.expand(e.subs(subs))), "strict": c.strict} for e, c in zip(exprs, case.constraints)]
    return {"variables": list(case.variables), "constraints": cons, "constants": consts}


def _to_z3(t, V, z3):
    op = t[0]
    if op == "v":
        return V[t[1]]
    if op == "q":
        return z3.RealVal(t[1])
    if op == "+":
        return z3.Sum([_to_z3(a, V, z3) for a in t[1:]])
    if op == "*":
        return z3.Product([_to_z3(a, V, z3) for a in t[1:]])
    b = _to_z3(t[1], V, z3)
    out = b
    for _ in range(t[2] - 1):
        out = out * b
    return out


def _to_cvc5(t, V, tm, K):
    op = t[0]
    if op == "v":
        return V[t[1]]
    if op == "q":
        p, q = t[1].split("/")
        return tm.mkReal(p) if q == "1" else tm.mkReal(t[1])
    if op in "+*":
        args = [_to_cvc5(a, V, tm, K) for a in t[1:]]
        return args[0] if len(args) == 1 else tm.mkTerm(K.ADD if op == "+" else K.MULT, *args)
    b = _to_cvc5(t[1], V, tm, K)
    return b if t[2] == 1 else tm.mkTerm(K.MULT, *([b] * t[2]))


def _solve(job: dict, solver: str, timeout_ms: int) -> dict:
    names = job["variables"] + [c["name"] for c in job["constants"]]
    cons = [(c["expr"], c["strict"]) for c in job["constraints"]]
    pins = [(c["minpoly"], c["name"], ["q", c["lo"]], ["q", c["hi"]]) for c in job["constants"]]
    t0 = time.perf_counter()
    if solver == "z3":
        import z3

        V = {n: z3.Real(n) for n in names}
        s = z3.Solver()
        s.set("timeout", timeout_ms)
        for e, strict in cons:
            t = _to_z3(e, V, z3)
            s.add(t > 0 if strict else t >= 0)
        for mp, n, lo, hi in pins:
            s.add(_to_z3(mp, V, z3) == 0, V[n] >= _to_z3(lo, V, z3), V[n] <= _to_z3(hi, V, z3))
        r = s.check()
        out = {"solver": "z3", "version": z3.get_version_string(), "status": str(r)}
        if r == z3.sat:
            m = s.model()
            model = {}
            for n in job["variables"]:
                v = m.eval(V[n], model_completion=True)
                if z3.is_rational_value(v):
                    model[n] = f"{v.numerator_as_long()}/{v.denominator_as_long()}"
                else:  # algebraic: a rational approximation; re-checked exactly by the caller
                    model[n] = v.approx(40).as_fraction().__str__() if hasattr(v, "approx") else str(v)
            out["model"] = model
    else:
        import cvc5
        from cvc5 import Kind as K

        tm = cvc5.TermManager()
        s = cvc5.Solver(tm)
        s.setLogic("QF_NRA")
        s.setOption("produce-models", "true")
        s.setOption("tlimit-per", str(timeout_ms))
        R = tm.getRealSort()
        V = {n: tm.mkConst(R, n) for n in names}
        zero = tm.mkReal(0)
        for e, strict in cons:
            t = _to_cvc5(e, V, tm, K)
            s.assertFormula(tm.mkTerm(K.GT if strict else K.GEQ, t, zero))
        for mp, n, lo, hi in pins:
            s.assertFormula(tm.mkTerm(K.EQUAL, _to_cvc5(mp, V, tm, K), zero))
            s.assertFormula(tm.mkTerm(K.GEQ, V[n], _to_cvc5(lo, V, tm, K)))
            s.assertFormula(tm.mkTerm(K.LEQ, V[n], _to_cvc5(hi, V, tm, K)))
        r = s.checkSat()
        st = "unsat" if r.isUnsat() else "sat" if r.isSat() else "unknown"
        out = {"solver": "cvc5", "version": cvc5.__version__ if hasattr(cvc5, "__version__") else "?", "status": st}
        if st == "sat":
            model = {}
            for n in job["variables"]:
                v = s.getValue(V[n])
                try:
                    model[n] = str(v.getRealValue())
                except Exception:  # real algebraic number: no exact rational value
                    model[n] = None
            out["model"] = model
    out["seconds"] = time.perf_counter() - t0
    return out


def solve_case(case, solver: str = "z3", timeout: float = 30.0) -> dict:
    """Run one solver on one case in a child process with a hard timeout."""
    job = encode(case)
    t0 = time.perf_counter()
    try:
        p = subprocess.run([sys.executable, "-m", "proofs.smt", solver, str(int(timeout * 1000))],
                           input=json.dumps(job), capture_output=True, text=True, timeout=timeout + 5)
    except subprocess.TimeoutExpired:
        return {"solver": solver, "status": "unknown", "reason": "hard timeout", "seconds": time.perf_counter() - t0}
    if p.returncode != 0:
        return {"solver": solver, "status": "unknown", "reason": (p.stderr.strip().splitlines() or ["crash"])[-1],
                "seconds": time.perf_counter() - t0}
    out = json.loads(p.stdout)
    out["wall_seconds"] = time.perf_counter() - t0
    return out


def versions() -> dict:
    import z3

    try:
        import cvc5

        cv = getattr(cvc5, "__version__", "?")
    except ImportError:
        cv = None
    return {"z3": z3.get_version_string(), "cvc5": cv}


if __name__ == "__main__":
    _job = json.loads(sys.stdin.read())
    print(json.dumps(_solve(_job, sys.argv[1], int(sys.argv[2]))))


def box_justified(case, timeout_ms: int = 5000) -> tuple[bool, str]:
    """Machine check that the case's outer box is implied by its constraints: for every variable and bound,
    ``constraints ∧ v < lo`` and ``constraints ∧ v > hi`` are unsat (z3, in process).  The B&B only explores the
    box, so this is what makes 'the box contains every point of the case' a checked fact, not only a docstring."""
    import sympy as sp
    import z3

    job = encode(case)
    names = job["variables"] + [c["name"] for c in job["constants"]]
    V = {n: z3.Real(n) for n in names}
    base = []
    for c in job["constraints"]:
        t = _to_z3(c["expr"], V, z3)
        base.append(t > 0 if c["strict"] else t >= 0)
    for c in job["constants"]:
        base += [_to_z3(c["minpoly"], V, z3) == 0, V[c["name"]] >= z3.RealVal(c["lo"]),
                 V[c["name"]] <= z3.RealVal(c["hi"])]
    for v in case.variables:
        lo, hi = (sp.Rational(b) for b in case.box[v])
        for side, extra in (("lo", V[v] < z3.RealVal(f"{lo.p}/{lo.q}")), ("hi", V[v] > z3.RealVal(f"{hi.p}/{hi.q}"))):
            s = z3.Solver()
            s.set("timeout", timeout_ms)
            s.add(*base, extra)
            r = s.check()
            if r != z3.unsat:
                return False, f"box bound {v} {side} not implied ({r})"
    return True, "z3: every box bound implied by the constraints"
