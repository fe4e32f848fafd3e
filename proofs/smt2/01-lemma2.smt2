; amapf-verify whole statement lemma2
; lemma: lemma2 (step 6(a) triangle): |AB| = ab, |AC| >= ac, |BC| >= sep  =>  dist(C, [A,B]) >= dist
; parameters: sep = 2*sqrt(3), ab = 2, ac = 2, dist = 2
; claim: lemma2(ab=2, ac=2, dist=2, sep=2*sqrt(3))
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: a point C with |AC| ≥ ac, |BC| ≥ sep and a point A + t(B−A), t ∈ [0,1], of [A,B] closer than dist to C.
; Symmetries used (each preserves every hypothesis and the conclusion): rigid motion: A = (0,0), B = (ab,0).
; proof: whole statement
; replay-with: cvc5 z3
;
; expected: unsat
; (unsat = the statement holds for these parameters; sat = a counterexample exists)
; solvers:
;   z3: z3 -smt2 FILE   (the z3-solver wheel installs .venv/bin/z3; nlsat is z3's QF_NRA default)
;   cvc5: cvc5 --nl-cov FILE   (cylindrical algebraic coverings; the cvc5 wheel has no executable: python3 cvc5_smtlib.py --nl-cov FILE)
(set-logic QF_NRA)
(declare-const x Real)
(declare-const y Real)
(declare-const t Real)
(assert (and (>= t 0.0) (<= t 1.0) (>= (+ (* x x) (* y y)) 4.0) (>= (+ 4.0 (* (- 4.0) x) (* x x) (* y y)) 12.0) (< (+ (* 4.0 (* t t)) (* x x) (* y y) (* (- 4.0) t x)) 4.0)))
(check-sat)
(exit)
