about: >-
  Errand: office 12 (Hannah's, off the north corridor); she heard the fire drill (yes in building.yaml).
program: errand_hannah_fire_drill.ig
tags: [errand, navigate, ask, keep, is, hole, say, run]
traces:
  - input: ["yes"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("office 12")
      - Ask("Hannah", "Did you hear the fire drill this morning?", ["yes", "no"])
      - Navigate("home")
      - Say("Hannah heard the fire drill")
      - Say("Hannah said yes")
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Hannah, did you hear the fire drill this morning?"
    - "Hannah heard the fire drill"
    - "Hannah said yes"
  kept: {"drill/Hannah": "yes"}
  asked: ["Hannah: Did you hear the fire drill this morning? → yes"]
  max_time: 1500
