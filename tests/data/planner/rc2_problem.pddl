(define (problem rc2p) (:domain rc2) (:init) (:goal (done)))
