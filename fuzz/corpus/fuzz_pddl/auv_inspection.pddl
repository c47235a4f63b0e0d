; The AUV structure-inspection domain of "Dynamically Extending Planning Models using an
; Ontology" (Figure 2), completed where the figure is a fragment: two vehicles move between
; roadmap waypoints (fast hover arrives only near the target; controlled hover and
; correct_position reach it), observe inspection points, and inspect a pillar as a whole
; while the other vehicle lights it. The light's duration is the planner's choice. Beyond the
; figure: observe_pillar names the waypoint the light comes from, which must be oblique to the
; camera's (the figure's pillar_illuminated becomes lit_from, which says where from).
(define (domain auv_inspection)
  (:requirements :typing :durative-actions :duration-inequalities :fluents)
  (:types vehicle waypoint inspectionpoint pillar)
  (:predicates
    (at ?v - vehicle ?wp - waypoint)
    (near ?v - vehicle ?wp - waypoint)
    (connected ?from ?to - waypoint)
    (cansee ?v - vehicle ?ip - inspectionpoint ?wp - waypoint)
    (can_observe_pillar ?v - vehicle ?wp - waypoint ?p - pillar)
    (lit_from ?wp - waypoint ?p - pillar)
    (oblique ?light ?camera - waypoint ?p - pillar)
    (observed_pillar ?p - pillar))
  (:functions
    (distance ?from ?to - waypoint)
    (invtime ?v - vehicle)
    (observed ?ip - inspectionpoint)
    (obs ?ip - inspectionpoint ?wp - waypoint))

  ; Fast: the vehicle ends near the target and must correct its position.
  (:durative-action do_hover_fast
    :parameters (?v - vehicle ?from ?to - waypoint)
    :duration (= ?duration (* (distance ?from ?to) (invtime ?v)))
    :condition (and (at start (at ?v ?from)) (at start (connected ?from ?to)))
    :effect (and (at start (not (at ?v ?from))) (at end (near ?v ?to))))

  ; Controlled: twice as slow, but the vehicle arrives at the target.
  (:durative-action do_hover_controlled
    :parameters (?v - vehicle ?from ?to - waypoint)
    :duration (= ?duration (* 2 (* (distance ?from ?to) (invtime ?v))))
    :condition (and (at start (at ?v ?from)) (at start (connected ?from ?to)))
    :effect (and (at start (not (at ?v ?from))) (at end (at ?v ?to))))

  (:durative-action correct_position
    :parameters (?v - vehicle ?wp - waypoint)
    :duration (= ?duration 3)
    :condition (at start (near ?v ?wp))
    :effect (and (at start (not (near ?v ?wp))) (at end (at ?v ?wp))))

  ; Each observation adds the fraction of the point this waypoint shows (obs).
  (:durative-action observe_inspection_point
    :parameters (?v - vehicle ?wp - waypoint ?ip - inspectionpoint)
    :duration (= ?duration 10)
    :condition (and (at start (at ?v ?wp)) (at start (cansee ?v ?ip ?wp)))
    :effect (and (at start (not (cansee ?v ?ip ?wp))) (at start (not (at ?v ?wp)))
                 (at end (increase (observed ?ip) (obs ?ip ?wp))) (at end (near ?v ?wp))))

  ; The light stays on as long as the planner decides; the vehicle holds its position.
  (:durative-action illuminate_pillar
    :parameters (?v - vehicle ?wp - waypoint ?p - pillar)
    :duration (>= ?duration 0)
    :condition (and (over all (at ?v ?wp)) (at start (can_observe_pillar ?v ?wp ?p)))
    :effect (and (at start (lit_from ?wp ?p)) (at start (not (can_observe_pillar ?v ?wp ?p)))
                 (at end (not (lit_from ?wp ?p))) (at end (can_observe_pillar ?v ?wp ?p))))

  ; Observing a pillar from afar needs the other vehicle's light over the whole observation,
  ; shone from an oblique angle (the ontology says which light waypoints are).
  (:durative-action observe_pillar
    :parameters (?v - vehicle ?wp - waypoint ?p - pillar ?light - waypoint)
    :duration (= ?duration 10)
    :condition (and (at start (at ?v ?wp)) (at start (can_observe_pillar ?v ?wp ?p))
                    (at start (oblique ?light ?wp ?p)) (over all (lit_from ?light ?p)))
    :effect (and (at start (not (can_observe_pillar ?v ?wp ?p))) (at start (not (at ?v ?wp)))
                 (at end (observed_pillar ?p)) (at end (near ?v ?wp))))
)
