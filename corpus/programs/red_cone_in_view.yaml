about: 'Visible from the start: the red cone is in view, the crate is hidden by the office wall.'
program: red_cone_in_view.ig
tags: [if, visible, say, run]
traces:
  - input: [true, false]
    ends: terminated
    vertex: 6
    actions: ['Say("I see the red cone")', 'Say("no crate")']
  - input: [false, true]
    ends: terminated
    vertex: 6
    actions: ['Say("I see the crate")']
run:
  world: office
  status: terminated
  vertex: 6
  said: ["I see the red cone", "no crate"]
