about: >-
  Errand: Lena (office 10) is free for lunch (yes); the branch says something to her before coming home.
program: errand_lena_lunch.ig
tags: [errand, navigate, ask, keep, is, hole, say, run]
traces:
  - input: ["yes"]
    ends: terminated
    vertex: 7
    actions:
      - Navigate("Lena's office")
      - Ask("Lena", "Are you free for lunch?", ["yes", "no"])
      - Say("See you at lunch, Lena")
      - Navigate("home")
      - 'Say("Lena is free for lunch: yes")'
  - input: ["no"]
    ends: terminated
    vertex: 7
    actions:
      - Navigate("Lena's office")
      - Ask("Lena", "Are you free for lunch?", ["yes", "no"])
      - Navigate("home")
      - 'Say("Lena is free for lunch: no")'
run:
  world: building
  status: terminated
  vertex: 7
  said:
    - "Lena, are you free for lunch?"
    - "See you at lunch, Lena"
    - "Lena is free for lunch: yes"
  kept: {"lunch/Lena": "yes"}
  asked: ["Lena: Are you free for lunch? → yes"]
  max_time: 1500
