name: delete the otherwise say by number
tags: [numbering_and_replies, act_delete, if]
world: office
turns:
  - "go to the office"
  - "if you see the water bottle take a photo otherwise say no water"
  - "go to the kitchen"
  - "delete step 4"
  - "that's it"
replies:
  - {turn: 3, match: 'Added step 5: go to the kitchen'}
  - {turn: 4, match: 'Deleted step 4 \(say "no water"\)'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, if Visible("water bottle") then 3 else 4)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("kitchen") then 5)
  ::V(5, end)
  ::nil)
