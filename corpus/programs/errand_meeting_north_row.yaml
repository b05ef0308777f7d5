about: >-
  Four people in turn on the 3 o'clock meeting: Hannah no, Ben no, Lena yes, Omar away (not here, and
  nothing said to him); {which G = v} for each value and a count.
program: errand_meeting_north_row.ig
tags: [errand, navigate, ask, keep, several, away, count, which, hole, say, run]
traces:
  - input: ["no", "no", "yes", "not here"]
    ends: terminated
    vertex: 14
    actions:
      - Navigate("office 12")
      - Ask("Hannah", "Can you make the 3 o'clock meeting?", ["yes", "no"])
      - Navigate("office 11")
      - Ask("Ben", "Can you make the 3 o'clock meeting?", ["yes", "no"])
      - Navigate("office 10")
      - Ask("Lena", "Can you make the 3 o'clock meeting?", ["yes", "no"])
      - Navigate("office 9")
      - Ask("Omar", "Can you make the 3 o'clock meeting?", ["yes", "no"])
      - Navigate("home")
      - Say("Lena can come")
      - Say("Hannah and Ben cannot")
      - Say("Omar is away today")
      - Say("1 of 4 can make it")
run:
  world: building
  status: terminated
  vertex: 14
  said:
    - "Hannah, can you make the 3 o'clock meeting?"
    - "Ben, can you make the 3 o'clock meeting?"
    - "Lena, can you make the 3 o'clock meeting?"
    - "Lena can come"
    - "Hannah and Ben cannot"
    - "Omar is away today"
    - "1 of 4 can make it"
  kept:
    "meeting/Hannah": "no"
    "meeting/Ben": "no"
    "meeting/Lena": "yes"
    "meeting/Omar": "not here"
  asked:
    - "Hannah: Can you make the 3 o'clock meeting? → no"
    - "Ben: Can you make the 3 o'clock meeting? → no"
    - "Lena: Can you make the 3 o'clock meeting? → yes"
    - "Omar: Can you make the 3 o'clock meeting? → not here"
  max_time: 1500
