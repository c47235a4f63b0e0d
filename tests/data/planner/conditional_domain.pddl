(define (domain conditional)
  (:requirements :conditional-effects)
  (:predicates (p) (q))
  (:action flip
    :parameters ()
    :precondition (p)
    :effect (when (p) (q))))
