; amapf-verify whole statement t5_entry
; lemma: t5_entry (entry into a goal's 2r-disc): |x0 - t'| = block, |t - t'| >= sep, (t - x0).(t' - x0) > 0  =>  |t - x0| > block
; parameters: sep = 2*sqrt(3), block = 2
; claim: t5_entry(block=2, sep=2*sqrt(3))
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: points x0, t with |x0−t′| = block, |t−t′| ≥ sep, (t−x0)·(t′−x0) > 0 and |t−x0| ≤ block.
; Symmetries used (each preserves every hypothesis and the conclusion): translation: t′ = (0,0).
; proof: whole statement
; part-of: theorem5(sep=2*sqrt(3))
; replay-with: cvc5
;
; expected: unsat
; (unsat = the statement holds for these parameters; sat = a counterexample exists)
; solvers:
;   z3: z3 -smt2 FILE   (the z3-solver wheel installs .venv/bin/z3; nlsat is z3's QF_NRA default)
;   cvc5: cvc5 --nl-cov FILE   (cylindrical algebraic coverings; the cvc5 wheel has no executable: python3 cvc5_smtlib.py --nl-cov FILE)
(set-logic QF_NRA)
(declare-const ax Real)
(declare-const ay Real)
(declare-const tx Real)
(declare-const ty Real)
(assert (and (= (+ (* ax ax) (* ay ay)) 4.0) (>= (+ (* tx tx) (* ty ty)) 12.0) (> (+ (* ax ax) (* ay ay) (* (- 1.0) ax tx) (* (- 1.0) ay ty)) 0.0) (<= (+ (* ax ax) (* ay ay) (* tx tx) (* ty ty) (* (- 2.0) ax tx) (* (- 2.0) ay ty)) 4.0)))
(check-sat)
(exit)
