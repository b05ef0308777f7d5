name: knock knock once more
tags: [act_repeat, say, navigate]
world: office
turns:
  - "say knock knock"
  - "once more"
  - "then go to the office"
  - "done, thanks"
replies:
  - {turn: 2, match: 'Added step 2: say "knock knock"'}
  - {turn: 3, match: 'Added step 3: go to the office'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Say("knock knock") then 2),
  V(2, do Say("knock knock") then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, end)
  ::nil)
