; The planner chooses the duration of 'cover' so that it encloses 'work'.
(define (domain envelope)
  (:requirements :durative-actions :duration-inequalities)
  (:predicates (covered) (done) (free))
  (:durative-action cover
    :parameters ()
    :duration (>= ?duration 0)
    :condition (at start (free))
    :effect (and (at start (not (free))) (at start (covered)) (at end (not (covered)))
                 (at end (free))))
  (:durative-action work
    :parameters ()
    :duration (= ?duration 4)
    :condition (over all (covered))
    :effect (at end (done))))
