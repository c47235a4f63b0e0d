; Both firings are wanted: the second one's start re-adds (ready k) while a bake may be reading it.
(define (problem two-firings) (:domain kiln)
  (:objects k - kiln p1 p2 - piece)
  (:init)
  (:goal (and (baked p1) (baked p2) (fired-a k) (fired-b k))))
