# tests/test_chat.py: a step found by what it does, with the choice asked when two steps fit.
# "go east three feet" is two steps (face east, then the move): deleting step 4 removes only the first.
name: delete the left turn the second one
tags: [delete_step, hole_step, change_step, insert_step, turn, photo, face]
world: office
turns:
  - "turn left"
  - "take a picture"
  - "turn left"
  - "delete the left turn"
  - "the second one"
  - "change step 1 to turn right"
  - "insert wait two seconds after step 1"
  - "go east three feet"
  - "delete step 4"
  - "that's all"
replies:
  - {turn: 4, match: '^Do you mean step 1 \(turn 90° left\) or step 3 \(turn 90° left\)\?$'}
  - {turn: 5, match: 'Deleted step 3 \(turn 90° left\)\.'}
  - {turn: 8, match: 'Added steps 4-5: face east; move forward 0\.91 m\.'}
  - {turn: 9, match: 'Deleted step 4 \(face east\)\.'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Wait(2) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Move(0.9144, 0, 0, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
