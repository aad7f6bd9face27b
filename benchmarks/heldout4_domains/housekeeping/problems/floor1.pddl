; First floor: the robot is in the hallway; the linen closet is open, rooms 101 and 102 are closed,
; both with unmade beds and full trash bins; two sets of sheets and a stack of towels are in the closet.
(define (problem floor1)
  (:domain housekeeping)
  (:instruction "Open the door to room 101.")
  (:objects maid_bot - robot
            hallway linen_closet - location
            room_101 room_102 - room
            fresh_sheets_a fresh_sheets_b - linen
            towel_stack - supply)
  (:init (robot_at maid_bot hallway)
         (next_to hallway linen_closet) (next_to linen_closet hallway)
         (next_to hallway room_101) (next_to room_101 hallway)
         (next_to hallway room_102) (next_to room_102 hallway)
         (door_open hallway) (door_open linen_closet)
         (item_at fresh_sheets_a linen_closet) (item_at fresh_sheets_b linen_closet)
         (item_at towel_stack linen_closet)
         (trash_full room_101) (trash_full room_102))
  (:goal (door_open room_101)))
