name: yes with nothing asked
tags: [act_yes_no]
world: office
turns:
  - "yes"
  - "turn right"
  - "yup"
  - "nope"
  - "that's the lot"
replies:
  - {turn: 1, match: '^Yes to what\? What should I do first\?$'}
  - {turn: 3, match: '^OK\. What should I do next\?$'}
  - {turn: 4, match: '^OK, nothing changed\. What should I do next\?$'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
