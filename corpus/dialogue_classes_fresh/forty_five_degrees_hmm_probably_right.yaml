# "right" answers which way (it is no discourse word here), and the hedge does not stop it.
name: forty five degrees hmm probably right
tags: [session, hedge, hole_direction, turn, degrees]
world: office
turns:
  - "turn 45 degrees"
  - "hmm, probably right"
  - "done"
replies:
  - {turn: 1, match: 'Which way should I turn 45 degrees, left or right\?'}
  - {turn: 2, match: '^(?![\s\S]*Which way should I turn)'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
