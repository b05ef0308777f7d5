# No sensor can tell whether the light is on: the robot asks during the run, and the answer is no.
name: if the light is on
tags: [if, asked, photo, say, run, run_asked]
world: office
turns:
  - "if the light is on take a picture"
  - "say it's too dark"
  - "done"
  - "go"
  - "no"
replies:
  - {turn: 1, match: 'What should I do if the answer to ''is the light on\?'' is no\?'}
program: |
  P(V(1, if Asked("is the light on?") then 2 else 3),
  V(2, do Photo() then 4)
  ::V(3, do Say("it's too dark") then 4)
  ::V(4, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 4
  said: ["it's too dark"]
  photos: 0
