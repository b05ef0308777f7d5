# Utterances for the English -> instruction graph translator (issue 4): category `not_instruction`.
# Not instructions: descriptions, acknowledgements, lists, markers alone, gibberish.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: uh there's like a bunch of cones over here
    category: not_instruction
    status: not_understood
    program: null
  - text: okay
    category: not_instruction
    status: not_understood
    program: null
  - text: 'yes'
    category: not_instruction
    status: not_understood
    program: null
  - text: 'no'
    category: not_instruction
    status: not_understood
    program: null
  - text: cones, a box of cereal, a computer
    category: not_instruction
    status: not_understood
    program: null
  - text: asdf jkl
    category: not_instruction
    status: not_understood
    program: null
  - text: blorp fizzle wug
    category: not_instruction
    status: not_understood
    program: null
  - text: I think I see a shovel in that picture
    category: not_instruction
    status: not_understood
    program: null
  - text: that's a nice picture
    category: not_instruction
    status: not_understood
    program: null
  - text: so what can you see right now
    category: not_instruction
    status: not_understood
    program: null
  - text: thanks a lot robot
    category: not_instruction
    status: not_understood
    program: null
  - text: '<pause 2.3>'
    category: not_instruction
    status: not_understood
    program: null
  - text: '[noise] [noise]'
    category: not_instruction
    status: not_understood
    program: null
  - text: xxx xxx
    category: not_instruction
    status: not_understood
    program: null
  - text: hmm let me think
    category: not_instruction
    status: not_understood
    program: null
  - text: the the the
    category: not_instruction
    status: not_understood
    program: null
  - text: how many doors are in there
    category: not_instruction
    status: not_understood
    program: null
  - text: um <pause 0.9> so
    category: not_instruction
    status: not_understood
    program: null
  - text: nice job
    category: not_instruction
    status: not_understood
    program: null
  - text: there was a red cone next to a crate
    category: not_instruction
    status: not_understood
    program: null
