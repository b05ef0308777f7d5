about: 'connected(p) fails: vertex 3 is defined but no edge leads to it.'
program: unreachable_vertex.ig
tags: [invalid, connected]
check:
  errors:
    - {code: connected.unreachable, message: 'vertex 3 cannot be reached from the start vertex 1', line: 4, column: 3, vertex: 3}
