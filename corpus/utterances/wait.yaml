# Utterances for the English -> instruction graph translator (issue 4): category `wait`.
# Wait(seconds); minutes are 60 seconds.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: wait five seconds
    category: wait
    status: complete
    program: |
      P(V(1, do Wait(5) then 2),
      V(2, end)
      ::nil)
  - text: wait for ten seconds
    category: wait
    status: complete
    program: |
      P(V(1, do Wait(10) then 2),
      V(2, end)
      ::nil)
  - text: wait for one minute
    category: wait
    status: complete
    program: |
      P(V(1, do Wait(60) then 2),
      V(2, end)
      ::nil)
  - text: wait two minutes
    category: wait
    status: complete
    program: |
      P(V(1, do Wait(120) then 2),
      V(2, end)
      ::nil)
  - text: pause for three seconds
    category: wait
    status: complete
    program: |
      P(V(1, do Wait(3) then 2),
      V(2, end)
      ::nil)
  - text: stay there for thirty seconds
    category: wait
    status: complete
    program: |
      P(V(1, do Wait(30) then 2),
      V(2, end)
      ::nil)
  - text: hold still for 20 seconds
    category: wait
    status: complete
    program: |
      P(V(1, do Wait(20) then 2),
      V(2, end)
      ::nil)
  - text: wait for 1.5 minutes
    category: wait
    status: complete
    program: |
      P(V(1, do Wait(90) then 2),
      V(2, end)
      ::nil)
  - text: stay put for ten seconds
    category: wait
    status: complete
    program: |
      P(V(1, do Wait(10) then 2),
      V(2, end)
      ::nil)
  - text: wait 45 secs
    category: wait
    status: complete
    program: |
      P(V(1, do Wait(45) then 2),
      V(2, end)
      ::nil)
  - text: wait fifteen seconds then take a picture
    category: wait
    status: complete
    program: |
      P(V(1, do Wait(15) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go to the kitchen and wait there for a minute
    category: wait
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Wait(60) then 3)
      ::V(3, end)
      ::nil)
