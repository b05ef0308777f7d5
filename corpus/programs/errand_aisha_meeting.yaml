about: >-
  Errand: Navigate("office 3") is Aisha's office; she says no to the 3 o'clock meeting (building.yaml),
  so the Is branch takes the else edge and the report says "no".
program: errand_aisha_meeting.ig
tags: [errand, navigate, ask, keep, is, hole, say, run]
traces:
  - input: ["no"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("office 3")
      - Ask("Aisha", "Are you coming to the 3 o'clock meeting?", ["yes", "no"])
      - Navigate("home")
      - Say("Aisha is not coming")
      - Say("Aisha answered no")
  - input: ["yes"]
    ends: terminated
    vertex: 8
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Aisha, are you coming to the 3 o'clock meeting?"
    - "Aisha is not coming"
    - "Aisha answered no"
  kept: {"meeting/Aisha": "no"}
  asked: ["Aisha: Are you coming to the 3 o'clock meeting? → no"]
  max_time: 1500
