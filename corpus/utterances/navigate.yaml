# Utterances for the English -> instruction graph translator (issue 4): category `navigate`.
# Navigate(landmark): go to, go through, return to, approach, head to.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  # -- no world: the landmark is the noun phrase, without determiner or possessive
  - text: drive to the kitchen
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, end)
      ::nil)
  - text: go through that doorway
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("doorway") then 2),
      V(2, end)
      ::nil)
  - text: head to the lab
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, end)
      ::nil)
  - text: approach the barista
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("barista") then 2),
      V(2, end)
      ::nil)
  - text: return to the charging station
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("charging station") then 2),
      V(2, end)
      ::nil)
  - text: drive to the hard hats
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("hard hats") then 2),
      V(2, end)
      ::nil)
  - text: go to landmark one
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("landmark[1]") then 2),
      V(2, end)
      ::nil)
  - text: head to landmark 3
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("landmark[3]") then 2),
      V(2, end)
      ::nil)
  - text: go to my desk
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("desk") then 2),
      V(2, end)
      ::nil)
  - text: go over to the water fountain
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("water fountain") then 2),
      V(2, end)
      ::nil)
  - text: return to your charger
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("charger") then 2),
      V(2, end)
      ::nil)
  - text: head to the front desk
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("front desk") then 2),
      V(2, end)
      ::nil)
  - text: go to the Red Cone
    category: navigate
    status: complete
    program: |
      P(V(1, do Navigate("red cone") then 2),
      V(2, end)
      ::nil)
    note: landmark names are lower case
  # -- office world: the world's canonical name, through its aliases
  - text: go to the box
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("crate") then 2),
      V(2, end)
      ::nil)
  - text: head to the spade
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("shovel") then 2),
      V(2, end)
      ::nil)
  - text: go to the red traffic cone
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("red cone") then 2),
      V(2, end)
      ::nil)
  - text: approach the coffee maker
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("coffee machine") then 2),
      V(2, end)
      ::nil)
  - text: go to the charger
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("charging dock") then 2),
      V(2, end)
      ::nil)
  - text: go through the kitchen doorway
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen door") then 2),
      V(2, end)
      ::nil)
  - text: return to the hall
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, end)
      ::nil)
  - text: head to the laboratory
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, end)
      ::nil)
  - text: go to the helmets
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hard hats") then 2),
      V(2, end)
      ::nil)
  - text: go to the person in the kitchen
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("barista") then 2),
      V(2, end)
      ::nil)
  - text: go to the bottle
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("water bottle") then 2),
      V(2, end)
      ::nil)
  - text: go through the office door
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office door") then 2),
      V(2, end)
      ::nil)
  - text: drive to the store room
    category: navigate
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, end)
      ::nil)
    note: a complete translation; that the storeroom has no way in is the run's problem, not the translator's
