; A dirty red shirt and dirty blue jeans in the basket; washed white socks still in the washing machine.
(define (problem basket1)
  (:domain laundry)
  (:instruction "Wash the red shirt.")
  (:objects washing-machine tumble-dryer - machine
            red-shirt blue-jeans white-socks - garment)
  (:init (is-washer washing-machine) (is-dryer tumble-dryer)
         (in-hamper red-shirt) (soiled red-shirt)
         (in-hamper blue-jeans) (soiled blue-jeans)
         (loaded white-socks washing-machine) (laundered white-socks)
         (machine-free tumble-dryer))
  (:goal (laundered red-shirt)))
