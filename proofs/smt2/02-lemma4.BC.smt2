; amapf-verify whole statement lemma4.BC
; lemma: lemma4 (step 6(b) polyline): |AB| = ab, |BC| <= bc, |AC|, |CD|, |AD| >= sep  =>  dist(D,[B,C]) >= dist and dist(D,[A,B]) >= dist
; parameters: sep = 2*sqrt(3), ab = 2, bc = 2, dist = 2
; claim: lemma4(ab=2, bc=2, dist=2, sep=2*sqrt(3))
;
; This file is the NEGATION of the statement: a model is a counterexample.
; A model is: points C, D with |BC| ≤ bc, |AC|, |AD|, |CD| ≥ sep and a point B + t(C−B), t ∈ [0,1], of [B,C] closer than dist to D.
; Symmetries used (each preserves every hypothesis and the conclusion): rigid motion: A = (0,0), B = (ab,0); reflection in the line AB: cy >= 0.
; proof: whole statement
; the conclusion is a conjunction (dist to [B,C] and to [A,B]); its negation, a disjunction, is one formula per disjunct
; replay-with: none (undecided within the budget when exported; not replayed by default)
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
(declare-const t Real)
(assert (and (>= cy 0.0) (>= t 0.0) (<= t 1.0) (>= (+ (* cx cx) (* cy cy)) 12.0) (>= (+ (* dx dx) (* dy dy)) 12.0) (<= (+ 4.0 (* (- 4.0) cx) (* cx cx) (* cy cy)) 4.0) (>= (+ (* cx cx) (* cy cy) (* dx dx) (* dy dy) (* (- 2.0) cx dx) (* (- 2.0) cy dy)) 12.0) (< (+ 4.0 (* (- 4.0) dx) (* dx dx) (* dy dy) (* (- 8.0) t) (* 4.0 (* t t)) (* 4.0 cx t) (* (- 4.0) cx (* t t)) (* (* cx cx) (* t t)) (* (* cy cy) (* t t)) (* 4.0 dx t) (* (- 2.0) cx dx t) (* (- 2.0) cy dy t)) 4.0)))
(check-sat)
(exit)
