; Two washing machines (washer-left, washer-right) and one tumble dryer, all empty.
; Dirty: the yellow pyjamas and the striped socks; the denim jacket is clean, dried and folded.
(define (problem basket3)
  (:domain laundry)
  (:instruction "Wash and dry the yellow pyjamas.")
  (:objects washer-left washer-right tumble-dryer - machine
            yellow-pyjamas striped-socks denim-jacket - garment)
  (:init (is-washer washer-left) (is-washer washer-right) (is-dryer tumble-dryer)
         (machine-free washer-left) (machine-free washer-right) (machine-free tumble-dryer)
         (in-hamper yellow-pyjamas) (soiled yellow-pyjamas)
         (in-hamper striped-socks) (soiled striped-socks)
         (in-hamper denim-jacket) (laundered denim-jacket) (tumble-dried denim-jacket) (folded denim-jacket))
  (:goal (and (laundered yellow-pyjamas) (tumble-dried yellow-pyjamas))))
