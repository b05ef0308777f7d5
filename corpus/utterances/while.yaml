# Utterances for the English -> instruction graph translator (issue 4): category `while`.
# While C, A: if C then A else next, with A going back to the if.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: while you see the red cone, back up one meter
    category: while
    status: complete
    program: |
      P(V(1, if Visible("red cone") then 2 else 3),
      V(2, do Move(-1, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: as long as you can see the barista, wait five seconds
    category: while
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 3),
      V(2, do Wait(5) then 1)
      ::V(3, end)
      ::nil)
  - text: while the door is closed, wait ten seconds
    category: while
    status: complete
    program: |
      P(V(1, if Asked("is the door closed?") then 2 else 3),
      V(2, do Wait(10) then 1)
      ::V(3, end)
      ::nil)
  - text: while you are within two meters of the barista, back up half a meter
    category: while
    status: complete
    program: |
      P(V(1, if Stop(2, "barista") then 2 else 3),
      V(2, do Move(-0.5, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: while you see the blue cone, take a picture and turn right ninety degrees. after that go to the lab.
    category: while
    status: complete
    program: |
      P(V(1, if Visible("blue cone") then 2 else 4),
      V(2, do Photo() then 3)
      ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 1)
      ::V(4, do Navigate("lab") then 5)
      ::V(5, end)
      ::nil)
  - text: go to the kitchen, and while you see the barista, say hello and wait ten seconds
    category: while
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Visible("barista") then 3 else 5)
      ::V(3, do Say("hello") then 4)
      ::V(4, do Wait(10) then 2)
      ::V(5, end)
      ::nil)
  # -- while not: the body is on the else edge
  - text: while there's nothing in front of you, go forward half a meter
    category: while
    status: complete
    program: |
      P(V(1, if Obstacle(0.5) then 2 else 3),
      V(2, end)
      ::V(3, do Move(0.5, 0, 0, 0.5, 0.5) then 1)
      ::nil)
  - text: while you don't see the crate, turn left twenty degrees
    category: while
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, 0.3491, 0.5, 0.5) then 1)
      ::nil)
  - text: while you're not at the charging dock, go forward one foot
    category: while
    world: office
    status: complete
    program: |
      P(V(1, if Stop(0.5, "charging dock") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0.3048, 0, 0, 0.5, 0.5) then 1)
      ::nil)
  - text: as long as you can't see the shovel, turn right thirty degrees
    category: while
    status: complete
    program: |
      P(V(1, if Visible("shovel") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, -0.5236, 0.5, 0.5) then 1)
      ::nil)
