name: start over
tags: [start_over, turn, wait]
world: office
turns:
  - "turn left"
  - "start over"
  - "wait five seconds"
  - "done"
replies:
  - {turn: 2, match: 'Started over; the task is empty\.'}
program: |
  P(V(1, do Wait(5) then 2),
  V(2, end)
  ::nil)
