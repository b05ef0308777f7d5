# Utterances for the English -> instruction graph translator (issue 4): category `compass`.
# Compass headings: Face(heading), east 0, north pi/2, west pi, south -pi/2.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  # -- face / turn to a heading
  - text: face north
    category: compass
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, end)
      ::nil)
  - text: face east
    category: compass
    status: complete
    program: |
      P(V(1, do Face(0) then 2),
      V(2, end)
      ::nil)
  - text: face due west
    category: compass
    status: complete
    program: |
      P(V(1, do Face(3.1416) then 2),
      V(2, end)
      ::nil)
  - text: turn and face south
    category: compass
    status: complete
    program: |
      P(V(1, do Face(-1.5708) then 2),
      V(2, end)
      ::nil)
  - text: turn east
    category: compass
    status: complete
    program: |
      P(V(1, do Face(0) then 2),
      V(2, end)
      ::nil)
    note: a compass word after 'turn' is a heading, not a relative turn
  - text: turn toward the west
    category: compass
    status: complete
    program: |
      P(V(1, do Face(3.1416) then 2),
      V(2, end)
      ::nil)
  - text: turn to face the east
    category: compass
    status: complete
    program: |
      P(V(1, do Face(0) then 2),
      V(2, end)
      ::nil)
  - text: face northeast
    category: compass
    status: complete
    program: |
      P(V(1, do Face(0.7854) then 2),
      V(2, end)
      ::nil)
  - text: face south-west
    category: compass
    status: complete
    program: |
      P(V(1, do Face(-2.3562) then 2),
      V(2, end)
      ::nil)
  - text: face north west
    category: compass
    status: complete
    program: |
      P(V(1, do Face(2.3562) then 2),
      V(2, end)
      ::nil)
  - text: face south east
    category: compass
    status: complete
    program: |
      P(V(1, do Face(-0.7854) then 2),
      V(2, end)
      ::nil)
  # -- go a heading: Face, then Move
  - text: go east for three feet
    category: compass
    status: complete
    program: |
      P(V(1, do Face(0) then 2),
      V(2, do Move(0.9144, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: go two meters north
    category: compass
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: head west ten feet
    category: compass
    status: complete
    program: |
      P(V(1, do Face(3.1416) then 2),
      V(2, do Move(3.048, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: move one meter south
    category: compass
    status: complete
    program: |
      P(V(1, do Face(-1.5708) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: go northeast five feet
    category: compass
    status: complete
    program: |
      P(V(1, do Face(0.7854) then 2),
      V(2, do Move(1.524, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: go east until you hit the wall
    category: compass
    status: complete
    program: |
      P(V(1, do Face(0) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: drive north until you see the blue cone
    category: compass
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Visible("blue cone") then 3)
      ::V(3, end)
      ::nil)
  # -- a picture facing a heading
  - text: take a picture facing north
    category: compass
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: face west and take a photo
    category: compass
    status: complete
    program: |
      P(V(1, do Face(3.1416) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: take a photo facing south-east
    category: compass
    status: complete
    program: |
      P(V(1, do Face(-0.7854) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
