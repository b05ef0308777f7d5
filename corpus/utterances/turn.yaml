# Utterances for the English -> instruction graph translator (issue 4): category `turn`.
# Turns: Move(0, 0, dtheta, v, w), counter-clockwise (left) positive, radians.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  # -- left and right, with and without an angle
  - text: turn left
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn right
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn left by ninety degrees
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn right by forty five degrees
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn to your left twenty degrees
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.3491, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: rotate right 30 degrees
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.5236, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn 90 degrees to your left
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: rotate ten degrees to your right
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.1745, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: rotate to the left 180 degrees
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn to the right by sixty degrees
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.0472, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn clockwise ninety degrees
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn counterclockwise forty five degrees
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.7854, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  # -- around, spins, quarter turns
  - text: turn around
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: spin
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 6.2832, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: do a 360
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 6.2832, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: spin to the right
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, -6.2832, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: make a quarter turn to the left
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: do a quarter turn right
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  # -- radians
  - text: turn left 1.57 radians
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.57, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn right half a radian
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.5, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: rotate left two radians
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 2, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  # -- speed
  - text: turn left slowly
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.2, 0.2) then 2),
      V(2, end)
      ::nil)
  - text: turn around slowly
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.2, 0.2) then 2),
      V(2, end)
      ::nil)
  - text: quickly turn right forty five degrees
    category: turn
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.7854, 0.7, 3) then 2),
      V(2, end)
      ::nil)
