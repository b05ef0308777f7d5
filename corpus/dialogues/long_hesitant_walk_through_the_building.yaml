name: long hesitant walk through the building
tags: [act_long, act_readback]
world: office
turns:
  - "um, go to the hallway"
  - "uh, take a photo"
  - "ok, so, um, go to the lab"
  - "if you see the hard hats, say wear your hard hat"
  - "nothing"
  - "um, drive forward until you see the shovel"
  - "uh, take a picture"
  - "hmm, turn right"
  - "er, no, turn left"
  - "ok um move forward 1 meter"
  - "so, like, go to the storeroom"
  - "wait 5 seconds"
  - "um what have we got so far"
  - "ok, uh, go to the kitchen"
  - "if you see the water bottle, take a photo, otherwise say no water"
  - "um, go to the coffee machine"
  - "say coffee"
  - "uh, undo that"
  - "say coffee time"
  - "um, face west"
  - "move forward 2 meters"
  - "hmm, make that 3 meters"
  - "go to the office"
  - "uh, say hi"
  - "um, turn around"
  - "go to the charging dock"
  - "um, yeah, that's it"
replies:
  - {turn: 4, match: 'What should I do if I don''t see the hard hats\?'}
  - {turn: 5, match: 'I''ll just go on'}
  - {turn: 9, match: 'Changed step 8: turn 90° right → turn 90° left\.'}
  - {turn: 13, match: '(?<!\d)4\. If I see the hard hats:'}
  - {turn: 13, match: '(?<!\d)5\. Say "wear your hard hat"\.'}
  - {turn: 13, match: '(?<!\d)6\. Move forward until I see the shovel\.'}
  - {turn: 13, match: '(?<!\d)8\. Turn 90° left\.'}
  - {turn: 18, match: 'Undone: took out step 17 \(say "coffee"\)\.'}
  - {turn: 22, match: 'Changed step 19: move forward 2 m → move forward 3 m\.'}
  - {turn: 26, match: 'Added step 23: go to the charging dock\.'}
  - {turn: 27, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, if Visible("hard hats") then 5 else 6)
  ::V(5, do Say("wear your hard hat") then 6)
  ::V(6, do Move(1, 0, 0, 0.5, 0.5) until Visible("shovel") then 7)
  ::V(7, do Photo() then 8)
  ::V(8, do Move(0, 0, 1.5708, 0.5, 0.5) then 9)
  ::V(9, do Move(1, 0, 0, 0.5, 0.5) then 10)
  ::V(10, do Navigate("storeroom") then 11)
  ::V(11, do Wait(5) then 12)
  ::V(12, do Navigate("kitchen") then 13)
  ::V(13, if Visible("water bottle") then 14 else 15)
  ::V(14, do Photo() then 16)
  ::V(15, do Say("no water") then 16)
  ::V(16, do Navigate("coffee machine") then 17)
  ::V(17, do Say("coffee time") then 18)
  ::V(18, do Face(3.1416) then 19)
  ::V(19, do Move(3, 0, 0, 0.5, 0.5) then 20)
  ::V(20, do Navigate("office") then 21)
  ::V(21, do Say("hi") then 22)
  ::V(22, do Move(0, 0, 3.1416, 0.5, 0.5) then 23)
  ::V(23, do Navigate("charging dock") then 24)
  ::V(24, end)
  ::nil)
tasks: []
