; amapf-verify sharpness family lemma2
; claim: sharp-lemma2: sep = 2*sqrt(2) is sharp: a counterexample for every sep in (0, 2*sqrt(2))
; proof: symbolic family (proofs/families.py; the family and its witnesses are ours, the solver checks them)
; family: C just above the end A: A = (0,0), B = (2,0), C = (x, 2 - x^2/4), x = (8 - sep^2)/8
; This file is the NEGATION: a model is a sep in the interval where the family member is no counterexample.
; conditions (each must hold on the whole interval):
;   |AC| >= ac = 2
;   |BC| >= sep
;   witness t >= 0
;   witness t <= 1
;   |C - (A + t(B-A))| < dist = 2
; replay-with: cvc5 z3
;
; expected: unsat
; solvers:
;   z3: z3 -smt2 FILE
;   cvc5: cvc5 --nl-cov FILE (or python3 cvc5_smtlib.py --nl-cov FILE)
(set-logic QF_NRA)
(declare-const sigma Real)
; _k0 = sqrt(2)
(declare-const _k0 Real)
(assert (= (+ (- 2.0) (* _k0 _k0)) 0.0))
(assert (<= (/ 284069197010545114517707237868705914497447747005404301366075.0 200867255532373784442745261542645325315275374222849104412672.0) _k0))
(assert (<= _k0 (/ 568138394021090229035414475737411828994895494010808602732151.0 401734511064747568885490523085290650630550748445698208825344.0)))
(assert (and (> sigma 0.0) (< sigma (* 2.0 _k0)) (or (< (+ (/ 1.0 2.0) (* (- (/ 1.0 16.0)) (* sigma sigma))) 0.0) (<= (+ (/ 15.0 16.0) (* (- (/ 7.0 32.0)) (* sigma sigma)) (* (/ 5.0 512.0) (* sigma sigma sigma sigma)) (* (/ 1.0 2048.0) (* sigma sigma sigma sigma sigma sigma)) (* (- (/ 1.0 65536.0)) (* sigma sigma sigma sigma sigma sigma sigma sigma))) 0.0) (< (+ (/ 65.0 16.0) (* (- (/ 17.0 32.0)) (* sigma sigma)) (* (/ 3.0 512.0) (* sigma sigma sigma sigma)) (* (- (/ 1.0 2048.0)) (* sigma sigma sigma sigma sigma sigma)) (* (/ 1.0 65536.0) (* sigma sigma sigma sigma sigma sigma sigma sigma))) 0.0) (< (+ (/ 1.0 16.0) (* (- (/ 1.0 32.0)) (* sigma sigma)) (* (/ 3.0 512.0) (* sigma sigma sigma sigma)) (* (- (/ 1.0 2048.0)) (* sigma sigma sigma sigma sigma sigma)) (* (/ 1.0 65536.0) (* sigma sigma sigma sigma sigma sigma sigma sigma))) 0.0))))
(check-sat)
(exit)
