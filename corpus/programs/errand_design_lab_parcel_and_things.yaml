about: >-
  Everyone in the design lab, then things: Jun no, Maya yes, Leo away on the parcel; the lab holds printer 2
  and first-aid kit 5 (both yes).
program: errand_design_lab_parcel_and_things.ig
tags: [errand, several_parts, navigate, ask, design_lab, away, lookfor, printer, kit, keep, which, hole, say, run]
traces:
  - input: ["no", "yes", "not here", "yes", "yes"]
    ends: terminated
    vertex: 10
    actions:
      - Navigate("design lab")
      - Ask("Jun", "Are you expecting a parcel?", ["yes", "no"])
      - Ask("Maya", "Are you expecting a parcel?", ["yes", "no"])
      - Ask("Leo", "Are you expecting a parcel?", ["yes", "no"])
      - LookFor("printer")
      - LookFor("first-aid kit")
      - Navigate("home")
      - Say("The parcel is for Maya")
      - 'Say("Design lab: printer yes, first-aid kit yes")'
run:
  world: building
  status: terminated
  vertex: 10
  said:
    - "Jun, are you expecting a parcel?"
    - "Maya, are you expecting a parcel?"
    - "The parcel is for Maya"
    - "Design lab: printer yes, first-aid kit yes"
  kept:
    "parcel/Jun": "no"
    "parcel/Maya": "yes"
    "parcel/Leo": "not here"
    "printer/design lab": "yes"
    "kit/design lab": "yes"
  asked:
    - "Jun: Are you expecting a parcel? → no"
    - "Maya: Are you expecting a parcel? → yes"
    - "Leo: Are you expecting a parcel? → not here"
  max_time: 1500
