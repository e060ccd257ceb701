; The 3-block anomaly: c on a, b on the table; goal a on b on c.
(define (problem typed-3)
  (:domain blocks-typed)
  (:objects a b c - block)
  (:init (handempty) (ontable a) (on c a) (clear c) (ontable b) (clear b))
  (:goal (and (on a b) (on b c))))
