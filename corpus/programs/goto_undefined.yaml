about: 'A goto to a vertex that does not exist, pointed at its target.'
program: goto_undefined.ig
tags: [invalid, connected, goto]
check:
  errors:
    - {code: connected.undefined, message: 'vertex 3 goes to vertex 9 \(goto\), which does not exist', line: 4, column: 13, vertex: 3}
