; 6 blocks in two towers, goal: one tower in a new order.
(define (problem blocks-6-0)
  (:domain blocks)
  (:objects a b c d e f)
  (:init (handempty)
         (ontable a) (on b a) (on c b) (clear c)
         (ontable d) (on e d) (on f e) (clear f))
  (:goal (and (on a f) (on f c) (on c e) (on e b) (on b d))))
