name: until what then a photo then the red cone
tags: [pending_question_yields, hole_distance, do_until, visible, photo]
world: office
turns:
  - "go forward until"
  - "take a photo"
  - "until you see the red cone"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: take a photo'}
  - {turn: 3, match: 'Step 1 is now: move forward until I see the red cone'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("red cone") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
