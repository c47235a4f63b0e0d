; A small inspection domain that uses every construct the tool chain supports.
(define (domain Inspection)
  (:requirements :typing :durative-actions :duration-inequalities :fluents
                 :negative-preconditions :disjunctive-preconditions :equality
                 :conditional-effects :universal-preconditions :existential-preconditions
                 :timed-initial-literals)
  (:types vehicle point - object waypoint inspectionpoint - point pillar)
  (:constants base - waypoint)
  (:predicates (at ?v - vehicle ?w - waypoint) (connected ?a ?b - waypoint)
               (lit ?p - pillar) (observed_pillar ?p - pillar) (daylight)
               (free ?v - vehicle) (sees ?w - waypoint ?x - (either pillar inspectionpoint)))
  (:functions (distance ?a ?b - waypoint) (speed ?v - vehicle) - number
              (observed ?ip - inspectionpoint) (energy ?v - vehicle))
  (:durative-action move
    :parameters (?v - vehicle ?from ?to - waypoint)
    :duration (= ?duration (/ (distance ?from ?to) (speed ?v)))
    :condition (and (at start (at ?v ?from)) (at start (connected ?from ?to))
                    (at start (not (= ?from ?to))) (over all (free ?v))
                    (at start (>= (energy ?v) (* 2 (distance ?from ?to)))))
    :effect (and (at start (not (at ?v ?from))) (at end (at ?v ?to))
                 (at end (decrease (energy ?v) (* 2 (distance ?from ?to))))))
  (:durative-action light
    :parameters (?v - vehicle ?w - waypoint ?p - pillar)
    :duration (and (>= ?duration 0) (<= ?duration 100))
    :condition (and (over all (at ?v ?w)) (at start (sees ?w ?p)))
    :effect (and (at start (lit ?p)) (at end (not (lit ?p)))))
  (:durative-action observe
    :parameters (?v - vehicle ?w - waypoint ?p - pillar)
    :duration (= ?duration 10)
    :condition (and (at start (at ?v ?w)) (over all (lit ?p))
                    (at start (or (daylight) (exists (?u - vehicle) (not (free ?u))))))
    :effect (and (at end (observed_pillar ?p))
                 (at end (forall (?q - pillar) (when (lit ?q) (observed_pillar ?q))))))
  (:action recharge
    :parameters (?v - vehicle)
    :precondition (and (at ?v base) (forall (?p - pillar) (imply (lit ?p) (daylight))))
    :effect (and (assign (energy ?v) 100) (increase (speed ?v) 0.5) (scale-up (speed ?v) 1.5)))
)
