about: >-
  Errand with three choices: Marco (office 4) picks crisps, found by a chain of two Is tests.
program: errand_marco_snack.ig
tags: [errand, navigate, ask, choices, keep, is, hole, say, run]
traces:
  - input: ["crisps"]
    ends: terminated
    vertex: 10
    actions:
      - Navigate("office 4")
      - Ask("Marco", "Which snack would you like?", ["fruit", "crisps", "chocolate"])
      - Navigate("home")
      - Say("Marco wants crisps")
      - Say("Marco chose crisps")
  - input: ["chocolate"]
    ends: terminated
    vertex: 10
    actions:
      - Navigate("office 4")
      - Ask("Marco", "Which snack would you like?", ["fruit", "crisps", "chocolate"])
      - Navigate("home")
      - Say("Marco wants chocolate")
      - Say("Marco chose chocolate")
  - input: ["fruit"]
    ends: terminated
    vertex: 10
run:
  world: building
  status: terminated
  vertex: 10
  said:
    - "Marco, which snack would you like?"
    - "Marco wants crisps"
    - "Marco chose crisps"
  kept: {"snack/Marco": "crisps"}
  asked: ["Marco: Which snack would you like? → crisps"]
  max_time: 1500
