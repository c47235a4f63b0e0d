; The AUV inspection domain (pddl/domains/auv_inspection.pddl) with every action renamed and
; its parameters in another order: the executor must run it through renamed_auv.map alone.
(define (domain renamed_auv)
  (:requirements :typing :durative-actions :duration-inequalities :fluents)
  (:types vehicle waypoint inspectionpoint pillar)
  (:predicates
    (at ?v - vehicle ?wp - waypoint)
    (near ?v - vehicle ?wp - waypoint)
    (connected ?from ?to - waypoint)
    (cansee ?v - vehicle ?ip - inspectionpoint ?wp - waypoint)
    (can_observe_pillar ?v - vehicle ?wp - waypoint ?p - pillar)
    (shining_on ?wp - waypoint ?p - pillar)
    (oblique ?light ?camera - waypoint ?p - pillar)
    (observed_pillar ?p - pillar))
  (:functions
    (distance ?from ?to - waypoint)
    (invtime ?v - vehicle)
    (observed ?ip - inspectionpoint)
    (obs ?ip - inspectionpoint ?wp - waypoint))
  (:durative-action glide
    :parameters (?from ?to - waypoint ?v - vehicle)
    :duration (= ?duration (* (distance ?from ?to) (invtime ?v)))
    :condition (and (at start (at ?v ?from)) (at start (connected ?from ?to)))
    :effect (and (at start (not (at ?v ?from))) (at end (near ?v ?to))))
  (:durative-action cruise
    :parameters (?to - waypoint ?v - vehicle ?from - waypoint)
    :duration (= ?duration (* 2 (* (distance ?from ?to) (invtime ?v))))
    :condition (and (at start (at ?v ?from)) (at start (connected ?from ?to)))
    :effect (and (at start (not (at ?v ?from))) (at end (at ?v ?to))))
  (:durative-action settle
    :parameters (?wp - waypoint ?v - vehicle)
    :duration (= ?duration 3)
    :condition (at start (near ?v ?wp))
    :effect (and (at start (not (near ?v ?wp))) (at end (at ?v ?wp))))
  (:durative-action scan
    :parameters (?ip - inspectionpoint ?wp - waypoint ?v - vehicle)
    :duration (= ?duration 10)
    :condition (and (at start (at ?v ?wp)) (at start (cansee ?v ?ip ?wp)))
    :effect (and (at start (not (cansee ?v ?ip ?wp))) (at start (not (at ?v ?wp)))
                 (at end (increase (observed ?ip) (obs ?ip ?wp))) (at end (near ?v ?wp))))
  (:durative-action shine
    :parameters (?p - pillar ?v - vehicle ?wp - waypoint)
    :duration (>= ?duration 0)
    :condition (and (over all (at ?v ?wp)) (at start (can_observe_pillar ?v ?wp ?p)))
    :effect (and (at start (shining_on ?wp ?p)) (at start (not (can_observe_pillar ?v ?wp ?p)))
                 (at end (not (shining_on ?wp ?p))) (at end (can_observe_pillar ?v ?wp ?p))))
  (:durative-action film
    :parameters (?light - waypoint ?p - pillar ?v - vehicle ?wp - waypoint)
    :duration (= ?duration 10)
    :condition (and (at start (at ?v ?wp)) (at start (can_observe_pillar ?v ?wp ?p))
                    (at start (oblique ?light ?wp ?p)) (over all (shining_on ?light ?p)))
    :effect (and (at start (not (can_observe_pillar ?v ?wp ?p))) (at start (not (at ?v ?wp)))
                 (at end (observed_pillar ?p)) (at end (near ?v ?wp))))
)
