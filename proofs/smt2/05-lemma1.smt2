; amapf-verify whole statement lemma1
; lemma: lemma1 (obstacle clearance): |v-o| >= clearance, |x-o| >= radius, |v-x| <= reach  =>  dist(o, [v,x]) >= radius
; parameters: clearance = 2*sqrt(3), reach = 2, radius = 2
; claim: lemma1(clearance=2*sqrt(3), radius=2, reach=2)
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: points v, x with |v−o| ≥ clearance, |x−o| ≥ radius, |v−x| ≤ reach and a point v + t(x−v), t ∈ [0,1], of [v,x] closer than radius to o.
; Symmetries used (each preserves every hypothesis and the conclusion): translation: o = (0,0); rotation about o: [v,x] horizontal, v = (a,h), x = (b,h); reflection in the x-axis: h >= 0.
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
(declare-const a Real)
(declare-const b Real)
(declare-const h Real)
(declare-const t Real)
(assert (and (>= h 0.0) (>= t 0.0) (<= t 1.0) (>= (+ (* a a) (* h h)) 12.0) (>= (+ (* b b) (* h h)) 4.0) (<= (+ (* a a) (* b b) (* (- 2.0) a b)) 4.0) (< (+ (* a a) (* h h) (* (- 2.0) (* a a) t) (* (* a a) (* t t)) (* (* b b) (* t t)) (* 2.0 a b t) (* (- 2.0) a b (* t t))) 4.0)))
(check-sat)
(exit)
