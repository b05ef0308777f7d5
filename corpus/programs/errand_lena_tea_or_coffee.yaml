about: >-
  Errand with choices: Lena (office 10) says coffee to "Tea or coffee?", so the robot goes to the coffee
  machine in the kitchen on the way home.
program: errand_lena_tea_or_coffee.ig
tags: [errand, navigate, ask, choices, keep, is, hole, say, run]
traces:
  - input: ["coffee"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("office 10")
      - Ask("Lena", "Tea or coffee?", ["tea", "coffee"])
      - Navigate("coffee machine")
      - Say("coffee for Lena")
      - Navigate("home")
      - Say("Lena asked for coffee")
  - input: ["tea"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("office 10")
      - Ask("Lena", "Tea or coffee?", ["tea", "coffee"])
      - Navigate("home")
      - Say("Lena asked for tea")
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Lena, tea or coffee?"
    - "coffee for Lena"
    - "Lena asked for coffee"
  kept: {"drink/Lena": "coffee"}
  asked: ["Lena: Tea or coffee? → coffee"]
  max_time: 1500
