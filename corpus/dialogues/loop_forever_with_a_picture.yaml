name: loop forever with a picture
tags: [goto, move, turn, photo, read_back]
world: office
turns:
  - "go forward one meter, turn left, take a picture, then go back to step one"
  - "what's the plan"
replies:
  - {turn: 1, match: 'Note: this loop never ends'}
  - {turn: 2, match: '^1\. Move 1 m, then step 2\n2\. Turn 90° left, then step 3\n3\. Photo, then step 4\n4\. go back to step 1$'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, goto 1)
  ::nil)
