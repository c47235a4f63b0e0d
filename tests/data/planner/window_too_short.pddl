(define (problem window2) (:domain window)
  (:init (at 5 (gate_open)) (at 7 (not (gate_open))))
  (:goal (through)))
