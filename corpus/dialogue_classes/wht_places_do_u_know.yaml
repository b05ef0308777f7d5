name: wht places do u know
tags: [session, places, typo, terse]
world: office
turns:
  - "wht places do u know"
  - "go to the office"
  - "done"
replies:
  - {turn: 1, match: '(?is)^(?=.*kitchen)(?=.*lab)(?=.*office)(?=.*hallway)(?=.*storeroom)'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, end)
  ::nil)
