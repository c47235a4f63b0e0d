; Two firings of one kiln, either of which makes it ready; baking needs it ready throughout.
(define (domain kiln)
  (:requirements :typing :durative-actions)
  (:types kiln piece)
  (:predicates (ready ?k - kiln) (fired-a ?k - kiln) (fired-b ?k - kiln) (baked ?p - piece))
  (:durative-action fire-a
    :parameters (?k - kiln)
    :duration (= ?duration 20)
    :effect (and (at start (ready ?k)) (at end (not (ready ?k))) (at end (fired-a ?k))))
  (:durative-action fire-b
    :parameters (?k - kiln)
    :duration (= ?duration 20)
    :effect (and (at start (ready ?k)) (at end (not (ready ?k))) (at end (fired-b ?k))))
  (:durative-action bake
    :parameters (?p - piece ?k - kiln)
    :duration (= ?duration 5)
    :condition (over all (ready ?k))
    :effect (at end (baked ?p))))
