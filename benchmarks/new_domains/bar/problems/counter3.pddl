; The coupe glass is empty with ice in it; the highball glass (lemonade, garnished with the cherry)
; was served already; the tumbler is empty. Only the orange peel is left on the garnish tray.
(define (problem counter3)
  (:domain bar)
  (:instruction "Pour apple juice into the tumbler.")
  (:objects coupe-glass highball-glass tumbler-glass - glass
            apple-juice ginger-ale lemonade - beverage
            orange-peel cherry - topping)
  (:init (glass-empty coupe-glass) (iced coupe-glass)
         (holds-drink highball-glass lemonade) (decorated highball-glass cherry) (served highball-glass)
         (glass-empty tumbler-glass)
         (in-tray orange-peel))
  (:goal (holds-drink tumbler-glass apple-juice)))
