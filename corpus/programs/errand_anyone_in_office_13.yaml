about: >-
  "Is anyone in office 13?": nobody works there, so LookFor("person") sees no one (no).
program: errand_anyone_in_office_13.ig
tags: [errand, navigate, lookfor, person, keep, is, hole, say, run]
traces:
  - input: ["no"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("office 13")
      - LookFor("person")
      - Navigate("home")
      - Say("Nobody is in office 13")
      - Say("Is anyone in office 13? no")
  - input: ["yes"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("office 13")
      - LookFor("person")
      - Navigate("home")
      - Say("Someone is in office 13")
      - Say("Is anyone in office 13? yes")
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Nobody is in office 13"
    - "Is anyone in office 13? no"
  kept: {"person/office 13": "no"}
  asked: []
  max_time: 1500
