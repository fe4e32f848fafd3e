; amapf-verify sharpness family theorem5
; claim: sharp-theorem5: sep = 4*sqrt(3)/3 is sharp: a counterexample for every sep in [2, 4*sqrt(3)/3)
; proof: symbolic family (proofs/families.py; the family and its witnesses are ours, the solver checks them)
; family: the hexagram of side sep: goals an equilateral triangle of side sep, start s_k the outer apex on the side opposite t_k; both cyclic assignments optimal, no goal standalone in either
; This file is the NEGATION: a model is a sep in the interval where the family member is no counterexample.
; conditions (each must hold on the whole interval):
;   sep >= 2 = 2r (the discs of the starts and of the goals do not overlap)
;   |s0s1| >= sep
;   |s0s2| >= sep
;   |s0t0| >= sep
;   |s0t1| >= sep
;   |s0t2| >= sep
;   |s1s2| >= sep
;   |s1t0| >= sep
;   |s1t1| >= sep
;   |s1t2| >= sep
;   |s2t0| >= sep
;   |s2t1| >= sep
;   |s2t2| >= sep
;   |t0t1| >= sep
;   |t0t2| >= sep
;   |t1t2| >= sep
;   cost(0, 1, 2) > cost(1, 2, 0)
;   cost(0, 2, 1) > cost(1, 2, 0)
;   cost(1, 0, 2) > cost(1, 2, 0)
;   cost(1, 2, 0) >= cost(1, 2, 0) (both cyclic ones optimal)
;   cost(2, 0, 1) >= cost(1, 2, 0) (both cyclic ones optimal)
;   cost(2, 1, 0) > cost(1, 2, 0)
;   assignment (1, 2, 0): goal t0 within 2 of the path of agent 1 (its midpoint)
;   assignment (1, 2, 0): goal t1 within 2 of the path of agent 2 (its midpoint)
;   assignment (1, 2, 0): goal t2 within 2 of the path of agent 0 (its midpoint)
;   cost(0, 1, 2) > cost(2, 0, 1)
;   cost(0, 2, 1) > cost(2, 0, 1)
;   cost(1, 0, 2) > cost(2, 0, 1)
;   cost(1, 2, 0) >= cost(2, 0, 1) (both cyclic ones optimal)
;   cost(2, 0, 1) >= cost(2, 0, 1) (both cyclic ones optimal)
;   cost(2, 1, 0) > cost(2, 0, 1)
;   assignment (2, 0, 1): goal t0 within 2 of the path of agent 2 (its midpoint)
;   assignment (2, 0, 1): goal t1 within 2 of the path of agent 0 (its midpoint)
;   assignment (2, 0, 1): goal t2 within 2 of the path of agent 1 (its midpoint)
; replay-with: cvc5 z3
;
; expected: unsat
; solvers:
;   z3: z3 -smt2 FILE
;   cvc5: cvc5 --nl-cov FILE (or python3 cvc5_smtlib.py --nl-cov FILE)
(set-logic QF_NRA)
(declare-const sigma Real)
(declare-const abs0 Real)
; _k0 = sqrt(3)
(declare-const _k0 Real)
(assert (= (+ (- 3.0) (* _k0 _k0)) 0.0))
(assert (<= (/ 695824584317984097310487493934390184296346500073894186182193.0 401734511064747568885490523085290650630550748445698208825344.0) _k0))
(assert (<= _k0 (/ 347912292158992048655243746967195092148173250036947093091097.0 200867255532373784442745261542645325315275374222849104412672.0)))
(assert (and (>= abs0 0.0) (>= sigma 2.0) (< sigma (* (/ 4.0 3.0) _k0)) (= (* abs0 abs0) (* sigma sigma)) (or (< (+ (- 2.0) sigma) 0.0) (<= (+ 4.0 (* (- (/ 3.0 4.0)) (* sigma sigma))) 0.0) (<= (+ (* (- 1.0) abs0) (* _k0 abs0)) 0.0) (<= (+ (* (- 3.0) abs0) (* 3.0 _k0 abs0)) 0.0))))
(check-sat)
(exit)
