# Utterances for the English -> instruction graph translator (issue 4): category `end`.
# Stop / that's it / that's all / done: the task ends there. A trailing one is the task's own end; one
# inside a branch is an end vertex of its own.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: go forward two meters and stop
    category: end
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn left, take a picture, and that's it
    category: end
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go to the kitchen and say hello. that's all.
    category: end
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Say("hello") then 3)
      ::V(3, end)
      ::nil)
  - text: drive to the lab and then you're done
    category: end
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, end)
      ::nil)
  - text: take a picture and you're done
    category: end
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: face north, take a photo, and we're done
    category: end
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: say goodbye and that's the end
    category: end
    status: complete
    program: |
      P(V(1, do Say("goodbye") then 2),
      V(2, end)
      ::nil)
  - text: move forward three feet, then stop there
    category: end
    status: complete
    program: |
      P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go to the kitchen. done.
    category: end
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, end)
      ::nil)
  - text: keep going until you hit the wall and then stop
    category: end
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, end)
      ::nil)
  # -- an end inside a branch
  - text: if you see the crate stop, otherwise turn left ninety degrees and take a picture
    category: end
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: if you're next to the barista, stop. otherwise go to the barista.
    category: end
    status: complete
    program: |
      P(V(1, if Stop(0.5, "barista") then 2 else 3),
      V(2, end)
      ::V(3, do Navigate("barista") then 4)
      ::V(4, end)
      ::nil)
  - text: go forward one meter. if there's something in front of you, that's it. otherwise go forward another meter.
    category: end
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, if Obstacle(0.5) then 3 else 4)
      ::V(3, end)
      ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 5)
      ::V(5, end)
      ::nil)
  - text: if the door is closed you're done, otherwise go through the door
    category: end
    status: complete
    program: |
      P(V(1, if Asked("is the door closed?") then 2 else 3),
      V(2, end)
      ::V(3, do Navigate("door") then 4)
      ::V(4, end)
      ::nil)
