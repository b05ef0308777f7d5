about: 'A string with no closing quotation mark on its line.'
program: syntax_unterminated_string.ig
tags: [invalid, syntax, say]
check:
  errors:
    - {code: syntax, message: 'unterminated string \(a string ends with " on the same line\)', line: 2, column: 15}
