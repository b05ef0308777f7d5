# "say mind out" while the robot asks how far is a new step; "half a metre" then answers the move.
name: go backwards then say mind out then half a metre
tags: [pending_question_yields, hole_distance, move, say, british, complete]
world: office
turns:
  - "go backwards"
  - "and say mind out"
  - "half a metre"
  - "that's the lot"
replies:
  - {turn: 1, match: '(?i)how far'}
  - {turn: 2, match: 'Added step 2: say "mind out"'}
  - {turn: 3, match: 'Step 1 is now: move back 0\.5 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(-0.5, 0, 0, 0.5, 0.5) then 2),
  V(2, do Say("mind out") then 3)
  ::V(3, end)
  ::nil)
