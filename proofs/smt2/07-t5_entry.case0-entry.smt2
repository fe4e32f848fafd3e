; amapf-verify whole statement t5_entry.case0-entry
; lemma: t5_entry (entry into a goal's 2r-disc): |x0 - t'| = block, |t - t'| >= sep, (t - x0).(t' - x0) > 0  =>  |t - x0| > block
; parameters: sep = 2*sqrt(3), block = 2
; claim: t5_entry(block=2, sep=2*sqrt(3))
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: a point of case 'entry' of the case split (t beyond the entry point x0).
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
(declare-const x Real)
(declare-const y Real)
(assert (and (>= y 0.0) (> (+ 2.0 (* (- 1.0) x)) 0.0) (>= (+ (- 12.0) (* x x) (* y y)) 0.0) (>= (+ (* 4.0 x) (* (- 1.0) (* x x)) (* (- 1.0) (* y y))) 0.0)))
(check-sat)
(exit)
