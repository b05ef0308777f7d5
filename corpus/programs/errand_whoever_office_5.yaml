about: >-
  Ask("", ...) in office 5: Wei is the one person there, so he is asked by name and says fruit.
program: errand_whoever_office_5.ig
tags: [errand, navigate, ask, whoever, choices, keep, hole, say, run]
traces:
  - input: ["fruit"]
    ends: terminated
    vertex: 5
    actions:
      - Navigate("office 5")
      - Ask("", "Which snack would you like?", ["fruit", "crisps", "chocolate"])
      - Navigate("home")
      - Say("Office 5 would like fruit")
run:
  world: building
  status: terminated
  vertex: 5
  said:
    - "Wei, which snack would you like?"
    - "Office 5 would like fruit"
  kept: {"snack/office 5": "fruit"}
  asked: ["Wei: Which snack would you like? → fruit"]
  max_time: 1500
