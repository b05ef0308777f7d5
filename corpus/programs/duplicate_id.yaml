about: defined(vs) fails when two vertices share an id; the second is reported, with the first in a note.
program: duplicate_id.ig
tags: [invalid, defined]
check:
  errors:
    - {code: defined.duplicate, message: "vertex 2 is defined twice", line: 4, column: 5, vertex: 2}
