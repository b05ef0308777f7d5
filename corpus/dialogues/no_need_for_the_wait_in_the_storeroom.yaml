name: no need for the wait in the storeroom
tags: [act_delete, wait, wordy]
world: office
turns:
  - "So what I'd like you to do first is to head over to the storeroom for me."
  - "Once you're there, I want you to wait for ten seconds."
  - "Then I'd like you to take a photo."
  - "And finally go to the office."
  - "Thinking about it, there's really no need for the wait, so you can leave that out."
  - "That's the whole thing, thanks."
replies:
  - {turn: 5, match: 'Deleted step 2 \(wait 10 s\)'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, end)
  ::nil)
