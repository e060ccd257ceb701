; The solvable twin of one-coin.pddl.
(define (problem two-coins)
  (:domain shop)
  (:objects entrance store - room gold silver - coin bread milk - item)
  (:init (at entrance) (corridor entrance store) (corridor store entrance) (coin gold) (coin silver)
         (sold-in bread store) (sold-in milk store))
  (:goal (and (has bread) (has milk))))
