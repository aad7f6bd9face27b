; The wool sweater is washed and sits in the tumble dryer; the green towel is washed and dried
; but not folded; the black dress is dirty. All but the sweater are in the basket; the washer is empty.
(define (problem basket2)
  (:domain laundry)
  (:instruction "Fold the green towel.")
  (:objects washing-machine tumble-dryer - machine
            wool-sweater green-towel black-dress - garment)
  (:init (is-washer washing-machine) (is-dryer tumble-dryer)
         (loaded wool-sweater tumble-dryer) (laundered wool-sweater)
         (in-hamper green-towel) (laundered green-towel) (tumble-dried green-towel)
         (in-hamper black-dress) (soiled black-dress)
         (machine-free washing-machine))
  (:goal (folded green-towel)))
