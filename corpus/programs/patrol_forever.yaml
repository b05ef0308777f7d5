about: A loop with no end reachable is valid but warned about; the machine keeps going while inputs last.
program: patrol_forever.ig
tags: [warning, loop, if, do]
check:
  warnings:
    - {code: loop.never_ends, message: "this loop never ends: vertices 1, 2, 3, 4", line: 2, column: 3, vertex: 1}
traces:
  - input: [false, true]
    ends: waiting
    vertex: 3
    actions: ['Navigate("kitchen")', 'Navigate("lab")', 'Navigate("kitchen")', 'Navigate("lab")', 'Photo()', 'Navigate("kitchen")', 'Navigate("lab")']
