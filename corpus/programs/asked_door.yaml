about: 'Asked: the robot asks whether the door is open; the person answers yes.'
program: asked_door.ig
tags: [if, asked, say, run, run_asked]
traces:
  - input: [true]
    ends: terminated
    vertex: 3
    actions: ['Say("it is open")']
  - input: [false]
    ends: terminated
    vertex: 3
    actions: ['Say("it is closed")']
run:
  world: office
  status: terminated
  vertex: 3
  said: ["it is open"]
  answers: [true]
