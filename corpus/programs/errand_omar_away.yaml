about: >-
  Omar is away today: LookFor("person") in office 9 finds no one (no) and the Ask keeps "not here".
program: errand_omar_away.ig
tags: [errand, navigate, lookfor, person, ask, keep, away, hole, say, run]
traces:
  - input: ["no", "not here"]
    ends: terminated
    vertex: 6
    actions:
      - Navigate("Omar's office")
      - LookFor("person")
      - Ask("Omar", "Is the parcel for you?", ["yes", "no"])
      - Navigate("home")
      - 'Say("Anyone in office 9: no; Omar: not here")'
run:
  world: building
  status: terminated
  vertex: 6
  said: ["Anyone in office 9: no; Omar: not here"]
  kept: {"anyone/office 9": "no", "parcel/Omar": "not here"}
  asked: ["Omar: Is the parcel for you? → not here"]
  max_time: 1500
