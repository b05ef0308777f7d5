name: would you mind deleting step two
tags: [act_delete, wait, polite]
world: office
turns:
  - "Hi robot, could you please drive forward 2 metres?"
  - "Then please wait 5 seconds."
  - "After that, turn right 45 degrees, please."
  - "And take a picture, thank you."
  - "Would you mind deleting step 2, please?"
  - "That's all, thank you very much."
replies:
  - {turn: 5, match: 'Deleted step 2 \(wait 5 s\)'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -0.7854, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
