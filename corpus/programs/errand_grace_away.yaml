about: >-
  Grace (office 8, the far east end) is away today: the choice question keeps "not here", which is of
  the key's type beside tea and coffee, and the hole says it.
program: errand_grace_away.ig
tags: [errand, navigate, ask, choices, keep, away, hole, say, run]
traces:
  - input: ["not here"]
    ends: terminated
    vertex: 5
    actions:
      - Navigate("office 8")
      - Ask("Grace", "Would you like tea or coffee?", ["tea", "coffee"])
      - Navigate("home")
      - 'Say("Grace: not here")'
run:
  world: building
  status: terminated
  vertex: 5
  said: ["Grace: not here"]
  kept: {"drink/Grace": "not here"}
  asked: ["Grace: Would you like tea or coffee? → not here"]
  max_time: 1500
