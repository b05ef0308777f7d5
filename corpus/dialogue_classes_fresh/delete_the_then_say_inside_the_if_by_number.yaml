# Step 3 is the say in the if's then-branch (the read-back numbers the branches before the step after
# them); with it gone, the if does nothing when it sees the barista and the later steps keep their order.
name: delete the then say inside the if by number
tags: [numbering_and_replies, act_delete, if, visible, say]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista say hello, otherwise take a photo"
  - "then say bye"
  - "delete step 3"
  - "that's it"
replies:
  - {turn: 3, match: 'Added step 5: say "bye"'}
  - {turn: 4, match: 'Deleted step 3 \(say "hello"\)'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 4 else 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Say("bye") then 5)
  ::V(5, end)
  ::nil)
