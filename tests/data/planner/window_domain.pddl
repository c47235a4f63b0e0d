; A gate open only between two timed initial literals.
(define (domain window)
  (:requirements :durative-actions :timed-initial-literals)
  (:predicates (gate_open) (through))
  (:durative-action pass
    :parameters ()
    :duration (= ?duration 3)
    :condition (over all (gate_open))
    :effect (at end (through))))
