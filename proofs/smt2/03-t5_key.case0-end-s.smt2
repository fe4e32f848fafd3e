; amapf-verify whole statement t5_key.case0-end-s
; lemma: t5_key (Theorem 5 key inequality (free space)): |st| >= sep, |tt'| >= sep, dist(t', [s,t]) < block  =>  |st'| < |st|
; parameters: sep = 2*sqrt(3), block = 2
; claim: t5_key(block=2, sep=2*sqrt(3))
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: a point of case 'end s' of the case split (nearest point s).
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
(declare-const L Real)
(declare-const x Real)
(declare-const y Real)
; _k0 = sqrt(3)
(declare-const _k0 Real)
(assert (= (+ (- 3.0) (* _k0 _k0)) 0.0))
(assert (<= (/ 695824584317984097310487493934390184296346500073894186182193.0 401734511064747568885490523085290650630550748445698208825344.0) _k0))
(assert (<= _k0 (/ 347912292158992048655243746967195092148173250036947093091097.0 200867255532373784442745261542645325315275374222849104412672.0)))
(assert (and (>= y 0.0) (>= (* (- 1.0) x) 0.0) (>= (+ (- 12.0) (* L L)) 0.0) (>= (+ (- 12.0) (* 2.0 L _k0)) 0.0) (>= (+ (* (- 1.0) (* L L)) (* x x) (* y y)) 0.0) (> (+ 4.0 (* (- 1.0) (* x x)) (* (- 1.0) (* y y))) 0.0) (>= (+ (- 12.0) (* L L) (* x x) (* y y) (* (- 2.0) L x)) 0.0)))
(check-sat)
(exit)
