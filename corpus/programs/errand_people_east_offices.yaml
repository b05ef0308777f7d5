about: >-
  LookFor("person") in the six east offices: Wei, Sofia and Daniel are in (5, 6, 7); Grace is away
  (8) and nobody works in 13 or 14. The locked server room and store cupboard 3 are not visited.
program: errand_people_east_offices.ig
tags: [errand, navigate, lookfor, person, every, away, locked, keep, which, count, hole, say, run]
traces:
  - input: ["yes", "yes", "yes", "no", "no", "no"]
    ends: terminated
    vertex: 16
    actions:
      - Navigate("office 5")
      - LookFor("person")
      - Navigate("office 6")
      - LookFor("person")
      - Navigate("office 7")
      - LookFor("person")
      - Navigate("office 8")
      - LookFor("person")
      - Navigate("office 13")
      - LookFor("person")
      - Navigate("office 14")
      - LookFor("person")
      - Navigate("home")
      - 'Say("Empty: office 8, office 13 and office 14")'
      - Say("3 of 6 offices have someone in")
run:
  world: building
  status: terminated
  vertex: 16
  said:
    - "Empty: office 8, office 13 and office 14"
    - "3 of 6 offices have someone in"
  kept:
    "in/office 5": "yes"
    "in/office 6": "yes"
    "in/office 7": "yes"
    "in/office 8": "no"
    "in/office 13": "no"
    "in/office 14": "no"
  max_time: 1500
