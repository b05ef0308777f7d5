about: >-
  Several parts: Marco and Aisha both say yes to lunch, then the kitchen: first-aid kit 1 is there (yes),
  and nobody works in the kitchen, so Ask("", ...) there keeps not here.
program: errand_lunch_then_kitchen.ig
tags: [errand, several_parts, navigate, ask, whoever, lookfor, kit, keep, count, which, hole, say, run]
traces:
  - input: ["yes", "yes", "yes", "not here"]
    ends: terminated
    vertex: 11
    actions:
      - Navigate("Marco's office")
      - Ask("Marco", "Are you coming to lunch?", ["yes", "no"])
      - Navigate("Aisha's office")
      - Ask("Aisha", "Are you coming to lunch?", ["yes", "no"])
      - Navigate("kitchen")
      - LookFor("first-aid kit")
      - Ask("", "Is anyone having lunch in here?", ["yes", "no"])
      - Navigate("home")
      - 'Say("2 for lunch: Marco and Aisha")'
      - 'Say("Kitchen first-aid kit: yes; anyone in the kitchen: not here")'
run:
  world: building
  status: terminated
  vertex: 11
  said:
    - "Marco, are you coming to lunch?"
    - "Aisha, are you coming to lunch?"
    - "2 for lunch: Marco and Aisha"
    - "Kitchen first-aid kit: yes; anyone in the kitchen: not here"
  kept: {"lunch/Marco": "yes", "lunch/Aisha": "yes", "kit/kitchen": "yes", "kitchen/anyone": "not here"}
  asked:
    - "Marco: Are you coming to lunch? → yes"
    - "Aisha: Are you coming to lunch? → yes"
    - "whoever is here: Is anyone having lunch in here? → not here"
  max_time: 1500
