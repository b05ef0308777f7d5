about: >-
  Errand: Marco (office 4) answers yes to "coffee" (his coffee topic; the question does not say "tea or
  coffee"), so the robot calls at the kitchen before coming home.
program: errand_marco_coffee.ig
tags: [errand, navigate, ask, keep, is, hole, say, run]
traces:
  - input: ["yes"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("Marco's office")
      - Ask("Marco", "Would you like a coffee?", ["yes", "no"])
      - Navigate("kitchen")
      - Say("one coffee for Marco")
      - Navigate("home")
      - Say("Marco said yes to a coffee")
  - input: ["no"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("Marco's office")
      - Ask("Marco", "Would you like a coffee?", ["yes", "no"])
      - Navigate("home")
      - Say("Marco said no to a coffee")
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Marco, would you like a coffee?"
    - "one coffee for Marco"
    - "Marco said yes to a coffee"
  kept: {"coffee/Marco": "yes"}
  asked: ["Marco: Would you like a coffee? → yes"]
  max_time: 1500
