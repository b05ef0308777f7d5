name: squeeze in a photo between step two and step three
tags: [act_insert, photo, navigate]
world: office
turns:
  - "go to the lab"
  - "go to the storeroom"
  - "go to the kitchen"
  - "squeeze in a photo between step 2 and step 3"
  - "we're done"
replies:
  - {turn: 4, match: 'Inserted (after step 2|before step 3): take a photo'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("storeroom") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("kitchen") then 5)
  ::V(5, end)
  ::nil)
