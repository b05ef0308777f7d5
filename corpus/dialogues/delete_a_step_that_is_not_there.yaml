name: delete a step that is not there
tags: [delete_step, turn]
world: office
turns:
  - "turn left"
  - "delete step 5"
  - "done"
replies:
  - {turn: 2, match: '^There is no step 5\. 1\. Turn 90° left, then step 2\n2\. end$'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
