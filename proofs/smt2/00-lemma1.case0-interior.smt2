; amapf-verify whole statement lemma1.case0-interior
; lemma: lemma1 (obstacle clearance): |v-o| >= clearance, |x-o| >= radius, |v-x| <= reach  =>  dist(o, [v,x]) >= radius
; parameters: clearance = sqrt(5), reach = 2, radius = 1
; claim: lemma1(clearance=sqrt(5), radius=1, reach=2)
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: a point of case 'interior' of the case split (foot of o on the segment, |P| < radius).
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
(declare-const p Real)
(declare-const u Real)
(declare-const w Real)
(assert (and (>= p 0.0) (>= u 0.0) (>= w 0.0) (> (+ 1.0 (* (- 1.0) (* p p))) 0.0) (>= (+ (- 5.0) (* p p) (* u u)) 0.0) (>= (+ (- 1.0) (* p p) (* w w)) 0.0) (>= (+ 4.0 (* (- 1.0) (* u u)) (* (- 1.0) (* w w)) (* (- 2.0) u w)) 0.0)))
(check-sat)
(exit)
