about: >-
  Errand: go to Priya's office, ask whether she can make the 3 o'clock meeting (she says yes, by the
  world file), keep it, come home and branch on it with Is, then say what she said with {meeting/Priya}.
program: errand_priya_meeting.ig
tags: [errand, navigate, ask, keep, is, hole, say, run]
traces:
  - input: ["yes"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("Priya's office")
      - Ask("Priya", "Can you make the 3 o'clock meeting?", ["yes", "no"])
      - Navigate("home")
      - Say("Priya can make the meeting")
      - Say("Priya said yes")
  - input: ["no"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("Priya's office")
      - Ask("Priya", "Can you make the 3 o'clock meeting?", ["yes", "no"])
      - Navigate("home")
      - Say("Priya cannot make the meeting")
      - Say("Priya said no")
  - input: []
    ends: waiting
    vertex: 2
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Priya, can you make the 3 o'clock meeting?"
    - "Priya can make the meeting"
    - "Priya said yes"
  kept: {"meeting/Priya": "yes"}
  asked: ["Priya: Can you make the 3 o'clock meeting? → yes"]
  max_time: 1500
