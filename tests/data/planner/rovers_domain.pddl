; Independent vehicles on roads, a counter goal, a one-way door, and a key that opens one door.
(define (domain rovers)
  (:requirements :typing :durative-actions :fluents :negative-preconditions
                 :disjunctive-preconditions)
  (:types rover place)
  (:predicates (at ?r - rover ?p - place) (road ?a ?b - place) (blocked ?p - place)
               (has_key ?r - rover) (opened ?p - place) (lamp ?p - place) (sun))
  (:functions (length ?a ?b - place) (samples) (speed ?r - rover))
  (:durative-action drive
    :parameters (?r - rover ?a ?b - place)
    :duration (= ?duration (/ (length ?a ?b) (speed ?r)))
    :condition (and (at start (at ?r ?a)) (at start (road ?a ?b)) (over all (not (blocked ?b))))
    :effect (and (at start (not (at ?r ?a))) (at end (at ?r ?b))))
  (:durative-action sample
    :parameters (?r - rover ?p - place)
    :duration (= ?duration 2)
    :condition (and (over all (at ?r ?p)) (at start (or (lamp ?p) (sun))))
    :effect (at end (increase (samples) 1)))
  (:action open_door
    :parameters (?r - rover ?p - place)
    :precondition (and (has_key ?r) (at ?r ?p) (not (opened ?p)))
    :effect (and (opened ?p) (not (has_key ?r)))))
