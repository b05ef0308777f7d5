name: sorry could you undo the last change please
tags: [act_undo, polite, photo]
world: office
turns:
  - "Please go to the lab."
  - "Then go to the office and take a picture."
  - "Sorry, could you undo the last change, please?"
  - "Please go to the kitchen and take a picture."
  - "Thank you, that's the whole task."
replies:
  - {turn: 2, match: 'Added steps 2-3: go to the office; take a photo'}
  - {turn: 3, match: 'Undone: took out steps 2-3'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
