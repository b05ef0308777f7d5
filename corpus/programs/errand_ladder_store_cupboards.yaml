about: >-
  "Which store cupboard has the ladder?": every store cupboard the robot can get into (1, then 2; 3 is
  locked), looked round for a thing of the kind ladder; the step ladder is in store cupboard 1.
program: errand_ladder_store_cupboards.ig
tags: [errand, navigate, lookfor, every, locked, keep, which, hole, say, run]
traces:
  - input: ["yes", "no"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("store cupboard 1")
      - LookFor("ladder")
      - Navigate("store cupboard 2")
      - LookFor("ladder")
      - Navigate("home")
      - Say("The step ladder is in store cupboard 1")
      - 'Say("I left out store cupboard 3: it is locked, and I can''t open doors")'
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "The step ladder is in store cupboard 1"
    - "I left out store cupboard 3: it is locked, and I can't open doors"
  kept: {"ladder/store cupboard 1": "yes", "ladder/store cupboard 2": "no"}
  max_time: 1500
