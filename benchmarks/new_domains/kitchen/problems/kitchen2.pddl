; The robot holds the garlic. A chopped tomato lies on the cutting board, a potato on the counter.
; The stove is on, the oven is off, the fridge is empty.
(define (problem kitchen2)
  (:domain kitchen)
  (:instruction "Cook the tomato.")
  (:objects fridge counter cutting-board stove oven - place
            tomato potato garlic - ingredient)
  (:init (gripping garlic)
         (stored-in tomato cutting-board) (chopped tomato)
         (stored-in potato counter)
         (cutting-spot cutting-board)
         (heat-spot stove) (heat-spot oven)
         (burner-lit stove))
  (:goal (cooked tomato)))
