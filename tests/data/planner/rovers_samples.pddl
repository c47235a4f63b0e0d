; Four samples by two rovers under a lamp: two at a time, 2 s each.
(define (problem samples) (:domain rovers)
  (:objects r1 r2 - rover a b - place)
  (:init (at r1 a) (at r2 b) (lamp a) (lamp b) (= (samples) 0) (= (speed r1) 1)
         (= (speed r2) 1))
  (:goal (>= (samples) 4)))
