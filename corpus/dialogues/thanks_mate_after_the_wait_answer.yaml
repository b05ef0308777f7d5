name: thanks mate after the wait answer
tags: [act_smalltalk, act_answer, wait, photo]
world: office
turns:
  - "wait"
  - "3 seconds"
  - "thanks mate"
  - "take a picture"
  - "that should be everything"
replies:
  - {turn: 1, match: 'How long should I wait\?'}
  - {turn: 2, match: 'Step 1 is now: wait 3 s'}
  - {turn: 3, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 4, match: 'Added step 2: take a photo'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Wait(3) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
