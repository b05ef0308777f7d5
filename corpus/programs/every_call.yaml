about: Every action and condition of the TurtleBot signature type-checks; every vertex kind appears.
program: every_call.ig
tags: [typing, do, do_until, if, goto, end]
traces:
  - input: [false, true, true, true, true, false]
    ends: terminated
    vertex: 10
    actions: ['Move(1, 0, 0, 0.5, 0.5)', 'Move(1, 0, 0, 0.5, 0.5)', 'Say("hello")', 'Photo()', 'Navigate("kitchen")', 'Face(1.5708)', 'Wait(2)']
