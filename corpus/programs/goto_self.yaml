about: 'A vertex that goes to itself: valid, warned about as a loop that never ends and does nothing.'
program: goto_self.ig
tags: [warning, loop, goto]
check:
  warnings:
    - {code: loop.never_ends, message: 'this loop never ends: vertex 2 goes back to itself and can never reach an end', line: 3, column: 1, vertex: 2}
    - {code: loop.busy, message: 'this loop does nothing: vertex 2 goes back to itself with no action', line: 3, column: 1, vertex: 2}
