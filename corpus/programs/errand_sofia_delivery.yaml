about: >-
  Errand: "delivery" is one of the words of Sofia's parcel topic (office 6); she says no.
program: errand_sofia_delivery.ig
tags: [errand, navigate, ask, keep, is, hole, say, run]
traces:
  - input: ["no"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("office 6")
      - Ask("Sofia", "Are you expecting a delivery today?", ["yes", "no"])
      - Navigate("home")
      - Say("Sofia is not expecting a delivery")
      - Say("Sofia said no")
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Sofia, are you expecting a delivery today?"
    - "Sofia is not expecting a delivery"
    - "Sofia said no"
  kept: {"delivery/Sofia": "no"}
  asked: ["Sofia: Are you expecting a delivery today? → no"]
  max_time: 1500
