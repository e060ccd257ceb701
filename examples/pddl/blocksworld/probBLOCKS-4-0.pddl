; 4 blocks: one tower d-c-b-a (a on top) reversed.
(define (problem blocks-4-0)
  (:domain blocks)
  (:objects a b c d)
  (:init (handempty)
         (ontable d) (on c d) (on b c) (on a b) (clear a))
  (:goal (and (on d c) (on c b) (on b a))))
