about: 'Navigate("kitchen") goes round the hallway wall and through the kitchen door, then takes a picture.'
program: to_the_kitchen.ig
tags: [navigate, photo, run]
traces:
  - input: []
    ends: terminated
    vertex: 3
    actions: ['Navigate("kitchen")', 'Photo()']
run:
  world: office
  status: terminated
  vertex: 3
  said: []
  photos: 1
  near: {landmark: "kitchen", within: 0.5}
