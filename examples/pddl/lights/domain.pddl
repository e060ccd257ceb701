; Dark rooms: a room can be entered if it is lit or the robot carries a torch (or/exists),
; and the goal says every dirty room must have been cleaned (forall/imply).
(define (domain lights)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions
                 :existential-preconditions :universal-preconditions :equality)
  (:types room torch)
  (:predicates (at ?r - room) (door ?a ?b - room) (lit ?r - room) (dirty ?r - room) (clean ?r - room)
               (lying ?t - torch ?r - room) (carrying ?t - torch) (switch ?r - room))

  (:action go
    :parameters (?from ?to - room)
    :precondition (and (at ?from) (or (door ?from ?to) (door ?to ?from))
                       (or (lit ?to) (exists (?t - torch) (carrying ?t))))
    :effect (and (at ?to) (not (at ?from))))

  (:action take
    :parameters (?t - torch ?r - room)
    :precondition (and (at ?r) (lying ?t ?r))
    :effect (and (carrying ?t) (not (lying ?t ?r))))

  (:action flip
    :parameters (?r - room)
    :precondition (and (at ?r) (switch ?r) (not (lit ?r)))
    :effect (lit ?r))

  (:action clean
    :parameters (?r - room)
    :precondition (and (at ?r) (dirty ?r) (or (lit ?r) (not (exists (?t - torch) (not (carrying ?t))))))
    :effect (and (clean ?r) (not (dirty ?r)))))
