about: Typing against the TurtleBot signature reports all problems at once, with did-you-mean.
program: typing_errors.ig
tags: [invalid, typing]
check:
  errors:
    - {code: typing.unknown_action, message: "unknown action Mvoe; did you mean Move\\?", line: 2, column: 11}
    - {code: typing.range, message: "Move's v must be between 0 and 0.7 m/s, not 0.9", line: 3, column: 23}
    - {code: typing.unknown_condition, message: "unknown condition Visble; did you mean Visible\\?", line: 3, column: 39}
    - {code: typing.unknown_condition, message: "Say is an action, not a condition", line: 4, column: 11}
    - {code: typing.arity, message: "Photo takes 0 arguments", line: 5, column: 11}
    - {code: typing.type, message: "Wait's seconds is a number, not a string", line: 6, column: 16}
