about: 'A patrol that ends when "stop" has been said: the word, said 20 s in, is heard at the check after the first trip.'
program: told_in_a_loop.ig
tags: [if, told, navigate, loop, say, run]
traces:
  - input: [false, true]
    ends: terminated
    vertex: 5
    actions: ['Navigate("kitchen")', 'Navigate("lab")', 'Navigate("kitchen")', 'Navigate("lab")', 'Say("patrol over")']
run:
  world: office
  status: terminated
  vertex: 5
  said: ["patrol over"]
  near: {landmark: "lab", within: 0.5}
  tells: [[20.0, "stop"]]
