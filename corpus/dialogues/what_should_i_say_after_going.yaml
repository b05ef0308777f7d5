name: what should i say after going
tags: [hole_say, say, navigate, run]
world: office
turns:
  - "go to the barista"
  - "and say"
  - "good morning"
  - "done"
  - "go"
replies:
  - {turn: 2, match: 'What should I say\?'}
program: |
  P(V(1, do Navigate("barista") then 2),
  V(2, do Say("good morning") then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: ["good morning"]
  photos: 0
  near: {landmark: "barista", within: 0.8}
