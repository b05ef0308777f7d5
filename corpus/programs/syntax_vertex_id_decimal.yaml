about: 'Vertex ids are integers; 1.5 is reported as such rather than as a stray character.'
program: syntax_vertex_id_decimal.ig
tags: [invalid, syntax]
check:
  errors:
    - {code: syntax.vertex_id, message: 'vertex ids are non-negative whole numbers, not 1\.5', line: 2, column: 27}
