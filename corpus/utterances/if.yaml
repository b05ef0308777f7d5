# Utterances for the English -> instruction graph translator (issue 4): category `if`.
# If: if / when ... otherwise / else / if not; an if without otherwise falls through to the next step.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  # -- with an otherwise
  - text: if you see the barista say hello, otherwise say nobody is here
    category: if
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 4),
      V(2, do Say("hello") then 3)
      ::V(3, end)
      ::V(4, do Say("nobody is here") then 3)
      ::nil)
  - text: when you see the crate take a photo, otherwise turn left
    category: if
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 4),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::nil)
  - text: if there's something in front of you turn around, else go forward two meters
    category: if
    status: complete
    program: |
      P(V(1, if Obstacle(0.5) then 2 else 4),
      V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::V(3, end)
      ::V(4, do Move(2, 0, 0, 0.5, 0.5) then 3)
      ::nil)
  - text: if you're next to the crate take a picture, if not back up one meter
    category: if
    status: complete
    program: |
      P(V(1, if Stop(0.5, "crate") then 2 else 4),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::V(4, do Move(-1, 0, 0, 0.5, 0.5) then 3)
      ::nil)
  - text: if you find the shovel take a picture, else say no shovel here
    category: if
    status: complete
    program: |
      P(V(1, if Visible("shovel") then 2 else 4),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::V(4, do Say("no shovel here") then 3)
      ::nil)
  - text: if the door is open go through it, otherwise turn around
    category: if
    status: complete
    program: |
      P(V(1, if Asked("is the door open?") then 2 else 4),
      V(2, do Navigate("door") then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::nil)
    note: 'no sensor says whether a door is open: the robot asks'
  - text: if you see the box take a picture, otherwise go to the office
    category: if
    world: office
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 4),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::V(4, do Navigate("office") then 3)
      ::nil)
  # -- without an otherwise: the else edge goes to the next step, or to the end
  - text: if you see the red cone take a picture
    category: if
    status: complete
    program: |
      P(V(1, if Visible("red cone") then 2 else 3),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: if you are within a meter of the barista say hi
    category: if
    status: complete
    program: |
      P(V(1, if Stop(1, "barista") then 2 else 3),
      V(2, do Say("hi") then 3)
      ::V(3, end)
      ::nil)
  - text: if the light is on take a picture
    category: if
    status: complete
    program: |
      P(V(1, if Asked("is the light on?") then 2 else 3),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: if you are at the kitchen say hello
    category: if
    status: complete
    program: |
      P(V(1, if Stop(0.5, "kitchen") then 2 else 3),
      V(2, do Say("hello") then 3)
      ::V(3, end)
      ::nil)
  - text: go to the kitchen. if you see the barista say good morning. after that, come back to the hallway.
    category: if
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Visible("barista") then 3 else 4)
      ::V(3, do Say("good morning") then 4)
      ::V(4, do Navigate("hallway") then 5)
      ::V(5, end)
      ::nil)
  - text: if you see the hard hats take a photo of them. then go to the lab.
    category: if
    status: complete
    program: |
      P(V(1, if Visible("hard hats") then 2 else 4),
      V(2, do LookAt("hard hats") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Navigate("lab") then 5)
      ::V(5, end)
      ::nil)
    note: 'the new sentence ends the if: going to the lab is the next step'
  - text: if you see the barista say hello, otherwise say nobody's here. either way, go back to the hallway.
    category: if
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 5),
      V(2, do Say("hello") then 3)
      ::V(3, do Navigate("hallway") then 4)
      ::V(4, end)
      ::V(5, do Say("nobody's here") then 3)
      ::nil)
  # -- if not / unless: the action is on the else edge
  - text: if you don't see the blue cone turn right ninety degrees
    category: if
    status: complete
    program: |
      P(V(1, if Visible("blue cone") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 2)
      ::nil)
  - text: if you can't see the shovel, say I can't find it
    category: if
    status: complete
    program: |
      P(V(1, if Visible("shovel") then 2 else 3),
      V(2, end)
      ::V(3, do Say("I can't find it") then 2)
      ::nil)
  - text: unless you see the crate, turn left
    category: if
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 2)
      ::nil)
  - text: if the door isn't open, say the door is closed
    category: if
    status: complete
    program: |
      P(V(1, if Asked("is the door open?") then 2 else 3),
      V(2, end)
      ::V(3, do Say("the door is closed") then 2)
      ::nil)
  - text: if there is nothing in front of you go forward one meter
    category: if
    status: complete
    program: |
      P(V(1, if Obstacle(0.5) then 2 else 3),
      V(2, end)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 2)
      ::nil)
