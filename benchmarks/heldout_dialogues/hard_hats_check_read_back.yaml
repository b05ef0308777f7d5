name: hard hats check read back
tags: [act_instruction, act_readback, act_finish]
world: office
turns:
  - "go to the lab"
  - "if you see the hard hats take a photo, otherwise say hard hats missing"
  - "go to the office"
  - "what do you have so far"
  - "perfect, we're done"
replies:
  - {turn: 4, match: '(?is)2\. if I see the hard hats.*3\. take a photo.*4\. say "hard hats missing".*5\. go to the office'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, if Visible("hard hats") then 3 else 4)
  ::V(3, do Photo() then 5)
  ::V(4, do Say("hard hats missing") then 5)
  ::V(5, do Navigate("office") then 6)
  ::V(6, end)
  ::nil)
