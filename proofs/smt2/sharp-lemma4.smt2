; amapf-verify sharpness family lemma4
; claim: sharp-lemma4: sep = 2*sqrt(3) is sharp: a counterexample for every sep in (0, 2*sqrt(3))
; proof: symbolic family (proofs/families.py; the family and its witnesses are ours, the solver checks them)
; family: the cap corners pulled in: A = (0,0), B = (2,0), C = (3, y), D = (3, -y), y = (sep + 2*sqrt(3))/4
; This file is the NEGATION: a model is a sep in the interval where the family member is no counterexample.
; conditions (each must hold on the whole interval):
;   |BC| <= bc = 2
;   |AC| >= sep
;   |AD| >= sep
;   |CD| >= sep
;   |D - B| < dist = 2 (witness t = 1 on [A,B])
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
(assert (and (> sigma 0.0) (< sigma (* 2.0 _k0)) (or (< (+ 3.0 (* (- (/ 3.0 4.0)) (* sigma sigma)) (* _k0 sigma)) 0.0) (<= (+ (/ 9.0 4.0) (* (- (/ 1.0 16.0)) (* sigma sigma)) (* (- (/ 1.0 4.0)) _k0 sigma)) 0.0) (< (+ (/ 9.0 4.0) (* (- (/ 1.0 16.0)) (* sigma sigma)) (* (- (/ 1.0 4.0)) _k0 sigma)) 0.0) (< (+ (/ 39.0 4.0) (* (- (/ 15.0 16.0)) (* sigma sigma)) (* (/ 1.0 4.0) _k0 sigma)) 0.0))))
(check-sat)
(exit)
