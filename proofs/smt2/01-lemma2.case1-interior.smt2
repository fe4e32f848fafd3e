; amapf-verify whole statement lemma2.case1-interior
; lemma: lemma2 (step 6(a) triangle): |AB| = ab, |AC| >= ac, |BC| >= sep  =>  dist(C, [A,B]) >= dist
; parameters: sep = 2*sqrt(3), ab = 2, ac = 2, dist = 2
; claim: lemma2(ab=2, ac=2, dist=2, sep=2*sqrt(3))
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: a point of case 'interior' of the case split (foot of C inside [A,B]).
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
(declare-const x Real)
(declare-const y Real)
(assert (and (>= x 0.0) (>= y 0.0) (>= (+ 2.0 (* (- 1.0) x)) 0.0) (> (+ 4.0 (* (- 1.0) (* y y))) 0.0) (>= (+ (- 4.0) (* x x) (* y y)) 0.0) (>= (+ (- 8.0) (* (- 4.0) x) (* x x) (* y y)) 0.0)))
(check-sat)
(exit)
