name: right after you get to the lab say we have arrived
tags: [act_insert, say, wordy]
world: office
turns:
  - "First go to the lab."
  - "Then take a picture."
  - "Then go to the office."
  - "Oh, I forgot something: right after you get to the lab, I'd like you to say we have arrived."
  - "That's the whole task now."
replies:
  - {turn: 4, match: 'Inserted after step 1: say "we have arrived"'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("we have arrived") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
