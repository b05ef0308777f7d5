# Utterances for the English -> instruction graph translator (issue 4): category `goto`.
# Go back to step K / start over / try again: a goto vertex; start over and try again go to step 1.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: go forward one meter, turn left, take a picture, then go back to step one
    category: goto
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, do Photo() then 4)
      ::V(4, goto 1)
      ::nil)
  - text: say hello, go forward two meters, turn around and go back to step two
    category: goto
    status: complete
    program: |
      P(V(1, do Say("hello") then 2),
      V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
      ::V(3, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
      ::V(4, goto 2)
      ::nil)
  - text: go forward two feet, take a picture, and then go back to the first step
    category: goto
    status: complete
    program: |
      P(V(1, do Move(0.6096, 0, 0, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, goto 1)
      ::nil)
  - text: go to the kitchen, then the lab, then the office, then go back to step 2
    category: goto
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Navigate("lab") then 3)
      ::V(3, do Navigate("office") then 4)
      ::V(4, goto 2)
      ::nil)
  - text: take a picture, turn left 90 degrees, and go back to step number one
    category: goto
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, goto 1)
      ::nil)
  - text: drive to the lab, take a photo, go back to the hallway, then start over
    category: goto
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("hallway") then 4)
      ::V(4, goto 1)
      ::nil)
    note: '''go back to the hallway'' is Navigate; ''start over'' is the goto'
  - text: say ready, wait five seconds, and start over
    category: goto
    status: complete
    program: |
      P(V(1, do Say("ready") then 2),
      V(2, do Wait(5) then 3)
      ::V(3, goto 1)
      ::nil)
  - text: go to the kitchen. if you see the barista say good morning, otherwise start over.
    category: goto
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Visible("barista") then 3 else 5)
      ::V(3, do Say("good morning") then 4)
      ::V(4, end)
      ::V(5, goto 1)
      ::nil)
  - text: if you see the crate take a picture, otherwise turn left ninety degrees and try again
    category: goto
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 4),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
      ::V(5, goto 1)
      ::nil)
  - text: if you see the barista, say hello. if not, wait ten seconds and start over.
    category: goto
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 4),
      V(2, do Say("hello") then 3)
      ::V(3, end)
      ::V(4, do Wait(10) then 5)
      ::V(5, goto 1)
      ::nil)
  - text: turn right forty-five degrees. if you see the blue cone, go to it. otherwise go back to step one.
    category: goto
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
      V(2, if Visible("blue cone") then 3 else 5)
      ::V(3, do Navigate("blue cone") then 4)
      ::V(4, end)
      ::V(5, goto 1)
      ::nil)
  - text: move forward one meter. if there's something in front of you, stop. otherwise go back to step one.
    category: goto
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, if Obstacle(0.5) then 3 else 4)
      ::V(3, end)
      ::V(4, goto 1)
      ::nil)
