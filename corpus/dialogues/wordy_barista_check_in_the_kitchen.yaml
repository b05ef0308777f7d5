name: wordy barista check in the kitchen
tags: [act_instruction, navigate, if, say, photo]
world: office
turns:
  - "right, so what I'd like you to do first is go over to the kitchen"
  - "and then if you see the barista, say good morning, otherwise just take a photo"
  - "after that go to the office"
  - "that is the whole thing, thanks"
replies:
  - {turn: 1, match: 'Added step 1: go to the kitchen'}
  - {turn: 3, match: 'Added step 5: go to the office'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("good morning") then 5)
  ::V(4, do Photo() then 5)
  ::V(5, do Navigate("office") then 6)
  ::V(6, end)
  ::nil)
