; amapf-verify whole statement lemma4.case0-BD-d
; lemma: lemma4 (step 6(b) polyline): |AB| = ab, |BC| <= bc, |AC|, |CD|, |AD| >= sep  =>  dist(D,[B,C]) >= dist and dist(D,[A,B]) >= dist
; parameters: sep = 2*sqrt(3), ab = 2, bc = 2, dist = 2
; claim: lemma4(ab=2, bc=2, dist=2, sep=2*sqrt(3))
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: a point of case 'BD < d' of the case split (D closer than dist to B (both segments end at B)).
; Symmetries used (each preserves every hypothesis and the conclusion): those of the reduction in proofs/lemmas.py (not a whole statement: a reader trusts that the cases cover every counterexample).
; proof: case split (reduction in proofs/lemmas.py)
; replay-with: z3
;
; expected: unsat
; (unsat = the statement holds for these parameters; sat = a counterexample exists)
; solvers:
;   z3: z3 -smt2 FILE   (the z3-solver wheel installs .venv/bin/z3; nlsat is z3's QF_NRA default)
;   cvc5: cvc5 --nl-cov FILE   (cylindrical algebraic coverings; the cvc5 wheel has no executable: python3 cvc5_smtlib.py --nl-cov FILE)
(set-logic QF_NRA)
(declare-const cx Real)
(declare-const cy Real)
(declare-const dx Real)
(declare-const dy Real)
(assert (and (>= (+ (- 12.0) (* cx cx) (* cy cy)) 0.0) (>= (+ (- 12.0) (* dx dx) (* dy dy)) 0.0) (>= (+ (* 4.0 cx) (* (- 1.0) (* cx cx)) (* (- 1.0) (* cy cy))) 0.0) (> (+ (* 4.0 dx) (* (- 1.0) (* dx dx)) (* (- 1.0) (* dy dy))) 0.0) (>= (+ (- 12.0) (* cx cx) (* cy cy) (* dx dx) (* dy dy) (* (- 2.0) cx dx) (* (- 2.0) cy dy)) 0.0)))
(check-sat)
(exit)
