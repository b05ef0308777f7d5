# Utterances for the English -> instruction graph translator (issue 4): category `noise`.
# Spoken noise: fillers, politeness, transcript markers, stutters and cut-off words.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  # -- fillers and politeness
  - text: robot take a picture please
    category: noise
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: can you go forward three meters
    category: noise
    status: complete
    program: |
      P(V(1, do Move(3, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: I need you to turn around
    category: noise
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: okay so like go to the kitchen
    category: noise
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, end)
      ::nil)
  - text: so um, uh, take a photo
    category: noise
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: could you please uh snap a picture for me
    category: noise
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: please, um, wait five seconds
    category: noise
    status: complete
    program: |
      P(V(1, do Wait(5) then 2),
      V(2, end)
      ::nil)
  - text: okay robot um I need you to go to the lab and uh take a picture
    category: noise
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: so like, if you see the barista, um, say hello
    category: noise
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 3),
      V(2, do Say("hello") then 3)
      ::V(3, end)
      ::nil)
  - text: yeah so go forward like three feet and then um turn left
    category: noise
    status: complete
    program: |
      P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: I want you to, uh, go to landmark two
    category: noise
    status: complete
    program: |
      P(V(1, do Navigate("landmark[2]") then 2),
      V(2, end)
      ::nil)
  # -- transcript markers
  - text: uh move forward <pause 0.8> two feet
    category: noise
    status: complete
    program: |
      P(V(1, do Move(0.6096, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: '[noise] turn left'
    category: noise
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: '<X: um> face south'
    category: noise
    status: complete
    program: |
      P(V(1, do Face(-1.5708) then 2),
      V(2, end)
      ::nil)
  - text: xxx turn right
    category: noise
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: um <pause 1.2> back up uh one meter
    category: noise
    status: complete
    program: |
      P(V(1, do Move(-1, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: alright so <pause 2.1> face west
    category: noise
    status: complete
    program: |
      P(V(1, do Face(3.1416) then 2),
      V(2, end)
      ::nil)
  - text: turn right um forty <pause 0.3> five degrees
    category: noise
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: xxx xxx take a picture xxx
    category: noise
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: '<X: okay> move to your left uh two feet'
    category: noise
    status: complete
    program: |
      P(V(1, do Move(0, 0.6096, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: uh [noise] drive forward <pause 0.64> until you you see the red cone
    category: noise
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("red cone") then 2),
      V(2, end)
      ::nil)
  - text: uhh can you go to the uh the kitchen door
    category: noise
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen door") then 2),
      V(2, end)
      ::nil)
  # -- stutters, repeated and cut-off words
  - text: go go forward two meters
    category: noise
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: t- turn left
    category: noise
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn to the the left ninety degrees
    category: noise
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: mo- move forward five feet
    category: noise
    status: complete
    program: |
      P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go forward ten f- ten feet
    category: noise
    status: complete
    program: |
      P(V(1, do Move(3.048, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: could you uh could you turn around
    category: noise
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
