name: kitchen barista and back to the hallway
tags: [navigate, if, visible, say, run]
world: office
turns:
  - "go to the kitchen. if you see the barista say good morning. after that, come back to the hallway."
  - "nothing"
  - "done"
  - "go"
replies:
  - {turn: 1, match: 'What should I do if I don''t see the barista\?'}
  - {turn: 2, match: 'All right: if I don''t see the barista, I''ll just go on\.'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("good morning") then 4)
  ::V(4, do Navigate("hallway") then 5)
  ::V(5, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 5
  said: ["good morning"]  # Navigate into the kitchen ends facing into it, and the barista is in there, in view
  photos: 0
  near: {landmark: "hallway", within: 0.5}
