; Suite floor: the robot is in room 301, whose door is open; the suite 302 is closed with an
; adjoining lounge (suite_302_lounge) reached only through it; sheets and a minibar refill are in the
; hallway linen closet; a bathrobe was left in room 301; trash is full in room 301 and the lounge.
(define (problem floor3)
  (:domain housekeeping)
  (:instruction "Empty the trash in room 301.")
  (:objects maid_bot - robot
            hallway linen_closet - location
            room_301 suite_302 suite_302_lounge - room
            fresh_sheets_a fresh_sheets_b - linen
            minibar_refill bathrobe - supply)
  (:init (robot_at maid_bot room_301)
         (next_to hallway linen_closet) (next_to linen_closet hallway)
         (next_to hallway room_301) (next_to room_301 hallway)
         (next_to hallway suite_302) (next_to suite_302 hallway)
         (next_to suite_302 suite_302_lounge) (next_to suite_302_lounge suite_302)
         (door_open hallway) (door_open linen_closet) (door_open room_301) (door_open suite_302_lounge)
         (item_at fresh_sheets_a linen_closet) (item_at fresh_sheets_b linen_closet)
         (item_at minibar_refill linen_closet) (item_at bathrobe room_301)
         (trash_full room_301) (trash_full suite_302_lounge))
  (:goal (not (trash_full room_301))))
