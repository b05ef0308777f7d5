name: drive forward then on my way then the wall
tags: [pending_question_yields, hole_distance, do_until, obstacle, say, complete]
world: office
turns:
  - "drive forward"
  - "then say on my way"
  - "until you hit the wall"
  - "done"
replies:
  - {turn: 1, match: 'How far should I move forward, or until what\?'}
  - {turn: 2, match: 'Added step 2: say "on my way"'}
  - {turn: 3, match: 'Step 1 is now: move forward until something is within 0\.5 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
  V(2, do Say("on my way") then 3)
  ::V(3, end)
  ::nil)
