name: wait photo ten seconds say cheese
tags: [pending_question_yields, hole_wait, hole_say, wait, photo, say, complete]
world: office
turns:
  - "wait"
  - "take a picture"
  - "ten seconds"
  - "say"
  - "cheese"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: take a photo'}
  - {turn: 3, match: 'Step 1 is now: wait 10 s'}
  - {turn: 4, match: 'What should I say\?'}
  - {turn: 5, match: 'Step 3 is now: say "cheese"'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Wait(10) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Say("cheese") then 4)
  ::V(4, end)
  ::nil)
