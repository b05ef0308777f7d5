about: >-
  Errand with choices: Priya (office 1) is asked "tea or coffee?"; her "tea or coffee" topic comes
  before "coffee" in the world file, so she says tea, not yes.
program: errand_priya_tea_or_coffee.ig
tags: [errand, navigate, ask, choices, keep, is, hole, say, run]
traces:
  - input: ["tea"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("office 1")
      - Ask("Priya", "Would you like tea or coffee?", ["tea", "coffee"])
      - Say("a tea for Priya")
      - Navigate("home")
      - Say("Priya would like tea")
  - input: ["coffee"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("office 1")
      - Ask("Priya", "Would you like tea or coffee?", ["tea", "coffee"])
      - Say("a coffee for Priya")
      - Navigate("home")
      - Say("Priya would like coffee")
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Priya, would you like tea or coffee?"
    - "a tea for Priya"
    - "Priya would like tea"
  kept: {"drink/Priya": "tea"}
  asked: ["Priya: Would you like tea or coffee? → tea"]
  max_time: 1500
