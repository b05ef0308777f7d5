# Utterances for the English -> instruction graph translator (issue 4): category `say`.
# Say(text): the person's own words.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: say hello
    category: say
    status: complete
    program: |
      P(V(1, do Say("hello") then 2),
      V(2, end)
      ::nil)
  - text: say good morning everyone
    category: say
    status: complete
    program: |
      P(V(1, do Say("good morning everyone") then 2),
      V(2, end)
      ::nil)
  - text: say excuse me
    category: say
    status: complete
    program: |
      P(V(1, do Say("excuse me") then 2),
      V(2, end)
      ::nil)
  - text: say thank you very much
    category: say
    status: complete
    program: |
      P(V(1, do Say("thank you very much") then 2),
      V(2, end)
      ::nil)
  - text: say hi there
    category: say
    status: complete
    program: |
      P(V(1, do Say("hi there") then 2),
      V(2, end)
      ::nil)
  - text: say the kitchen is clear
    category: say
    status: complete
    program: |
      P(V(1, do Say("the kitchen is clear") then 2),
      V(2, end)
      ::nil)
  - text: say "watch out"
    category: say
    status: complete
    program: |
      P(V(1, do Say("watch out") then 2),
      V(2, end)
      ::nil)
    note: the quotation marks are not part of the words
  - text: say beep beep
    category: say
    status: complete
    program: |
      P(V(1, do Say("beep beep") then 2),
      V(2, end)
      ::nil)
  - text: say goodbye
    category: say
    status: complete
    program: |
      P(V(1, do Say("goodbye") then 2),
      V(2, end)
      ::nil)
  - text: say I found the crate
    category: say
    status: complete
    program: |
      P(V(1, do Say("I found the crate") then 2),
      V(2, end)
      ::nil)
  - text: go to the kitchen and say coffee time
    category: say
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Say("coffee time") then 3)
      ::V(3, end)
      ::nil)
