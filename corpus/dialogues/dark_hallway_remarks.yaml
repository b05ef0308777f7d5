name: dark hallway remarks
tags: [act_not_instruction, loop, photo]
world: office
turns:
  - "drive forward until you reach the hallway"
  - "the hallway is kind of dark"
  - "the lights are off at night"
  - "take a photo"
  - "we're good, that's all"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 4, match: 'Added step 2: take a photo'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "hallway") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
