; A poster and a flyer queued; booklet bk1 is printed on A4 and lies unbound on the desk; p1 has glossy paper, p2 is empty; desk, rooms A and B, binding station.
(define (problem shop3)
  (:domain printshop)
  (:instruction "Bind bk1.")
  (:objects pst1 fl1 bk1 - doc
            p1 p2 - prt
            a4 gls crd - stk
            dsk rm-a rm-b bnd-st - loc)
  (:init (qd pst1) (qd fl1)
         (prtd bk1 a4) (at bk1 dsk)
         (ld p1 gls) (empty p2)
         (bdr bnd-st))
  (:goal (bnd bk1)))
