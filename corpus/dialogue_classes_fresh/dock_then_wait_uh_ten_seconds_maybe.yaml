# A hedged answer is still the answer: the wait gets its ten seconds and is not asked again.
name: dock then wait uh ten seconds maybe
tags: [session, hedge, hole_wait, wait, navigate, fillers]
world: office
turns:
  - "go to the charging dock"
  - "then wait"
  - "uh, ten seconds maybe?"
  - "I guess that's it"
replies:
  - {turn: 2, match: 'How long should I wait\?'}
  - {turn: 3, match: 'Step 2 is now: wait 10 s'}
  - {turn: 3, match: '^(?![\s\S]*How long should I wait)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do Wait(10) then 3)
  ::V(3, end)
  ::nil)
