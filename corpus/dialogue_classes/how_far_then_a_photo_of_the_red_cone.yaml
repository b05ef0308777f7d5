name: how far then a photo of the red cone
tags: [pending_question_yields, hole_distance, move, photo, aimed_photo, complete]
world: office
turns:
  - "go to the hallway"
  - "move forward"
  - "then take a picture of the red cone"
  - "2 metres"
  - "done"
replies:
  - {turn: 2, match: 'How far should I move forward, or until what\?'}
  - {turn: 3, match: 'Added steps 3-4: turn to face the red cone; take a photo'}
  - {turn: 4, match: 'Step 2 is now: move forward 2 m'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do LookAt("red cone") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
