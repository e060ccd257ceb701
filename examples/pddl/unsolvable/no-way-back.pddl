; The goal room cannot be reached: unsolvable even in the delete relaxation.
(define (problem no-way-back)
  (:domain shop)
  (:objects entrance store vault - room gold - coin bread - item)
  (:init (at entrance) (corridor entrance store) (corridor vault store) (coin gold) (sold-in bread store))
  (:goal (and (has bread) (at vault))))
