name: asked at the door yes
tags: [act_yes_no, act_run, asked, run_asked]
world: office
turns:
  - "if the door is open say it's open, otherwise say it's shut"
  - "that's everything"
  - "alright, let's see it in action"
  - "yeah"
replies:
  - {turn: 2, match: 'at step 1 I can''t tell by myself, so I will ask you "is the door open\?" then'}
run:
  status: terminated
  said: ["it's open"]
program: |
  P(V(1, if Asked("is the door open?") then 2 else 3),
  V(2, do Say("it's open") then 4)
  ::V(3, do Say("it's shut") then 4)
  ::V(4, end)
  ::nil)
