about: >-
  The fire drill, four people across the building (offices 4, 10, 6, 7): Marco no, Lena no, Sofia no,
  Daniel yes.
program: errand_fire_drill_round.ig
tags: [errand, navigate, ask, keep, several, count, which, hole, say, run]
traces:
  - input: ["no", "no", "no", "yes"]
    ends: terminated
    vertex: 11
run:
  world: building
  status: terminated
  vertex: 11
  said:
    - "Marco, did you hear the fire drill?"
    - "Lena, did you hear the fire drill?"
    - "Sofia, did you hear the fire drill?"
    - "Daniel, did you hear the fire drill?"
    - "Only Daniel heard it; 3 did not"
  kept:
    "drill/Marco": "no"
    "drill/Lena": "no"
    "drill/Sofia": "no"
    "drill/Daniel": "yes"
  asked:
    - "Marco: Did you hear the fire drill? → no"
    - "Lena: Did you hear the fire drill? → no"
    - "Sofia: Did you hear the fire drill? → no"
    - "Daniel: Did you hear the fire drill? → yes"
  max_time: 1500
