; amapf-verify sharpness family t5_key
; claim: sharp-t5_key: sep = 4*sqrt(3)/3 is sharp: a counterexample for every sep in (0, 4*sqrt(3)/3)
; proof: symbolic family (proofs/families.py; the family and its witnesses are ours, the solver checks them)
; family: equilateral s, t, t': s = (0,0), t = (sep,0), t' = (sep/2, sep*sqrt(3)/2)
; This file is the NEGATION: a model is a sep in the interval where the family member is no counterexample.
; conditions (each must hold on the whole interval):
;   |st| >= sep
;   |tt'| >= sep
;   |t' - (s + u(t-s))| < block = 2 at u = 1/2
;   |st'| >= |st| (the conclusion fails)
; replay-with: cvc5 z3
;
; expected: unsat
; solvers:
;   z3: z3 -smt2 FILE
;   cvc5: cvc5 --nl-cov FILE (or python3 cvc5_smtlib.py --nl-cov FILE)
(set-logic QF_NRA)
(declare-const sigma Real)
; _k0 = sqrt(3)
(declare-const _k0 Real)
(assert (= (+ (- 3.0) (* _k0 _k0)) 0.0))
(assert (<= (/ 695824584317984097310487493934390184296346500073894186182193.0 401734511064747568885490523085290650630550748445698208825344.0) _k0))
(assert (<= _k0 (/ 347912292158992048655243746967195092148173250036947093091097.0 200867255532373784442745261542645325315275374222849104412672.0)))
(assert (and (> sigma 0.0) (< sigma (* (/ 4.0 3.0) _k0)) (<= (+ 4.0 (* (- (/ 3.0 4.0)) (* sigma sigma))) 0.0)))
(check-sat)
(exit)
