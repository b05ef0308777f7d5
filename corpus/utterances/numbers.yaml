# Utterances for the English -> instruction graph translator (issue 4): category `numbers`.
# Spoken numbers: words, compounds, fractions, decimals, 'twice', 'N more times'.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: turn left three hundred and sixty degrees
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0, 0, 6.2832, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn a hundred eighty degrees to the right
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0, 0, -3.1416, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn right one hundred and twenty degrees
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0, 0, -2.0944, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn left seventy-five degrees
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.309, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: rotate left two hundred seventy degrees
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0, 0, 4.7124, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: do a one eighty
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn left point five radians
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.5, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go forward two point five meters
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(2.5, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go forward zero point seven five meters
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0.75, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: back up by half a meter
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(-0.5, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move forward a quarter of a meter
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0.25, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move forward one and a half feet
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0.4572, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: drive forward a foot and a half
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0.4572, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go forward a meter and a half
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(1.5, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: drive forward six and a half feet
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(1.9812, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move forward twelve inches
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0.3048, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go forward one hundred inches
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(2.54, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move forward twenty five feet
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(7.62, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go forward one thousand millimeters
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: roll forward 10 ft
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(3.048, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: wait two and a half minutes
    category: numbers
    status: complete
    program: |
      P(V(1, do Wait(150) then 2),
      V(2, end)
      ::nil)
  - text: wait ninety seconds
    category: numbers
    status: complete
    program: |
      P(V(1, do Wait(90) then 2),
      V(2, end)
      ::nil)
  - text: wait a minute and a half
    category: numbers
    status: complete
    program: |
      P(V(1, do Wait(90) then 2),
      V(2, end)
      ::nil)
  - text: turn left twice
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: take a picture, then do that three more times
    category: numbers
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Photo() then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: turn right forty-five degrees three times
    category: numbers
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, -0.7854, 0.5, 0.5) then 3)
      ::V(3, do Move(0, 0, -0.7854, 0.5, 0.5) then 4)
      ::V(4, end)
      ::nil)
