about: >-
  Ben has no fire-drill answer either: the teacher answers yes (a boolean answer is kept as "yes").
program: errand_ben_fire_drill_teacher.ig
tags: [errand, navigate, ask, keep, teacher, hole, say, run]
traces:
  - input: [true]
    ends: terminated
    vertex: 5
    actions:
      - Navigate("office 11")
      - Ask("Ben", "Did you hear the fire drill?", ["yes", "no"])
      - Navigate("home")
      - 'Say("Ben heard the fire drill: yes")'
run:
  world: building
  status: terminated
  vertex: 5
  said:
    - "Ben, did you hear the fire drill?"
    - "Ben heard the fire drill: yes"
  answers: [true]
  kept: {"drill/Ben": "yes"}
  asked: ["Ben: Did you hear the fire drill? → no answer I know of: asked you"]
  max_time: 1500
