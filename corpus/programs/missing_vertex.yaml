about: The paper's invalid example - vertex 1 goes to vertex 2, which is not defined.
program: missing_vertex.ig
tags: [seed, invalid, connected]
check:
  errors:
    - {code: connected.undefined, message: "vertex 1 goes to vertex 2 \\(then\\), which does not exist", line: 1, column: 36, vertex: 1}
