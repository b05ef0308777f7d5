name: run it twice
tags: [run, say, turn]
world: office
turns:
  - "say hello"
  - "that's it"
  - "run it"
  - "turn left"
  - "say goodbye"
  - "done"
  - "go"
replies:
  - {turn: 3, match: 'terminated at the end'}
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Say("goodbye") then 4)
  ::V(4, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 4
  said: ["hello", "goodbye"]
  photos: 0
