about: '"wait 3" is not a vertex content; the error lists what may come there.'
program: syntax_unknown_content.ig
tags: [invalid, syntax]
check:
  errors:
    - {code: syntax, message: 'unexpected wait: expected do, end, goto or if', line: 2, column: 8}
