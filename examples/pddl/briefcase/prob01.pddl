; Bring the dictionary to the office, the paycheck to the bank and the keys home.
(define (problem briefcase-3)
  (:domain briefcase)
  (:objects home office bank - location dictionary paycheck keys - portable)
  (:init (is-at home) (at dictionary home) (at paycheck home) (at keys bank))
  (:goal (and (at dictionary office) (at paycheck bank) (at keys home) (is-at home)
              (not (in dictionary)) (not (in paycheck)))))
