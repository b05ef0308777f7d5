# Utterances for the English -> instruction graph translator (issue 4): category `repeat`.
# Repeats are unrolled: 'N times' is N copies in all, 'N more times' and 'again' add copies. 'that' is
# everything said before it.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: turn left ninety degrees. repeat that three times.
    category: repeat
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
      ::V(4, end)
      ::nil)
  - text: go forward one meter and take a picture, do that four times
    category: repeat
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Move(1, 0, 0, 0.5, 0.5) then 6)
      ::V(6, do Photo() then 7)
      ::V(7, do Move(1, 0, 0, 0.5, 0.5) then 8)
      ::V(8, do Photo() then 9)
      ::V(9, end)
      ::nil)
  - text: take a picture, then do that again
    category: repeat
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: move forward two feet. do it two more times.
    category: repeat
    status: complete
    program: |
      P(V(1, do Move(0.6096, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0.6096, 0, 0, 0.5, 0.5) then 3)
      ::V(3, do Move(0.6096, 0, 0, 0.5, 0.5) then 4)
      ::V(4, end)
      ::nil)
  - text: say hello three times
    category: repeat
    status: complete
    program: |
      P(V(1, do Say("hello") then 2),
      V(2, do Say("hello") then 3)
      ::V(3, do Say("hello") then 4)
      ::V(4, end)
      ::nil)
  - text: turn right twice
    category: repeat
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: go forward a meter then turn left, and repeat that four times
    category: repeat
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
      ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
      ::V(5, do Move(1, 0, 0, 0.5, 0.5) then 6)
      ::V(6, do Move(0, 0, 1.5708, 0.5, 0.5) then 7)
      ::V(7, do Move(1, 0, 0, 0.5, 0.5) then 8)
      ::V(8, do Move(0, 0, 1.5708, 0.5, 0.5) then 9)
      ::V(9, end)
      ::nil)
  - text: back up one foot, and do that once more
    category: repeat
    status: complete
    program: |
      P(V(1, do Move(-0.3048, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(-0.3048, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: take a photo, turn left forty five degrees, and repeat that seven more times
    category: repeat
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Move(0, 0, 0.7854, 0.5, 0.5) then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Move(0, 0, 0.7854, 0.5, 0.5) then 5)
      ::V(5, do Photo() then 6)
      ::V(6, do Move(0, 0, 0.7854, 0.5, 0.5) then 7)
      ::V(7, do Photo() then 8)
      ::V(8, do Move(0, 0, 0.7854, 0.5, 0.5) then 9)
      ::V(9, do Photo() then 10)
      ::V(10, do Move(0, 0, 0.7854, 0.5, 0.5) then 11)
      ::V(11, do Photo() then 12)
      ::V(12, do Move(0, 0, 0.7854, 0.5, 0.5) then 13)
      ::V(13, do Photo() then 14)
      ::V(14, do Move(0, 0, 0.7854, 0.5, 0.5) then 15)
      ::V(15, do Photo() then 16)
      ::V(16, do Move(0, 0, 0.7854, 0.5, 0.5) then 17)
      ::V(17, end)
      ::nil)
  - text: wait five seconds and take a picture, repeat that twice
    category: repeat
    status: complete
    program: |
      P(V(1, do Wait(5) then 2),
      V(2, do Photo() then 3)
      ::V(3, do Wait(5) then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: drive to the kitchen and then to the lab, and repeat that twice
    category: repeat
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Navigate("lab") then 3)
      ::V(3, do Navigate("kitchen") then 4)
      ::V(4, do Navigate("lab") then 5)
      ::V(5, end)
      ::nil)
  - text: go forward one meter and if you see the blue cone take a picture. do all of that three times.
    category: repeat
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, if Visible("blue cone") then 3 else 4)
      ::V(3, do Photo() then 4)
      ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 5)
      ::V(5, if Visible("blue cone") then 6 else 7)
      ::V(6, do Photo() then 7)
      ::V(7, do Move(1, 0, 0, 0.5, 0.5) then 8)
      ::V(8, if Visible("blue cone") then 9 else 10)
      ::V(9, do Photo() then 10)
      ::V(10, end)
      ::nil)
    note: each copy's if falls through to the next copy's move
  - text: spin twice
    category: repeat
    status: complete
    program: |
      P(V(1, do Move(0, 0, 6.2832, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 6.2832, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
