# Utterances for the English -> instruction graph translator (issue 4): category `photo`.
# Photo(): take, send or snap a picture, photo or image; 'send it to me' is the same photo.
# Each case is a dialogue.corpus.UtteranceCase; tests/test_utterance_corpus_data.py checks them.
# Expected programs are canonical text (renumbered 1..n depth-first, printed by print_program) and
# follow the conventions written down above UtteranceCase in dialogue/corpus.py.

cases:
  - text: take a picture
    category: photo
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: snap a photo
    category: photo
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: send me an image
    category: photo
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: take a picture and send it to me
    category: photo
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
    note: 'one photo: sending it is part of taking it'
  - text: take a picture then send it to me
    category: photo
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
    note: 'one photo: sending it is part of taking it'
  - text: snap a pic for me
    category: photo
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: snap a photo of whatever is in front of you
    category: photo
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: send a picture of the doorway
    category: photo
    status: complete
    program: |
      P(V(1, do LookAt("doorway") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: grab a picture of the crate and send it over
    category: photo
    status: complete
    program: |
      P(V(1, do LookAt("crate") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: take an image
    category: photo
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: send a photo over
    category: photo
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: get me a picture of the hallway
    category: photo
    status: complete
    program: |
      P(V(1, do LookAt("hallway") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
