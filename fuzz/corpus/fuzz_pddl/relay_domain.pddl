; Two vehicles, one lights a pillar while the other observes it: the observation needs the
; light over its whole duration, so the plan needs concurrency (the paper's Figure 5).
(define (domain relay)
  (:requirements :typing :durative-actions :duration-inequalities :fluents)
  (:types vehicle waypoint pillar)
  (:predicates (at ?v - vehicle ?w - waypoint) (connected ?a ?b - waypoint) (lit ?p - pillar)
               (observed ?p - pillar) (sees ?w - waypoint ?p - pillar))
  (:functions (distance ?a ?b - waypoint) (moves))
  (:durative-action move
    :parameters (?v - vehicle ?a ?b - waypoint)
    :duration (= ?duration (distance ?a ?b))
    :condition (and (at start (at ?v ?a)) (at start (connected ?a ?b)))
    :effect (and (at start (not (at ?v ?a))) (at end (at ?v ?b)) (at end (increase (moves) 1))))
  (:durative-action light
    :parameters (?v - vehicle ?w - waypoint ?p - pillar)
    :duration (>= ?duration 0)
    :condition (and (over all (at ?v ?w)) (at start (sees ?w ?p)))
    :effect (and (at start (lit ?p)) (at end (not (lit ?p)))))
  (:durative-action observe
    :parameters (?v - vehicle ?w - waypoint ?p - pillar)
    :duration (= ?duration 10)
    :condition (and (at start (at ?v ?w)) (at start (sees ?w ?p)) (over all (lit ?p))
                    (over all (at ?v ?w)))
    :effect (at end (observed ?p))))
