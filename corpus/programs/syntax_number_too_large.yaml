about: '1e999 does not fit a float.'
program: syntax_number_too_large.ig
tags: [invalid, syntax, wait]
check:
  errors:
    - {code: syntax.number, message: 'the number 1e999 is too large', line: 2, column: 16}
