; Second floor: the robot is in the linen closet carrying a set of sheets; room 201 is open,
; rooms 202 and 203 are closed; room 203's bed is already made; trash is full in 201 and 202;
; a towel stack and a soap basket are in the closet.
(define (problem floor2)
  (:domain housekeeping)
  (:instruction "Make the bed in room 201.")
  (:objects maid_bot - robot
            hallway linen_closet - location
            room_201 room_202 room_203 - room
            fresh_sheets_a - linen
            towel_stack soap_basket - supply)
  (:init (robot_at maid_bot linen_closet) (carrying maid_bot fresh_sheets_a)
         (next_to hallway linen_closet) (next_to linen_closet hallway)
         (next_to hallway room_201) (next_to room_201 hallway)
         (next_to hallway room_202) (next_to room_202 hallway)
         (next_to hallway room_203) (next_to room_203 hallway)
         (door_open hallway) (door_open linen_closet) (door_open room_201)
         (bed_made room_203)
         (item_at towel_stack linen_closet) (item_at soap_basket linen_closet)
         (trash_full room_201) (trash_full room_202))
  (:goal (bed_made room_201)))
