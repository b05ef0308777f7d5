about: 'Valid, but warned about: both edges of the if go to the same vertex.'
program: same_branches.ig
tags: [warning, if, visible]
check:
  warnings:
    - {code: if.same_branches, message: 'both branches of vertex 1 go to vertex 2, so the test decides nothing', line: 2, column: 43, vertex: 1}
traces:
  - input: [false]
    ends: terminated
    vertex: 3
    actions: ['Photo()']
  - input: [true]
    ends: terminated
    vertex: 3
    actions: ['Photo()']
