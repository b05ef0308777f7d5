about: >-
  Lunch along the west corridor, offices 4 to 1: Marco yes, Aisha yes, Tom away, Priya no; then an Is on
  one member of the group ("not here").
program: errand_lunch_west_offices.ig
tags: [errand, navigate, ask, keep, several, away, count, which, is, hole, say, run]
traces:
  - input: ["yes", "yes", "not here", "no"]
    ends: terminated
    vertex: 14
    actions:
      - Navigate("office 4")
      - Ask("Marco", "Are you coming to lunch?", ["yes", "no"])
      - Navigate("office 3")
      - Ask("Aisha", "Are you coming to lunch?", ["yes", "no"])
      - Navigate("office 2")
      - Ask("Tom", "Are you coming to lunch?", ["yes", "no"])
      - Navigate("office 1")
      - Ask("Priya", "Are you coming to lunch?", ["yes", "no"])
      - Navigate("home")
      - Say("Marco and Aisha are coming to lunch")
      - Say("2 of 4")
      - Say("Tom is not in today")
run:
  world: building
  status: terminated
  vertex: 14
  said:
    - "Marco, are you coming to lunch?"
    - "Aisha, are you coming to lunch?"
    - "Priya, are you coming to lunch?"
    - "Marco and Aisha are coming to lunch"
    - "2 of 4"
    - "Tom is not in today"
  kept:
    "lunch/Marco": "yes"
    "lunch/Aisha": "yes"
    "lunch/Tom": "not here"
    "lunch/Priya": "no"
  asked:
    - "Marco: Are you coming to lunch? → yes"
    - "Aisha: Are you coming to lunch? → yes"
    - "Tom: Are you coming to lunch? → not here"
    - "Priya: Are you coming to lunch? → no"
  max_time: 1500
