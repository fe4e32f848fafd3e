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
            sys.stdout.write(solver.proofToString(proof) + "\n")
    sys.stdout.flush()
