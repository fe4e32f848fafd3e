; amapf-verify whole statement t5_tangent
; lemma: t5_tangent (last straight piece of a geodesic to a goal): |t-o| >= clearance, |p-o| = radius, (t-p).(p-o) = 0  =>  |t-p| >= reach
; parameters: clearance = sqrt(5), radius = 1, reach = 2
; claim: t5_tangent(clearance=sqrt(5), radius=1, reach=2)
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: points p, t with |t−o| ≥ clearance, |p−o| = radius, (t−p)·(p−o) = 0 and |t−p| < reach.
; Symmetries used (each preserves every hypothesis and the conclusion): translation: o = (0,0).
; proof: whole statement
; part-of: theorem5(sep=2*sqrt(3))
; replay-with: cvc5 z3
;
; expected: unsat
; (unsat = the statement holds for these parameters; sat = a counterexample exists)
; solvers:
;   z3: z3 -smt2 FILE   (the z3-solver wheel installs .venv/bin/z3; nlsat is z3's QF_NRA default)
;   cvc5: cvc5 --nl-cov FILE   (cylindrical algebraic coverings; the cvc5 wheel has no executable: python3 cvc5_smtlib.py --nl-cov FILE)
(set-logic QF_NRA)
(declare-const px Real)
(declare-const py Real)
(declare-const tx Real)
(declare-const ty Real)
(assert (and (= (+ (* px px) (* py py)) 1.0) (>= (+ (* tx tx) (* ty ty)) 5.0) (= (+ (* (- 1.0) (* px px)) (* (- 1.0) (* py py)) (* px tx) (* py ty)) 0.0) (< (+ (* px px) (* py py) (* tx tx) (* ty ty) (* (- 2.0) px tx) (* (- 2.0) py ty)) 4.0)))
(check-sat)
(exit)
