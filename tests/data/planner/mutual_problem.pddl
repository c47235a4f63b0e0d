(define (problem mutual-p) (:domain mutual) (:init) (:goal (p1)))
