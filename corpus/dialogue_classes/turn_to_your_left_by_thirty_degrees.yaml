# "to your left by 30 degrees" is a new turn, not an edit of the move.
name: turn to your left by thirty degrees
tags: [reading, turn, degrees, new_step]
world: office
turns:
  - "go forward one metre"
  - "turn to your left by 30 degrees"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: turn 30° left'}
  - {turn: 2, match: '^(?![\s\S]*Changed)'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 0.5236, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
