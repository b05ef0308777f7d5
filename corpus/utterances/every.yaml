# Utterances for the English -> instruction graph translator (issue 4): category `every`.
# Every d look for x: do Move(d, 0, 0, 0.5, 0.5) until Visible(x).
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: every two meters look for the red cone
    category: every
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) until Visible("red cone") then 2),
      V(2, end)
      ::nil)
  - text: every three feet check for the crate
    category: every
    status: complete
    program: |
      P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
      V(2, end)
      ::nil)
  - text: stop every meter and look for the blue cone
    category: every
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("blue cone") then 2),
      V(2, end)
      ::nil)
  - text: look for the barista every half a meter
    category: every
    status: complete
    program: |
      P(V(1, do Move(0.5, 0, 0, 0.5, 0.5) until Visible("barista") then 2),
      V(2, end)
      ::nil)
  - text: go forward and every two meters look for the shovel
    category: every
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) until Visible("shovel") then 2),
      V(2, end)
      ::nil)
    note: '''go forward and every d look for x'' is one step: the every says how far each move goes'
  - text: every ten feet stop and check if you can see the hard hats
    category: every
    status: complete
    program: |
      P(V(1, do Move(3.048, 0, 0, 0.5, 0.5) until Visible("hard hats") then 2),
      V(2, end)
      ::nil)
  - text: every 50 centimeters look for landmark four
    category: every
    status: complete
    program: |
      P(V(1, do Move(0.5, 0, 0, 0.5, 0.5) until Visible("landmark[4]") then 2),
      V(2, end)
      ::nil)
  - text: every yard check whether you can see the box
    category: every
    status: complete
    program: |
      P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) until Visible("box") then 2),
      V(2, end)
      ::nil)
  - text: every five feet, look for the water bottle, and when you see it take a picture
    category: every
    status: complete
    program: |
      P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) until Visible("water bottle") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: every two meters look for the spade, then go to it
    category: every
    world: office
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) until Visible("shovel") then 2),
      V(2, do Navigate("shovel") then 3)
      ::V(3, end)
      ::nil)
