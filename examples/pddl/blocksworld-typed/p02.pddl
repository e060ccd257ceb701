; 7 blocks: a tower of five and two singles, goal: two towers.
(define (problem typed-7)
  (:domain blocks-typed)
  (:objects red green blue yellow white black orange - block)
  (:init (handempty)
         (ontable red) (on green red) (on blue green) (on yellow blue) (on white yellow) (clear white)
         (ontable black) (clear black) (ontable orange) (clear orange))
  (:goal (and (on red white) (on white black) (on green orange) (on orange yellow) (on yellow blue))))
