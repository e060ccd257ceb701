; A shop: the robot moves along one-way corridors and spends coins to buy items.
(define (domain shop)
  (:requirements :strips :typing)
  (:types room coin item)
  (:predicates (at ?r - room) (corridor ?a ?b - room) (coin ?c - coin) (sold-in ?i - item ?r - room)
               (has ?i - item))

  (:action walk
    :parameters (?a ?b - room)
    :precondition (and (at ?a) (corridor ?a ?b))
    :effect (and (at ?b) (not (at ?a))))

  (:action buy
    :parameters (?c - coin ?i - item ?r - room)
    :precondition (and (at ?r) (coin ?c) (sold-in ?i ?r))
    :effect (and (has ?i) (not (coin ?c)))))
