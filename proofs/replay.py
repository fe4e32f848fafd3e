"""Run SMT-LIB2 files with the solver executables, one child process per file and solver, and compare answers.

Standard library only, on purpose: the replay reads nothing of the project but the files themselves.  Each file
names its expected answer (``; expected: unsat``) and the claim it bears on (``; claim: ...``) in its header
comments (:func:`proofs.whole.smt2_text`); the solvers see only the SMT-LIB2 text.

Executables:
* **z3** — the ``z3-solver`` wheel installs the ``z3`` executable next to the Python interpreter (``.venv/bin/z3``);
  otherwise ``z3`` on PATH (Debian's ``z3`` package).  Run as ``z3 -smt2 -T:<s> FILE``; for QF_NRA its default
  strategy is nlsat.
* **cvc5** — the ``cvc5`` wheel ships the library and its SMT-LIB parser but no executable.  A ``cvc5`` on PATH is
  used when it accepts ``--nl-cov`` (built with libpoly: the official release binaries are; Debian 12's
  ``cvc5`` 1.0.3 package is not, and is then skipped with a note since it is incomplete for nonlinear real
  arithmetic).  Otherwise :data:`CVC5_FRONTEND` — a 30-line SMT-LIB2 driver over the wheel's own parser
  (``cvc5.InputParser``) that imports only ``cvc5`` — is run in a child Python; ``prove --export-smt2`` writes it
  beside the files as ``cvc5_smtlib.py``.  Options: ``--nl-cov --tlimit=<ms>``.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

#: the committed files of ``prove all`` (regenerate: ``amapf-verify prove all --export-smt2 proofs/smt2``), replayed
#: by ``certify``
COMMITTED = Path(__file__).resolve().parent / "smt2"

#: cvc5's options for these files: cylindrical algebraic coverings (complete for QF_NRA)
CVC5_OPTIONS = ("--nl-cov",)

#: an SMT-LIB2 front end for the cvc5 wheel (no executable ships with it): parse with cvc5's own parser, run every
#: command, print what the cvc5 executable prints.  ``--opt`` / ``--opt=value`` set cvc5 options as on its command
#: line; ``--dump-proofs`` prints the proof (cvc5's default CPC format) after an ``unsat``.
CVC5_FRONTEND = '''\
"""cvc5 on an SMT-LIB2 file through the cvc5 wheel (which has no executable): python3 cvc5_smtlib.py [--opt[=v]] FILE"""
import sys

import cvc5

args, path = sys.argv[1:-1], sys.argv[-1]
tm = cvc5.TermManager()
solver = cvc5.Solver(tm)
dump = False
for a in args:
    name, _, value = a[2:].partition("=")
    if name == "dump-proofs":
        dump = True
        solver.setOption("produce-proofs", "true")
    else:
        solver.setOption(name, value or "true")
symbols = cvc5.SymbolManager(tm)
parser = cvc5.InputParser(solver, symbols)
parser.setFileInput(cvc5.InputLanguage.SMT_LIB_2_6, path)
while True:
    command = parser.nextCommand()
    if command.isNull():
        break
    out = command.invoke(solver, symbols)
    sys.stdout.write(out)
    if dump and out.strip() == "unsat":
        for proof in solver.getProof():
            text = solver.proofToString(proof)
            sys.stdout.write((text.decode() if isinstance(text, bytes) else text) + "\\n")
    sys.stdout.flush()
'''

ANSWERS = ("sat", "unsat", "unknown")


class SolverMissing(Exception):
    """No way to run a requested solver here (the message says what to install)."""


def header(path: Path) -> dict:
    """The ``; key: value`` lines of a file's leading comment block."""
    out = {}
    for line in Path(path).read_text().splitlines():
        if not line.startswith(";"):
            break
        m = re.match(r";\s*(expected|claim|lemma|parameters|proof|part-of|replay-with):\s*(.*)$", line)
        if m and m.group(1) not in out:
            out[m.group(1)] = m.group(2).strip()
    return out


def z3_command() -> list:
    here = Path(sys.executable).parent / "z3"
    exe = str(here) if here.is_file() and os.access(here, os.X_OK) else shutil.which("z3")
    if exe is None:
        raise SolverMissing("z3: no executable found (pip install z3-solver puts one next to python; or Debian's z3)")
    return [exe, "-smt2"]


def _cvc5_has_coverings(exe: str) -> bool:
    try:
        p = subprocess.run([exe, *CVC5_OPTIONS, "--lang=smt2"], input="(set-logic QF_NRA)(check-sat)\n",
                           capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return p.returncode == 0 and p.stdout.strip() == "sat"


def cvc5_command(frontend_dir: "Path | None" = None) -> tuple[list, str]:
    """(command prefix, how) for cvc5: an executable with coverings on PATH, else the wheel front end."""
    exe = shutil.which("cvc5")
    notes = []
    if exe is not None:
        if _cvc5_has_coverings(exe):
            return [exe, *CVC5_OPTIONS], f"executable {exe}"
        notes.append(f"{exe} has no --nl-cov (built without libpoly; incomplete for nonlinear reals): not used")
    probe = subprocess.run([sys.executable, "-c", "import cvc5; cvc5.InputParser"], capture_output=True, text=True)
    if probe.returncode == 0:
        script = None
        if frontend_dir is not None and (Path(frontend_dir) / "cvc5_smtlib.py").is_file():
            script = str(Path(frontend_dir) / "cvc5_smtlib.py")
        prefix = [sys.executable, script] if script else [sys.executable, "-c", CVC5_FRONTEND]
        how = "the cvc5 wheel through " + (script or "its SMT-LIB2 front end (proofs.replay.CVC5_FRONTEND)")
        return [*prefix, *CVC5_OPTIONS], how + ("; " + "; ".join(notes) if notes else "")
    raise SolverMissing("cvc5: no executable with --nl-cov on PATH and no cvc5 wheel for "
                        f"{sys.executable} (pip install cvc5, or a cvc5 release binary built with libpoly)"
                        + ("; " + "; ".join(notes) if notes else ""))


def solver_command(solver: str, frontend_dir=None) -> tuple[list, str]:
    if solver == "z3":
        cmd = z3_command()
        return cmd, f"executable {cmd[0]}"
    if solver == "cvc5":
        return cvc5_command(frontend_dir)
    raise SolverMissing(f"unknown solver {solver!r} (z3, cvc5)")


def run_file(path, solver: str, timeout: float, prefix: "list | None" = None, extra: tuple = (),
             cancel=None) -> dict:
    """One solver on one file in a child process: ``{"solver", "answer", "seconds", "output"}``; ``answer`` is
    sat / unsat / unknown (a timeout, a crash or any other output is ``unknown`` with the reason).  ``cancel``
    (a ``threading.Event``): once set, the child is stopped and the answer is ``unknown`` ("cancelled") — the other
    solver already decided the file."""
    if prefix is None:
        prefix, _ = solver_command(solver, Path(path).parent)
    cmd = list(prefix)
    if solver == "z3":
        cmd.append(f"-T:{max(1, int(round(timeout)))}")
    else:
        cmd.append(f"--tlimit={int(timeout * 1000)}")
    cmd += [*extra, str(path)]
    t0 = time.perf_counter()
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) as p:
        reason = None
        while True:
            try:
                stdout, stderr = p.communicate(timeout=0.25)
                break
            except subprocess.TimeoutExpired:
                if cancel is not None and cancel.is_set():
                    reason = "cancelled: the other solver decided the file"
                elif time.perf_counter() - t0 > timeout + 2:  # a solver that ignores its own time limit
                    reason = f"no answer within {timeout:g} s"
                else:
                    continue
                p.kill()  # only this child: the solver process this call started
                p.communicate()
                return {"solver": solver, "answer": "unknown", "reason": reason,
                        "seconds": round(time.perf_counter() - t0, 3), "output": ""}
    seconds = round(time.perf_counter() - t0, 3)
    lines = stdout.strip().splitlines()
    first = lines[0].strip() if lines else ""
    out = {"solver": solver, "answer": first if first in ANSWERS else "unknown", "seconds": seconds,
           "output": stdout}
    if first not in ANSWERS or first == "unknown":
        why = (stdout.strip() or stderr.strip() or f"exit {p.returncode}").splitlines()
        out["reason"] = "timeout" if first == "timeout" or "timeout" in " ".join(why[:2]).lower() else why[0][:200]
    return out


def replay(folder, solvers=("z3", "cvc5"), timeout: float = 120.0, all_solvers: bool = False,
           progress=None) -> dict:
    """Every ``*.smt2`` file of ``folder`` through the solvers; the answers against each file's expected one.

    A file runs with the solvers its ``replay-with`` line names (those that answered as expected when it was
    exported), or with every solver given ``all_solvers``.  A file is ``reproduced`` when a solver gave its expected
    answer and none contradicted it (sat vs unsat), ``contradicted`` when one did, ``not reproduced`` otherwise,
    ``skipped`` when no solver is to run it.  A claim (``claim:`` line) is reproduced when every file of one of its
    proofs (``proof:`` line: the whole statement, or the case split) is; a ``part-of`` claim (Theorem 5's chain)
    when every claim in it is.  Raises :class:`SolverMissing` when a needed solver cannot be run at all."""
    folder = Path(folder)
    files = sorted(folder.glob("*.smt2"))
    heads = {f: header(f) for f in files}
    wanted = set()
    for f, h in heads.items():
        wanted |= set(solvers) if all_solvers else set(h.get("replay-with", "").split()) & set(solvers)
    commands = {s: solver_command(s, folder) for s in solvers if s in wanted}
    rows = []
    for f in files:
        h = heads[f]
        expected = h.get("expected", "?")
        use = [s for s in solvers if s in commands and (all_solvers or s in h.get("replay-with", "").split())]
        answers = {}
        for s in use:
            r = run_file(f, s, timeout, commands[s][0])
            answers[s] = {k: r[k] for k in ("answer", "seconds", "reason") if k in r}
            if progress:
                progress(f.name, s, r)
        got = {a["answer"] for a in answers.values()}
        if not use:
            status = "skipped"
        elif expected in ("sat", "unsat") and ({"sat", "unsat"} - {expected}) & got:
            status = "contradicted"
        elif expected in got:
            status = "reproduced"
        else:
            status = "not reproduced"
        rows.append({"file": f.name, "claim": h.get("claim", "?"), "proof": h.get("proof", "?"),
                     "part_of": [p.strip() for p in h.get("part-of", "").split(";") if p.strip()], "expected": expected, "status": status, "answers": answers})
    claims: dict = {}
    for claim in dict.fromkeys(r["claim"] for r in rows):
        mine = [r for r in rows if r["claim"] == claim]
        by_proof: dict = {}
        for r in mine:
            by_proof.setdefault(r["proof"], []).append(r["status"])
        if any("contradicted" in v for v in by_proof.values()):
            st, how = "contradicted", []
        else:
            how = [p for p, v in by_proof.items() if all(x == "reproduced" for x in v)]
            st = "reproduced" if how else "not reproduced"
        claims[claim] = {"status": st, "by": how, "expected": mine[0]["expected"]}
    for part in dict.fromkeys(p for r in rows for p in r["part_of"]):
        members = sorted({r["claim"] for r in rows if part in r["part_of"]})
        sts = [claims[m]["status"] for m in members]
        claims[part] = {"status": "contradicted" if "contradicted" in sts else
                        "reproduced" if all(x == "reproduced" for x in sts) else "not reproduced",
                        "by": ["every lemma of its chain: " + ", ".join(members)],
                        "expected": "unsat" if all(claims[m]["expected"] == "unsat" for m in members) else "?"}
    sts = [c["status"] for c in claims.values()]
    status = ("contradicted" if "contradicted" in sts else "reproduced" if sts and all(x == "reproduced" for x in sts)
              else "not reproduced")
    return {"status": status, "files": rows, "claims": claims,
            "solvers": {s: how for s, (_, how) in commands.items()}}
