about: >-
  A loop-free long errand, 14 visits: LookFor("person") in every office, nearest first (4, 3, 2, 1, 5, 6,
  7, 8, 13, 14, 12, 11, 10, 9). Nine are in; offices 2, 8 and 9 are of people away today and 13 and 14
  are nobody's.
program: errand_long_people_every_office.ig
tags: [errand, long, every, navigate, lookfor, person, away, keep, count, which, hole, say, run]
traces:
  - input: ["yes", "yes", "no", "yes", "yes", "yes", "yes", "no", "no", "no", "yes", "yes", "yes", "no"]
    ends: terminated
    vertex: 32
run:
  world: building
  status: terminated
  vertex: 32
  said:
    - "Nobody in office 2, office 8, office 13, office 14 and office 9"
    - "9 of the 14 offices have someone in"
  kept:
    "in/office 4": "yes"
    "in/office 3": "yes"
    "in/office 2": "no"
    "in/office 1": "yes"
    "in/office 5": "yes"
    "in/office 6": "yes"
    "in/office 7": "yes"
    "in/office 8": "no"
    "in/office 13": "no"
    "in/office 14": "no"
    "in/office 12": "yes"
    "in/office 11": "yes"
    "in/office 10": "yes"
    "in/office 9": "no"
  max_time: 1500
