name: what have we got after a delete
tags: [act_readback]
world: office
turns:
  - "go to the lab"
  - "say hi"
  - "turn left"
  - "take a photo"
  - "delete step 2"
  - "what have we got"
  - "that's everything"
replies:
  - {turn: 5, match: 'Deleted step 2 \(say "hi"\)\.'}
  - {turn: 6, match: '1\. Go to the lab\.'}
  - {turn: 6, match: '2\. Turn 90° left\.'}
  - {turn: 6, match: '3\. Take a photo\.'}
  - {turn: 6, match: '^(?![\s\S]*"hi")'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: []
