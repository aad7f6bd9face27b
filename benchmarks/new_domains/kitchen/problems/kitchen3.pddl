; Salmon in the fridge, a chopped lemon on the cutting board, a cooked pepper left on the stove (now off).
(define (problem kitchen3)
  (:domain kitchen)
  (:instruction "Cook the salmon.")
  (:objects fridge cutting-board stove - place
            salmon lemon pepper - ingredient)
  (:init (hands-empty)
         (stored-in salmon fridge)
         (stored-in lemon cutting-board) (chopped lemon)
         (stored-in pepper stove) (cooked pepper)
         (cutting-spot cutting-board)
         (heat-spot stove))
  (:goal (cooked salmon)))
