about: >-
  Everyone in the design lab about the meeting: Jun yes, Maya yes, Leo away; "three o'clock" is a word
  of the meeting topic too.
program: errand_design_lab_meeting.ig
tags: [errand, navigate, ask, keep, several, design_lab, away, which, count, is, hole, say, run]
traces:
  - input: ["yes", "yes", "not here"]
    ends: terminated
    vertex: 9
    actions:
      - Navigate("the design lab")
      - Ask("Jun", "Can you make the meeting at three o'clock?", ["yes", "no"])
      - Ask("Maya", "Can you make the meeting at three o'clock?", ["yes", "no"])
      - Ask("Leo", "Can you make the meeting at three o'clock?", ["yes", "no"])
      - Navigate("home")
      - Say("Jun and Maya can come, 2 of 3")
      - Say("Leo is away today")
run:
  world: building
  status: terminated
  vertex: 9
  said:
    - "Jun, can you make the meeting at three o'clock?"
    - "Maya, can you make the meeting at three o'clock?"
    - "Jun and Maya can come, 2 of 3"
    - "Leo is away today"
  kept: {"meeting/Jun": "yes", "meeting/Maya": "yes", "meeting/Leo": "not here"}
  asked:
    - "Jun: Can you make the meeting at three o'clock? → yes"
    - "Maya: Can you make the meeting at three o'clock? → yes"
    - "Leo: Can you make the meeting at three o'clock? → not here"
  max_time: 1500
