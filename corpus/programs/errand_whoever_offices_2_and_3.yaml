about: >-
  Whoever is in offices 3 and 2: Aisha (office 3) says yes to lunch; office 2 is Tom's and he is away,
  so nobody is there (not here).
program: errand_whoever_offices_2_and_3.ig
tags: [errand, navigate, ask, whoever, keep, several, away, each, hole, say, run]
traces:
  - input: ["yes", "not here"]
    ends: terminated
    vertex: 7
    actions:
      - Navigate("office 3")
      - Ask("", "Are you coming to lunch?", ["yes", "no"])
      - Navigate("office 2")
      - Ask("", "Are you coming to lunch?", ["yes", "no"])
      - Navigate("home")
      - 'Say("office 3: yes and office 2: not here")'
run:
  world: building
  status: terminated
  vertex: 7
  said:
    - "Aisha, are you coming to lunch?"
    - "office 3: yes and office 2: not here"
  kept: {"lunch/office 3": "yes", "lunch/office 2": "not here"}
  asked:
    - "Aisha: Are you coming to lunch? → yes"
    - "whoever is here: Are you coming to lunch? → not here"
  max_time: 1500
