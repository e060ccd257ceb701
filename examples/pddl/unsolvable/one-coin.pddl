; Two items, one coin: solvable in the delete relaxation, unsolvable for real (the search must exhaust it).
(define (problem one-coin)
  (:domain shop)
  (:objects entrance store - room gold - coin bread milk - item)
  (:init (at entrance) (corridor entrance store) (corridor store entrance) (coin gold)
         (sold-in bread store) (sold-in milk store))
  (:goal (and (has bread) (has milk))))
