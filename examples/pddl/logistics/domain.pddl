; Logistics: trucks move packages within a city, airplanes between airports.
(define (domain logistics)
  (:requirements :strips :typing)
  (:types truck airplane - vehicle
          package vehicle - physobj
          airport location - place
          city place physobj - object)
  (:predicates (in-city ?loc - place ?c - city)
               (at ?obj - physobj ?loc - place)
               (in ?p - package ?v - vehicle))

  (:action load-truck
    :parameters (?p - package ?t - truck ?loc - place)
    :precondition (and (at ?t ?loc) (at ?p ?loc))
    :effect (and (not (at ?p ?loc)) (in ?p ?t)))

  (:action load-airplane
    :parameters (?p - package ?a - airplane ?loc - airport)
    :precondition (and (at ?p ?loc) (at ?a ?loc))
    :effect (and (not (at ?p ?loc)) (in ?p ?a)))

  (:action unload-truck
    :parameters (?p - package ?t - truck ?loc - place)
    :precondition (and (at ?t ?loc) (in ?p ?t))
    :effect (and (not (in ?p ?t)) (at ?p ?loc)))

  (:action unload-airplane
    :parameters (?p - package ?a - airplane ?loc - airport)
    :precondition (and (in ?p ?a) (at ?a ?loc))
    :effect (and (not (in ?p ?a)) (at ?p ?loc)))

  (:action drive-truck
    :parameters (?t - truck ?from - place ?to - place ?c - city)
    :precondition (and (at ?t ?from) (in-city ?from ?c) (in-city ?to ?c))
    :effect (and (not (at ?t ?from)) (at ?t ?to)))

  (:action fly-airplane
    :parameters (?a - airplane ?from - airport ?to - airport)
    :precondition (at ?a ?from)
    :effect (and (not (at ?a ?from)) (at ?a ?to))))
