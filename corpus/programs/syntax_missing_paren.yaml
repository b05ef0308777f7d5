about: 'A program cut short: the closing parenthesis of P( is missing, reported where the text ends.'
program: syntax_missing_paren.ig
tags: [invalid, syntax]
check:
  errors:
    - {code: syntax, message: 'the program ends too early: expected "\)"', line: 5, column: 1}
