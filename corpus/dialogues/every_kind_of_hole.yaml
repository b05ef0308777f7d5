# tests/test_chat.py: every kind of hole, asked and filled in one session.
name: every kind of hole
tags: [hole_direction, hole_verb, hole_wait, hole_say, hole_face, hole_step, goto]
world: office
turns:
  - "turn"
  - "left"
  - "dance"
  - "take a picture"
  - "wait"
  - "five seconds"
  - "say"
  - "hello there"
  - "face"
  - "north"
  - "go back to step 9"
  - "1"
  - "that's all"
replies:
  - {turn: 1, match: 'Which way should I turn, left or right\?'}
  - {turn: 3, match: 'I can''t dance\. I can move, turn'}
  - {turn: 5, match: 'How long should I wait\?'}
  - {turn: 7, match: 'What should I say\?'}
  - {turn: 9, match: 'Which way should I face: north, south, east or west\?'}
  - {turn: 11, match: 'There is no step 9'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Wait(5) then 4)
  ::V(4, do Say("hello there") then 5)
  ::V(5, do Face(1.5708) then 6)
  ::V(6, goto 1)
  ::nil)
