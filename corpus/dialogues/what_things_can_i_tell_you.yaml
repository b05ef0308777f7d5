name: what things can i tell you
tags: [act_help, face, move]
world: office
turns:
  - "face north"
  - "what things can I tell you to do?"
  - "ok, go forward 3 metres"
  - "that's it then"
replies:
  - {turn: 2, match: 'I can move, turn'}
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: move forward 3 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Move(3, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
