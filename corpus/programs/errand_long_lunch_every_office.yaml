about: >-
  A loop-free long errand, 14 visits: every office in the nearest-first order of sim.errands.every
  (4, 3, 2, 1, 5, 6, 7, 8, 13, 14, 12, 11, 10, 9), asking whoever is in. From building.yaml: Marco, Aisha,
  Sofia, Hannah and Lena say yes; Priya, Wei, Daniel and Ben say no; offices 2, 8 and 9 (Tom, Grace and
  Omar away) and 13 and 14 (nobody works there) have nobody in.
program: errand_long_lunch_every_office.ig
tags: [errand, long, every, navigate, ask, whoever, away, keep, count, which, hole, say, run]
traces:
  - input: ["yes", "yes", "not here", "no", "no", "yes", "no", "not here", "not here", "not here", "yes", "no", "yes", "not here"]
    ends: terminated
    vertex: 32
  - input: ["yes", "yes", "not here", "no"]
    ends: waiting
    vertex: 10
run:
  world: building
  status: terminated
  vertex: 32
  said:
    - "Marco, are you coming to lunch?"
    - "Aisha, are you coming to lunch?"
    - "Priya, are you coming to lunch?"
    - "Wei, are you coming to lunch?"
    - "Sofia, are you coming to lunch?"
    - "Daniel, are you coming to lunch?"
    - "Hannah, are you coming to lunch?"
    - "Ben, are you coming to lunch?"
    - "Lena, are you coming to lunch?"
    - "5 yes, 4 no and 5 with nobody in"
    - "Coming to lunch: office 4, office 3, office 6, office 12 and office 10"
  kept:
    "lunch/office 4": "yes"
    "lunch/office 3": "yes"
    "lunch/office 2": "not here"
    "lunch/office 1": "no"
    "lunch/office 5": "no"
    "lunch/office 6": "yes"
    "lunch/office 7": "no"
    "lunch/office 8": "not here"
    "lunch/office 13": "not here"
    "lunch/office 14": "not here"
    "lunch/office 12": "yes"
    "lunch/office 11": "no"
    "lunch/office 10": "yes"
    "lunch/office 9": "not here"
  asked:
    - "Marco: Are you coming to lunch? → yes"
    - "Aisha: Are you coming to lunch? → yes"
    - "whoever is here: Are you coming to lunch? → not here"
    - "Priya: Are you coming to lunch? → no"
    - "Wei: Are you coming to lunch? → no"
    - "Sofia: Are you coming to lunch? → yes"
    - "Daniel: Are you coming to lunch? → no"
    - "whoever is here: Are you coming to lunch? → not here"
    - "whoever is here: Are you coming to lunch? → not here"
    - "whoever is here: Are you coming to lunch? → not here"
    - "Hannah: Are you coming to lunch? → yes"
    - "Ben: Are you coming to lunch? → no"
    - "Lena: Are you coming to lunch? → yes"
    - "whoever is here: Are you coming to lunch? → not here"
  max_time: 1500
