about: '"while the door is closed, wait ten seconds, then go to the lab": a loop on Asked with a way out; no warning.'
program: wait_while_asked.ig
tags: [while, asked, wait, navigate, run, run_asked]
traces:
  - input: [true, true, false]
    ends: terminated
    vertex: 4
    actions: ['Wait(10)', 'Wait(10)', 'Navigate("lab")']
  - input: [true, true]
    ends: waiting
    vertex: 1
    actions: ['Wait(10)', 'Wait(10)']
run:
  world: office
  status: terminated
  vertex: 4
  said: []
  near: {landmark: "lab", within: 0.5}
  answers: [true, false]
