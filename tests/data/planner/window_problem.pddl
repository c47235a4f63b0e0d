(define (problem window1) (:domain window)
  (:init (at 5 (gate_open)) (at 10 (not (gate_open))))
  (:goal (through)))
