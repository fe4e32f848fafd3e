; amapf-verify sharpness family lemma1
; claim: sharp-lemma1: clearance = sqrt(5) is sharp: a counterexample for every clearance in (0, sqrt(5))
; proof: symbolic family (proofs/families.py; the family and its witnesses are ours, the solver checks them)
; family: [v,x] passing just under o: v = (2 - e/4, h), x = (-e/4, h), h = 1 - e^2/64, e = 5 - clearance^2
; This file is the NEGATION: a model is a sep in the interval where the family member is no counterexample.
; conditions (each must hold on the whole interval):
;   |v - o| >= clearance
;   |x - o| >= radius = 1
;   |v - x| <= reach = 2
;   witness t >= 0
;   witness t <= 1
;   |o - (v + t(x-v))| < radius = 1
; replay-with: cvc5 z3
;
; expected: unsat
; solvers:
;   z3: z3 -smt2 FILE
;   cvc5: cvc5 --nl-cov FILE (or python3 cvc5_smtlib.py --nl-cov FILE)
(set-logic QF_NRA)
(declare-const sigma Real)
; _k0 = sqrt(5)
(declare-const _k0 Real)
(assert (= (+ (- 5.0) (* _k0 _k0)) 0.0))
(assert (<= (/ 898305675648416981695584946126344280109112656797812567648507.0 401734511064747568885490523085290650630550748445698208825344.0) _k0))
(assert (<= _k0 (/ 898305675648416981695584946126344280109112656797812567648509.0 401734511064747568885490523085290650630550748445698208825344.0)))
(assert (and (> sigma 0.0) (< sigma _k0) (or (< (+ (/ 5.0 8.0) (* (- (/ 1.0 8.0)) (* sigma sigma))) 0.0) (<= (+ (/ 2575.0 4096.0) (* (- (/ 195.0 1024.0)) (* sigma sigma)) (* (- (/ 11.0 2048.0)) (* sigma sigma sigma sigma)) (* (/ 5.0 1024.0) (* sigma sigma sigma sigma sigma sigma)) (* (- (/ 1.0 4096.0)) (* sigma sigma sigma sigma sigma sigma sigma sigma))) 0.0) (< (+ (/ 3825.0 4096.0) (* (- (/ 445.0 1024.0)) (* sigma sigma)) (* (/ 139.0 2048.0) (* sigma sigma sigma sigma)) (* (- (/ 5.0 1024.0)) (* sigma sigma sigma sigma sigma sigma)) (* (/ 1.0 4096.0) (* sigma sigma sigma sigma sigma sigma sigma sigma))) 0.0))))
(check-sat)
(exit)
