# Utterances for the English -> instruction graph translator (issue 4): category `holes`.
# Holes: what is missing or impossible becomes a question, in order; no program.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  # -- how far / which way / how long / what
  - text: move forward
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)how far
  - text: go straight
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)how far
  - text: back up
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)how far
  - text: move over to your right
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)how far
  - text: go north
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)how far
    note: a heading with neither distance nor condition
  - text: take a picture, then move forward
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)how far
  - text: turn left and go forward
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)how far
  - text: turn
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)which way
  - text: turn ninety degrees
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)which way
  - text: move forward and then turn
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)how far
      - (?i)which way
    note: two holes, asked in the order they were said
  - text: wait
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)how long
  - text: wait and then take a picture
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)how long
  - text: say
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)what .*say
  - text: face
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)which (way|direction)
  - text: go forward until
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)until
  # -- unknown landmarks in the office world
  - text: go to the sofa
    category: holes
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I don't know .*sofa
  - text: go to the kitchen and then to the printer
    category: holes
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I don't know .*printer
  - text: turn left until you see the fridge
    category: holes
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I don't know .*fridge
  - text: go forward until you see the printer
    category: holes
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I don't know .*printer
  - text: go to the blu cone
    category: holes
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)did you mean .*blue cone
  - text: go to the coffee mashine
    category: holes
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)did you mean .*coffee machine
  # -- verbs outside the robot's abilities
  - text: dance
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)I can move, turn, face a direction, go to a place, say something, take a picture and wait
  - text: jump
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)I can move, turn, face a direction, go to a place, say something, take a picture and wait
  - text: pick up the box
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't carry things \(I have no arm\)\. I can go there and ask someone for it
  - text: open the door
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)I can move, turn, face a direction, go to a place, say something, take a picture and wait
  - text: turn left and dance
    category: holes
    status: needs_clarification
    program: null
    questions:
      - (?i)I can move, turn, face a direction, go to a place, say something, take a picture and wait
  - text: bring me the water bottle
    category: holes
    world: office
    status: needs_clarification
    program: null
    questions:
      - (?i)I can't carry things \(I have no arm\)\. I can go there and ask someone for it
