; Carrot and celery in the fridge, an onion in the pantry; the stove is off.
(define (problem kitchen1)
  (:domain kitchen)
  (:instruction "Chop the carrot.")
  (:objects fridge pantry cutting-board stove - place
            carrot celery onion - ingredient)
  (:init (hands-empty)
         (stored-in carrot fridge) (stored-in celery fridge) (stored-in onion pantry)
         (cutting-spot cutting-board)
         (heat-spot stove))
  (:goal (chopped carrot)))
