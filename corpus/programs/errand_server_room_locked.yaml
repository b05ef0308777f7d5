about: >-
  An errand that tries a locked room: the server room's walls are whole and the world says why
  ("the server room is locked, and I can't open doors"); the run ends action_failed at vertex 2, with
  nothing kept. The abstract machine knows no locks, so its trace runs to the end.
program: errand_server_room_locked.ig
tags: [errand, navigate, lookfor, locked, action_failed, keep, hole, say, run]
traces:
  - input: ["no"]
    ends: terminated
    vertex: 6
    actions:
      - Say("I will check the server room for a first-aid kit")
      - Navigate("server room")
      - LookFor("first-aid kit")
      - Navigate("home")
      - 'Say("Server room: no")'
run:
  world: building
  status: action_failed
  vertex: 2
  said: ["I will check the server room for a first-aid kit"]
  kept: {}
  asked: []
  max_time: 1500
