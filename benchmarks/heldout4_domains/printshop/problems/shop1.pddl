; Two flyers and a report in the queue; p1 is empty, p2 has A4 loaded; desk, room A and the binding station (bnd-st).
(define (problem shop1)
  (:domain printshop)
  (:instruction "Print rpt1 on A4.")
  (:objects fl1 fl2 rpt1 - doc
            p1 p2 - prt
            a4 gls - stk
            dsk rm-a bnd-st - loc)
  (:init (qd fl1) (qd fl2) (qd rpt1)
         (empty p1) (ld p2 a4)
         (bdr bnd-st))
  (:goal (prtd rpt1 a4)))
