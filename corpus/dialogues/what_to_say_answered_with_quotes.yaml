name: what to say answered with quotes
tags: [act_answer, navigate, say]
world: office
turns:
  - "go to the lab and say something"
  - "um, \"the meeting starts at noon\""
  - "that's all for now"
replies:
  - {turn: 1, match: 'What should I say\?'}
  - {turn: 2, match: 'Step 2 is now: say "the meeting starts at noon"'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("the meeting starts at noon") then 3)
  ::V(3, end)
  ::nil)
