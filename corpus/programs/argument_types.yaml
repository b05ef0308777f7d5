about: 'A string for a number and numbers for strings, in an action and in a condition.'
program: argument_types.ig
tags: [invalid, typing]
check:
  errors:
    - {code: typing.type, message: 'Move''s dx is a number, not a string', line: 2, column: 16, vertex: 1}
    - {code: typing.type, message: 'Say''s text is a string, not a number', line: 3, column: 13, vertex: 2}
    - {code: typing.type, message: 'Visible''s landmark is a string, not a number', line: 4, column: 19, vertex: 3}
