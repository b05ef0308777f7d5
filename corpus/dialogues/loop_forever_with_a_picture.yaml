name: loop forever with a picture
tags: [goto, move, turn, photo, read_back]
world: office
turns:
  - "go forward one meter, turn left, take a picture, then go back to step one"
  - "what's the plan"
replies:
  - {turn: 1, match: 'Added steps 1\-4: move forward 1 m; turn 90° left; take a photo; go back to step 1\.'}
  - {turn: 2, match: '1\.'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, goto 1)
  ::nil)
