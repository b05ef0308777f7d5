# Utterances for the English -> instruction graph translator (issue 4): category `move`.
# Forward, back and sideways moves, in every unit: Move(dx, dy, 0, v, w), metres.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  # -- forward
  - text: drive straight ahead three feet
    category: move
    status: complete
    program: |
      P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move two meters forward
    category: move
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: drive ten feet forward
    category: move
    status: complete
    program: |
      P(V(1, do Move(3.048, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move ahead one metre
    category: move
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go straight for five feet
    category: move
    status: complete
    program: |
      P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move forward a meter
    category: move
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: roll forward eighteen inches
    category: move
    status: complete
    program: |
      P(V(1, do Move(0.4572, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move forward two yards
    category: move
    status: complete
    program: |
      P(V(1, do Move(1.8288, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go forward one yard
    category: move
    status: complete
    program: |
      P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go forward 30 centimeters
    category: move
    status: complete
    program: |
      P(V(1, do Move(0.3, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: drive forward 150 cm
    category: move
    status: complete
    program: |
      P(V(1, do Move(1.5, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move forward 500 millimeters
    category: move
    status: complete
    program: |
      P(V(1, do Move(0.5, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move forward 1.5 m
    category: move
    status: complete
    program: |
      P(V(1, do Move(1.5, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move ahead 3 ft
    category: move
    status: complete
    program: |
      P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go forward 8 in
    category: move
    status: complete
    program: |
      P(V(1, do Move(0.2032, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  # -- back
  - text: back up by two feet
    category: move
    status: complete
    program: |
      P(V(1, do Move(-0.6096, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: reverse half a meter
    category: move
    status: complete
    program: |
      P(V(1, do Move(-0.5, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go backwards one foot
    category: move
    status: complete
    program: |
      P(V(1, do Move(-0.3048, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move back three meters
    category: move
    status: complete
    program: |
      P(V(1, do Move(-3, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go back 4 feet
    category: move
    status: complete
    program: |
      P(V(1, do Move(-1.2192, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
    note: '''go back N'' is a backward move, not a goto'
  - text: drive backward 2 m
    category: move
    status: complete
    program: |
      P(V(1, do Move(-2, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  # -- sideways: left is +dy
  - text: move to your right three feet
    category: move
    status: complete
    program: |
      P(V(1, do Move(0, -0.9144, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move to your left two meters
    category: move
    status: complete
    program: |
      P(V(1, do Move(0, 2, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: slide to the right a foot
    category: move
    status: complete
    program: |
      P(V(1, do Move(0, -0.3048, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: step to your left six inches
    category: move
    status: complete
    program: |
      P(V(1, do Move(0, 0.1524, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move sideways to the left one meter
    category: move
    status: complete
    program: |
      P(V(1, do Move(0, 1, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  # -- speed: slowly is 0.2/0.2, quickly the caps 0.7/3
  - text: go forward slowly two meters
    category: move
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.2, 0.2) then 2),
      V(2, end)
      ::nil)
  - text: quickly drive forward five meters
    category: move
    status: complete
    program: |
      P(V(1, do Move(5, 0, 0, 0.7, 3) then 2),
      V(2, end)
      ::nil)
  - text: back up slowly one foot
    category: move
    status: complete
    program: |
      P(V(1, do Move(-0.3048, 0, 0, 0.2, 0.2) then 2),
      V(2, end)
      ::nil)
  - text: move to your right slowly two feet
    category: move
    status: complete
    program: |
      P(V(1, do Move(0, -0.6096, 0, 0.2, 0.2) then 2),
      V(2, end)
      ::nil)
