# Utterances for the English -> instruction graph translator (issue 4): category `selfcorrection`.
# Self-corrections: the corrected part replaces what it corrects.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: go back two meters, no, one meter
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Move(-1, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn left, sorry, right ninety degrees
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go to the kitchen, or actually the lab
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, end)
      ::nil)
  - text: move forward three feet, I mean four feet
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Move(1.2192, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn right forty five, no wait, thirty degrees
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.5236, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: face north, uh, scratch that, face east
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Face(0) then 2),
      V(2, end)
      ::nil)
  - text: take a picture, actually no, say hello
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Say("hello") then 2),
      V(2, end)
      ::nil)
  - text: go to the crate, I mean the blue cone
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Navigate("blue cone") then 2),
      V(2, end)
      ::nil)
  - text: drive forward two meters and then turn left, no, right
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: wait ten seconds, make that twenty
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Wait(20) then 2),
      V(2, end)
      ::nil)
  - text: go forward five feet, no, five meters
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Move(5, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn left until you see the red cone, no, the blue cone
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 2),
      V(2, end)
      ::nil)
  - text: go to the office or actually no the kitchen
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, end)
      ::nil)
  - text: back up one meter, sorry, half a meter
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Move(-0.5, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: say good morning, no, say good afternoon
    category: selfcorrection
    status: complete
    program: |
      P(V(1, do Say("good afternoon") then 2),
      V(2, end)
      ::nil)
  - text: go to the red code, I mean the red cone
    category: selfcorrection
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("red cone") then 2),
      V(2, end)
      ::nil)
