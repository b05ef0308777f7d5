# Accuracy floors for tests/test_translate_corpus.py: a category may not fall below its floor.
# Measured with the builder as committed; raise a floor when the builder improves.
floors:
  compass: 0.95   # 20/21
  end: 0.85   # 12/14
  every: 0.30   # 3/10
  goto: 0.66   # 8/12
  holes: 0.96   # 26/27
  if: 1.00   # 19/19
  move: 1.00   # 30/30
  navigate: 0.96   # 25/26
  noise: 1.00   # 28/28
  not_instruction: 0.90   # 18/20
  numbers: 1.00   # 26/26
  photo: 1.00   # 12/12
  pronoun: 0.75   # 9/12
  repeat: 0.92   # 12/13
  say: 0.90   # 10/11
  selfcorrection: 1.00   # 16/16
  sequence: 0.94   # 16/17
  turn: 0.91   # 22/24
  until: 0.95   # 23/24
  wait: 1.00   # 12/12
  while: 0.90   # 9/10
