; Two reports queued; mem1 is already printed on A4 and sits in p1's tray; p1 has A4, p2 has card stock; desk, room B and the binding station.
(define (problem shop2)
  (:domain printshop)
  (:instruction "Take mem1 out of p1 and put it on the desk.")
  (:objects rpt1 rpt2 mem1 - doc
            p1 p2 - prt
            a4 crd - stk
            dsk rm-b bnd-st - loc)
  (:init (qd rpt1) (qd rpt2)
         (prtd mem1 a4) (in mem1 p1)
         (ld p1 a4) (ld p2 crd)
         (bdr bnd-st))
  (:goal (at mem1 dsk)))
