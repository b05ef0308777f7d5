name: asked at the door nope
tags: [act_yes_no, act_run, asked, run_asked]
world: office
turns:
  - "if the door is open say it's open, otherwise say it's shut"
  - "that's everything"
  - "give it a go"
  - "nope"
run:
  status: terminated
  said: ["it's shut"]
program: |
  P(V(1, if Asked("is the door open?") then 2 else 3),
  V(2, do Say("it's open") then 4)
  ::V(3, do Say("it's shut") then 4)
  ::V(4, end)
  ::nil)
