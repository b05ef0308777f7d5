name: what if not asked
tags: [hole_else, if, asked, say, run, run_asked]
world: office
turns:
  - "if the door is open say it is open"
  - "say closed"
  - "that's all"
  - "go"
  - "yes"
replies:
  - {turn: 1, match: 'What should I do if the answer to ''is the door open\?'' is no\?'}
program: |
  P(V(1, if Asked("is the door open?") then 2 else 3),
  V(2, do Say("it is open") then 4)
  ::V(3, do Say("closed") then 4)
  ::V(4, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 4
  said: ["it is open"]
  photos: 0
