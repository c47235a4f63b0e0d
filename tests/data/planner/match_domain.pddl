; Required concurrency: a fuse can only be mended while a match burns.
(define (domain match)
  (:requirements :typing :durative-actions)
  (:types match fuse)
  (:predicates (unused ?m - match) (light) (handfree) (mended ?f - fuse))
  (:durative-action light_match
    :parameters (?m - match)
    :duration (= ?duration 8)
    :condition (at start (unused ?m))
    :effect (and (at start (not (unused ?m))) (at start (light)) (at end (not (light)))))
  (:durative-action mend_fuse
    :parameters (?f - fuse)
    :duration (= ?duration 5)
    :condition (and (at start (handfree)) (over all (light)))
    :effect (and (at start (not (handfree))) (at end (handfree)) (at end (mended ?f)))))
