; amapf-verify whole statement t5_key
; lemma: t5_key (Theorem 5 key inequality (free space)): |st| >= sep, |tt'| >= sep, dist(t', [s,t]) < block  =>  |st'| < |st|
; parameters: sep = 2*sqrt(3), block = 2
; claim: t5_key(block=2, sep=2*sqrt(3))
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: points s, t, t′ with |st| ≥ sep, |tt′| ≥ sep, a point s + u(t−s), u ∈ [0,1], of [s,t] closer than block to t′, and |st′| ≥ |st|.
; Symmetries used (each preserves every hypothesis and the conclusion): rigid motion: s = (0,0), t = (L,0) with L >= 0.
; proof: whole statement
; part-of: theorem5(sep=2*sqrt(3))
; replay-with: z3
;
; expected: unsat
; (unsat = the statement holds for these parameters; sat = a counterexample exists)
; solvers:
;   z3: z3 -smt2 FILE   (the z3-solver wheel installs .venv/bin/z3; nlsat is z3's QF_NRA default)
;   cvc5: cvc5 --nl-cov FILE   (cylindrical algebraic coverings; the cvc5 wheel has no executable: python3 cvc5_smtlib.py --nl-cov FILE)
(set-logic QF_NRA)
(declare-const L Real)
(declare-const x Real)
(declare-const y Real)
(declare-const u Real)
(assert (and (>= L 0.0) (>= u 0.0) (<= u 1.0) (>= (* L L) 12.0) (>= (+ (* x x) (* y y)) (* L L)) (>= (+ (* L L) (* x x) (* y y) (* (- 2.0) L x)) 12.0) (< (+ (* x x) (* y y) (* (* L L) (* u u)) (* (- 2.0) L u x)) 4.0)))
(check-sat)
(exit)
