# Utterances for the English -> instruction graph translator (issue 4): category `pronoun`.
# Pronouns and 'there': it / her / them / there name the landmark last mentioned.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: spin until you spot the blue cone then drive to it
    category: pronoun
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 2),
      V(2, do Navigate("blue cone") then 3)
      ::V(3, end)
      ::nil)
  - text: turn left until you see the crate and go to it
    category: pronoun
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("crate") then 2),
      V(2, do Navigate("crate") then 3)
      ::V(3, end)
      ::nil)
  - text: go forward until you see the barista, then go over to her
    category: pronoun
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("barista") then 2),
      V(2, do Navigate("barista") then 3)
      ::V(3, end)
      ::nil)
  - text: if you see the water bottle, go to it. otherwise go to the charging dock.
    category: pronoun
    world: office
    status: complete
    program: |
      P(V(1, if Visible("water bottle") then 2 else 4),
      V(2, do Navigate("water bottle") then 3)
      ::V(3, end)
      ::V(4, do Navigate("charging dock") then 3)
      ::nil)
  - text: turn right until you see the coffee machine, then go to it and take a picture of it
    category: pronoun
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.2618, 0.5, 0.5) until Visible("coffee machine") then 2),
      V(2, do Navigate("coffee machine") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: drive forward until you see the box, then approach it
    category: pronoun
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
      V(2, do Navigate("crate") then 3)
      ::V(3, end)
      ::nil)
  - text: go to the lab. when you get there take a picture.
    category: pronoun
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: if you see the barista, go over to her and say good morning
    category: pronoun
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 4),
      V(2, do Navigate("barista") then 3)
      ::V(3, do Say("good morning") then 4)
      ::V(4, end)
      ::nil)
  - text: go to the charger and wait there for two minutes
    category: pronoun
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("charging dock") then 2),
      V(2, do Wait(120) then 3)
      ::V(3, end)
      ::nil)
  - text: look for the shovel by turning left, and when you find it, go to it
    category: pronoun
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 2),
      V(2, do Navigate("shovel") then 3)
      ::V(3, end)
      ::nil)
  - text: keep turning until you see landmark one, then go to it
    category: pronoun
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("landmark[1]") then 2),
      V(2, do Navigate("landmark[1]") then 3)
      ::V(3, end)
      ::nil)
  - text: go forward until you see the hard hats and take a picture of them
    category: pronoun
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("hard hats") then 2),
      V(2, do LookAt("hard hats") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
