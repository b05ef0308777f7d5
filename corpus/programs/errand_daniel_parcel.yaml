about: >-
  Errand: Daniel (office 7, the far east corridor) says yes to the parcel; "reception" is no topic of his,
  "parcel" is.
program: errand_daniel_parcel.ig
tags: [errand, navigate, ask, keep, is, hole, say, run]
traces:
  - input: ["yes"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("Daniel's office")
      - Ask("Daniel", "Is the parcel at reception yours?", ["yes", "no"])
      - Navigate("home")
      - Say("The parcel is Daniel's")
      - Say("Daniel said yes")
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Daniel, is the parcel at reception yours?"
    - "The parcel is Daniel's"
    - "Daniel said yes"
  kept: {"parcel/Daniel": "yes"}
  asked: ["Daniel: Is the parcel at reception yours? → yes"]
  max_time: 1500
