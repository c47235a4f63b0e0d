(define (problem envelope1) (:domain envelope)
  (:init (free))
  (:goal (done)))
