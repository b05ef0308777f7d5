name: back up then beep then half a metre
tags: [pending_question_yields, hole_distance, move, say, british]
world: office
turns:
  - "back up"
  - "and say beep beep"
  - "half a metre"
  - "done"
replies:
  - {turn: 1, match: 'How far should I move back'}
  - {turn: 2, match: 'Added step 2: say "beep beep"'}
  - {turn: 3, match: 'Step 1 is now: move back 0\.5 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(-0.5, 0, 0, 0.5, 0.5) then 2),
  V(2, do Say("beep beep") then 3)
  ::V(3, end)
  ::nil)
