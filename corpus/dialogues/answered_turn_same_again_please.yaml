name: answered turn same again please
tags: [act_repeat, act_answer, turn, photo]
world: office
turns:
  - "turn"
  - "right"
  - "same again please"
  - "take a photo"
  - "ok that's all"
replies:
  - {turn: 1, match: 'Which way should I turn, left or right\?'}
  - {turn: 2, match: 'Step 1 is now: turn 90° right'}
  - {turn: 3, match: 'Added step 2: turn 90° right'}
  - {turn: 4, match: 'Added step 3: take a photo'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
