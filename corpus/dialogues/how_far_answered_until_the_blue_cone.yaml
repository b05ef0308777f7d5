name: how far answered until the blue cone
tags: [act_answer, loop, say]
world: office
turns:
  - "move forward"
  - "until you see the blue cone"
  - "say found it"
  - "nothing else"
replies:
  - {turn: 1, match: 'How far should I move forward, or until what\?'}
  - {turn: 2, match: 'Step 1 is now: move forward until I see the blue cone'}
  - {turn: 3, match: 'Added step 2: say "found it"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("blue cone") then 2),
  V(2, do Say("found it") then 3)
  ::V(3, end)
  ::nil)
