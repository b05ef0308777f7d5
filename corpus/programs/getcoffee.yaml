about: The get-coffee program of Benson & Aldrich, verbatim (the seed of the project).
program: getcoffee.ig
tags: [seed, do, do_until, if, end, run]
traces:
  - input: [true, true, true]
    ends: terminated
    vertex: 8
    actions:
      - Move(5, 0, 0, 0.5, 0.5)
      - Move(0, 0, -12.5, 0.2, 0.2)
      - Move(5, 0, 0, 0.5, 0.5)
      - Move(0, 0, -1.57, 0.2, 0.2)
      - Say("Can I get a coffee please?")
  - input: [true, true, false]
    ends: terminated
    vertex: 8
    actions:
      - Move(5, 0, 0, 0.5, 0.5)
      - Move(0, 0, -12.5, 0.2, 0.2)
      - Move(5, 0, 0, 0.5, 0.5)
      - Move(0, 0, -1.57, 0.2, 0.2)
      - Move(0, 0, 0, 0, 0)
  - input: [false, false, true]
    ends: waiting
    vertex: 2
run:
  world: coffee
  status: terminated
  vertex: 8
  said: ["Can I get a coffee please?"]
  photos: 0
  near: {point: [7.7, 4.0], within: 0.3}
