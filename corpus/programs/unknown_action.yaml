about: 'Unknown actions, with a did-you-mean for a misspelling and none for what is far from every name.'
program: unknown_action.ig
tags: [invalid, typing]
check:
  errors:
    - {code: typing.unknown_action, message: 'unknown action Fly$', line: 2, column: 11, vertex: 1}
    - {code: typing.unknown_action, message: 'unknown action Navigat; did you mean Navigate\?', line: 3, column: 9, vertex: 2}
