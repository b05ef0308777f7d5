about: >-
  Ask("", ...) in office 13, where nobody works: nobody is there, nothing is said, "not here" is kept,
  and the report names the asker "whoever is here".
program: errand_whoever_office_13.ig
tags: [errand, navigate, ask, whoever, keep, away, is, say, run]
traces:
  - input: ["not here"]
    ends: terminated
    vertex: 7
    actions:
      - Navigate("office 13")
      - Ask("", "Is the parcel for you?", ["yes", "no"])
      - Navigate("home")
      - Say("Nobody was in office 13")
  - input: ["yes"]
    ends: terminated
    vertex: 7
    actions:
      - Navigate("office 13")
      - Ask("", "Is the parcel for you?", ["yes", "no"])
      - Navigate("home")
      - Say("Office 13 said yes")
run:
  world: building
  status: terminated
  vertex: 7
  said: ["Nobody was in office 13"]
  kept: {"parcel/office 13": "not here"}
  asked: ["whoever is here: Is the parcel for you? → not here"]
  max_time: 1500
