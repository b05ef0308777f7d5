# Accuracy floors for tests/test_translate_corpus.py: a category may not fall below its floor.
# Measured with the builder as committed; raise a floor when the builder improves.
floors:
  compass: 1.00   # all
  end: 1.00   # all
  every: 1.00   # all
  goto: 1.00   # all
  holes: 1.00   # all
  if: 1.00   # 19/19
  move: 1.00   # 30/30
  navigate: 1.00   # all
  noise: 1.00   # 28/28
  not_instruction: 1.00   # all
  numbers: 1.00   # 26/26
  photo: 1.00   # 12/12
  pronoun: 1.00   # all
  repeat: 1.00   # all
  say: 1.00   # all
  selfcorrection: 1.00   # 16/16
  sequence: 1.00   # all
  turn: 1.00   # all
  until: 1.00   # all
  wait: 1.00   # 12/12
  while: 1.00   # all
  # issue 10: teaching speech (corpus/utterances; the held-out split is benchmarks/heldout_utterances)
  loop_body: 1.00   # all
  sensing: 1.00   # all
  idiom: 0.95
  count: 1.00   # all
  inner_correction: 1.00   # all
  coverage: 0.95
  aimed_photo: 1.00   # all
  find: 1.00   # all
  teaching: 0.95
