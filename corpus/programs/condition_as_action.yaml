about: 'A condition used as an action and an action used as a condition.'
program: condition_as_action.ig
tags: [invalid, typing]
check:
  errors:
    - {code: typing.unknown_action, message: 'Visible is a condition, not an action', line: 2, column: 11, vertex: 1}
    - {code: typing.unknown_condition, message: 'Photo is an action, not a condition', line: 3, column: 23, vertex: 2}
