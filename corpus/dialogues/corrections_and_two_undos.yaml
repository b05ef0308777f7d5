# tests/test_chat.py: two undos take back the photo and the ten feet; deleting step 1 removes the turn.
name: corrections and two undos
tags: [correction, make_it, undo, delete_step, turn, move, photo]
world: office
turns:
  - "turn right"
  - "no, I meant left"
  - "move forward three feet"
  - "actually make it ten feet"
  - "take a picture"
  - "undo"
  - "undo"
  - "move forward one meter"
  - "delete step 1"
  - "that's all"
replies:
  - {turn: 2, match: 'Changed step 1: turn 90° right → turn 90° left\.'}
  - {turn: 4, match: 'Changed step 2: move forward 0\.91 m → move forward 3\.05 m\.'}
  - {turn: 6, match: 'Undone: took out step 3 \(take a photo\)\.'}
  - {turn: 7, match: 'Undone: changed step 2 is back to: move forward 0\.91 m \(instead of: move forward 3\.05 m\)\.'}
  - {turn: 9, match: 'Deleted step 1 \(turn 90° left\)\.'}
program: |
  P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
