; One key, two doors: no plan, but only search can tell.
(define (problem one_key) (:domain rovers)
  (:objects r1 - rover a - place)
  (:init (at r1 a) (has_key r1) (= (samples) 0) (= (speed r1) 1))
  (:goal (and (opened a) (has_key r1))))
