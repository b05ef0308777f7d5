about: >-
  Every meeting room (nearest first: 4, 3, 1, 2) has a whiteboard in the world file, so {which board = no}
  is "none".
program: errand_whiteboards.ig
tags: [errand, navigate, lookfor, whiteboard, every, keep, which, count, hole, say, run]
traces:
  - input: ["yes", "yes", "yes", "yes"]
    ends: terminated
    vertex: 12
run:
  world: building
  status: terminated
  vertex: 12
  said:
    - "4 of 4 meeting rooms have a whiteboard"
    - "Rooms without one: none"
  kept:
    "board/meeting room 4": "yes"
    "board/meeting room 3": "yes"
    "board/meeting room 1": "yes"
    "board/meeting room 2": "yes"
  max_time: 1500
