; Nothing drives to e.
(define (problem unreachable) (:domain rovers)
  (:objects r1 - rover a b e - place)
  (:init (at r1 a) (road a b) (= (length a b) 1) (= (speed r1) 1) (= (samples) 0))
  (:goal (at r1 e)))
