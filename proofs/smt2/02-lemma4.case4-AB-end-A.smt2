; amapf-verify whole statement lemma4.case4-AB-end-A
; lemma: lemma4 (step 6(b) polyline): |AB| = ab, |BC| <= bc, |AC|, |CD|, |AD| >= sep  =>  dist(D,[B,C]) >= dist and dist(D,[A,B]) >= dist
; parameters: sep = 2*sqrt(3), ab = 2, bc = 2, dist = 2
; claim: lemma4(ab=2, bc=2, dist=2, sep=2*sqrt(3))
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: a point of case 'AB end A' of the case split (nearest point A).
; Symmetries used (each preserves every hypothesis and the conclusion): those of the reduction in proofs/lemmas.py (not a whole statement: a reader trusts that the cases cover every counterexample; this case is a weakening).
; proof: case split (reduction in proofs/lemmas.py)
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
(assert (and (>= y 0.0) (>= (* (- 1.0) x) 0.0) (>= (+ (- 12.0) (* x x) (* y y)) 0.0) (>= (+ (* (- 4.0) x) (* x x) (* y y)) 0.0) (> (+ 4.0 (* (- 1.0) (* x x)) (* (- 1.0) (* y y))) 0.0)))
(check-sat)
(exit)
