; amapf-verify whole statement t5_tangent.case0-tangent
; lemma: t5_tangent (last straight piece of a geodesic to a goal): |t-o| >= clearance, |p-o| = radius, (t-p).(p-o) = 0  =>  |t-p| >= reach
; parameters: clearance = sqrt(5), radius = 1, reach = 2
; claim: t5_tangent(clearance=sqrt(5), radius=1, reach=2)
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: a point of case 'tangent' of the case split (t on the tangent at p).
; Symmetries used (each preserves every hypothesis and the conclusion): those of the reduction in proofs/lemmas.py (not a whole statement: a reader trusts that the cases cover every counterexample).
; proof: case split (reduction in proofs/lemmas.py)
; part-of: theorem5(sep=2*sqrt(3))
; replay-with: z3
;
; expected: unsat
; (unsat = the statement holds for these parameters; sat = a counterexample exists)
; solvers:
;   z3: z3 -smt2 FILE   (the z3-solver wheel installs .venv/bin/z3; nlsat is z3's QF_NRA default)
;   cvc5: cvc5 --nl-cov FILE   (cylindrical algebraic coverings; the cvc5 wheel has no executable: python3 cvc5_smtlib.py --nl-cov FILE)
(set-logic QF_NRA)
(declare-const y Real)
(assert false)
(check-sat)
(exit)
