# tests/test_chat.py: words during a run feed Told; an Asked condition is answered by the turn after go.
name: told and asked in one run
tags: [run, run_asked, told, do_until, asked, if, say]
world: office
turns:
  - "turn left until I say stop"
  - "if the door is open say it is open"
  - "say closed"
  - "that's all"
  - "@2 stop"
  - "go"
  - "yes"
program: |
  P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Told("stop") then 2),
  V(2, if Asked("is the door open?") then 3 else 4)
  ::V(3, do Say("it is open") then 5)
  ::V(4, do Say("closed") then 5)
  ::V(5, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 5
  said: ["it is open"]
  photos: 0
