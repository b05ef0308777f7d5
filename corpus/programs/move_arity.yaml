about: 'Calls with too few arguments, each with the signature it should have.'
program: move_arity.ig
tags: [invalid, typing, move, say]
check:
  errors:
    - {code: typing.arity, message: 'Move takes 5 arguments \(Move\(dx, dy, dtheta, v, w\)\), not 3', line: 2, column: 11, vertex: 1}
    - {code: typing.arity, message: 'Say takes 1 argument \(Say\(text\)\), not 0', line: 3, column: 9, vertex: 2}
