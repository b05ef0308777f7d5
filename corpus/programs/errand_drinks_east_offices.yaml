about: >-
  Tea or coffee along the east corridor, offices 5 to 8: Wei tea, Sofia coffee, Daniel coffee, Grace away
  (not here); counted by value and listed with {each drink}.
program: errand_drinks_east_offices.ig
tags: [errand, navigate, ask, choices, keep, several, away, count, each, hole, say, run]
traces:
  - input: ["tea", "coffee", "coffee", "not here"]
    ends: terminated
    vertex: 12
  - input: ["tea", "coffee"]
    ends: waiting
    vertex: 6
run:
  world: building
  status: terminated
  vertex: 12
  said:
    - "Wei, would you like tea or coffee?"
    - "Sofia, would you like tea or coffee?"
    - "Daniel, would you like tea or coffee?"
    - "1 tea and 2 coffee"
    - "Wei: tea, Sofia: coffee, Daniel: coffee and Grace: not here"
  kept:
    "drink/Wei": "tea"
    "drink/Sofia": "coffee"
    "drink/Daniel": "coffee"
    "drink/Grace": "not here"
  asked:
    - "Wei: Would you like tea or coffee? → tea"
    - "Sofia: Would you like tea or coffee? → coffee"
    - "Daniel: Would you like tea or coffee? → coffee"
    - "Grace: Would you like tea or coffee? → not here"
  max_time: 1500
