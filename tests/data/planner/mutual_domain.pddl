; Two actions that can only start together: each one's start gives the other's invariant,
; and both starts add (p1). Two adds of one fact at one happening do not interfere (PDDL2.1).
(define (domain mutual) (:requirements :durative-actions :duration-inequalities)
  (:predicates (p0) (p1) (p4))
  (:durative-action a1 :parameters ()
    :duration (and (>= ?duration 4) (<= ?duration 9))
    :condition (and (over all (p0)) (over all (p4)))
    :effect (and (at start (p1)) (at start (p4))))
  (:durative-action a2 :parameters ()
    :duration (= ?duration 7)
    :condition (over all (p4))
    :effect (and (at start (p0)) (at start (p1)) (at end (not (p0))))))
