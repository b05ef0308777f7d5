name: cannot save yet
tags: [named_task, hole_distance, move]
world: office
turns:
  - "move forward"
  - "call this task scoot"
  - "one meter"
  - "call this task scoot"
  - "done"
replies:
  - {turn: 2, match: 'I can''t save it yet: How far should I move forward, or until what\?'}
  - {turn: 4, match: 'Saved as ''scoot'''}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
tasks: ['scoot']
