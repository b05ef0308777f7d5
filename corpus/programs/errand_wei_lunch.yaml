about: >-
  Errand: Wei (office 5, east of the lobby) says no to lunch; the Is tests for "no" on its then edge.
program: errand_wei_lunch.ig
tags: [errand, navigate, ask, keep, is, hole, say, run]
traces:
  - input: ["no"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("Wei's office")
      - Ask("Wei", "Will you join us for lunch?", ["yes", "no"])
      - Navigate("home")
      - Say("Wei is not coming to lunch")
      - 'Say("Wei: no")'
  - input: ["yes"]
    ends: terminated
    vertex: 8
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Wei, will you join us for lunch?"
    - "Wei is not coming to lunch"
    - "Wei: no"
  kept: {"lunch/Wei": "no"}
  asked: ["Wei: Will you join us for lunch? → no"]
  max_time: 1500
