about: 'Speeds outside the TurtleBot''s limits (w at most 3 rad/s, v not negative).'
program: speed_out_of_range.ig
tags: [invalid, typing, move]
check:
  errors:
    - {code: typing.range, message: 'Move''s w must be between 0 and 3 rad/s, not 3\.5', line: 2, column: 35, vertex: 1}
    - {code: typing.range, message: 'Move''s v must be between 0 and 0\.7 m/s, not -0\.1', line: 3, column: 23, vertex: 2}
