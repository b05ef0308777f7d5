name: barista greeting asked what to say
tags: [act_instruction, act_answer, act_correct, act_finish]
world: office
turns:
  - "go to the kitchen, i mean the barista"
  - "say something"
  - "good morning"
  - "then wait 10 seconds"
  - "and go to the office"
  - "we're done here"
replies:
  - {turn: 1, match: 'go to the barista'}
  - {turn: 2, match: 'What should I say'}
  - {turn: 3, match: 'Step 2 is now: say "good morning"'}
  - {turn: 4, match: 'Added step 3'}
  - {turn: 5, match: 'Added step 4'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("barista") then 2),
  V(2, do Say("good morning") then 3)
  ::V(3, do Wait(10) then 4)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
