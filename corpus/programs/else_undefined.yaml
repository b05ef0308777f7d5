about: 'An if''s else edge to a vertex that does not exist.'
program: else_undefined.ig
tags: [invalid, connected, if]
check:
  errors:
    - {code: connected.undefined, message: 'vertex 1 goes to vertex 7 \(else\), which does not exist', line: 2, column: 40, vertex: 1}
