# Utterances for the English -> instruction graph translator (issue 4): category `sequence`.
# Sequences: then / and then / after that / next / first ... then / finally / commas / sentences.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: go forward two meters then turn left
    category: sequence
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: go to the kitchen and then say hello
    category: sequence
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Say("hello") then 3)
      ::V(3, end)
      ::nil)
  - text: take a picture, after that turn around
    category: sequence
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: first go to the lab, then take a photo
    category: sequence
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: turn right ninety degrees, go forward three feet, take a picture
    category: sequence
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, do Move(0.9144, 0, 0, 0.5, 0.5) then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: Go to the kitchen. Take a picture. Come back to the hallway.
    category: sequence
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("hallway") then 4)
      ::V(4, end)
      ::nil)
  - text: face east, next go forward five feet, and finally take a picture
    category: sequence
    status: complete
    program: |
      P(V(1, do Face(0) then 2),
      V(2, do Move(1.524, 0, 0, 0.5, 0.5) then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: drive to the red cone and take a photo and then turn around
    category: sequence
    status: complete
    program: |
      P(V(1, do Navigate("red cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
      ::V(4, end)
      ::nil)
  - text: back up a foot, turn left, then say all clear
    category: sequence
    status: complete
    program: |
      P(V(1, do Move(-0.3048, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, do Say("all clear") then 4)
      ::V(4, end)
      ::nil)
  - text: turn left, take a picture, turn left again, take another picture
    category: sequence
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: first face north. second, go forward two meters. third, take a picture.
    category: sequence
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: go to the kitchen, wait ten seconds, then go to the lab
    category: sequence
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Wait(10) then 3)
      ::V(3, do Navigate("lab") then 4)
      ::V(4, end)
      ::nil)
  - text: move forward one meter and turn right and move forward one more meter
    category: sequence
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
      ::V(4, end)
      ::nil)
  - text: go to the coffee machine, then to the barista, then back to the hallway
    category: sequence
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("coffee machine") then 2),
      V(2, do Navigate("barista") then 3)
      ::V(3, do Navigate("hallway") then 4)
      ::V(4, end)
      ::nil)
  - text: say hello then wait five seconds then say goodbye
    category: sequence
    status: complete
    program: |
      P(V(1, do Say("hello") then 2),
      V(2, do Wait(5) then 3)
      ::V(3, do Say("goodbye") then 4)
      ::V(4, end)
      ::nil)
  - text: go through the office door and then go to the water bottle
    category: sequence
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office door") then 2),
      V(2, do Navigate("water bottle") then 3)
      ::V(3, end)
      ::nil)
  - text: Turn around. Next, drive forward four feet. Finally, face south.
    category: sequence
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, do Move(1.2192, 0, 0, 0.5, 0.5) then 3)
      ::V(3, do Face(-1.5708) then 4)
      ::V(4, end)
      ::nil)
