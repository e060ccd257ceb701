; Two cities, one airplane, four packages.
(define (problem logistics-2-4)
  (:domain logistics)
  (:objects north south - city
            north-port south-port - airport
            north-depot south-depot - location
            north-truck south-truck - truck
            plane - airplane
            p1 p2 p3 p4 - package)
  (:init (in-city north-port north) (in-city north-depot north)
         (in-city south-port south) (in-city south-depot south)
         (at north-truck north-depot) (at south-truck south-port) (at plane north-port)
         (at p1 north-depot) (at p2 north-depot) (at p3 south-depot) (at p4 north-port))
  (:goal (and (at p1 south-depot) (at p2 south-port) (at p3 north-depot) (at p4 south-depot))))
