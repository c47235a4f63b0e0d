; r1 drives a -> b -> c (3 + 4), r2 drives d -> e (5): they drive at once.
(define (problem two_rovers) (:domain rovers)
  (:objects r1 r2 - rover a b c d e - place)
  (:init (at r1 a) (at r2 d) (road a b) (road b c) (road d e) (road a c)
         (= (length a b) 3) (= (length b c) 4) (= (length d e) 5) (= (length a c) 20)
         (= (speed r1) 1) (= (speed r2) 1) (= (samples) 0))
  (:goal (and (at r1 c) (at r2 e)))
  (:metric minimize (total-time)))
