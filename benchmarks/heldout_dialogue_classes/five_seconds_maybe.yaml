name: five seconds maybe
tags: [session, hedge, hole_wait, wait, fillers]
world: office
turns:
  - "take a photo"
  - "then wait"
  - "uh, five seconds maybe?"
  - "done"
replies:
  - {turn: 2, match: 'How long should I wait\?'}
  - {turn: 3, match: '^(?![\s\S]*How long should I wait)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Wait(5) then 3)
  ::V(3, end)
  ::nil)
