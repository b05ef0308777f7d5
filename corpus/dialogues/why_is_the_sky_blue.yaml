name: why is the sky blue
tags: [act_not_instruction, turn, move]
world: office
turns:
  - "turn left"
  - "why is the sky blue?"
  - "go forward 2 feet"
  - "that's it, all done"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: move forward 0\.61 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Move(0.6096, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
