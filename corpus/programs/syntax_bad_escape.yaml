about: 'A Windows path in a string: \p is not one of the escapes strings take.'
program: syntax_bad_escape.ig
tags: [invalid, syntax, say]
check:
  errors:
    - {code: syntax.escape, message: 'unknown escape "\\p" in a string \(known: ', line: 2, column: 18}
