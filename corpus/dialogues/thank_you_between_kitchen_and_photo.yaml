name: thank you between kitchen and photo
tags: [act_smalltalk, navigate, photo]
world: office
turns:
  - "go to the kitchen"
  - "thank you!"
  - "take a photo"
  - "I'm done teaching you now"
replies:
  - {turn: 2, match: 'You''re welcome'}
  - {turn: 3, match: 'Added step 2: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
