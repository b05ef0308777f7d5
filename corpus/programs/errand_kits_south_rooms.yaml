about: >-
  First-aid kits in the kitchen, store cupboards 1 and 2 and the print room: the world file has one only
  in the kitchen (first-aid kit 1).
program: errand_kits_south_rooms.ig
tags: [errand, navigate, lookfor, kit, keep, which, hole, say, run]
traces:
  - input: ["yes", "no", "no", "no"]
    ends: terminated
    vertex: 11
    actions:
      - Navigate("kitchen")
      - LookFor("first-aid kit")
      - Navigate("store cupboard 1")
      - LookFor("first-aid kit")
      - Navigate("store cupboard 2")
      - LookFor("first-aid kit")
      - Navigate("print room")
      - LookFor("first-aid kit")
      - Navigate("home")
      - Say("A first-aid kit in kitchen; none in store cupboard 1, store cupboard 2 and print room")
run:
  world: building
  status: terminated
  vertex: 11
  said: ["A first-aid kit in kitchen; none in store cupboard 1, store cupboard 2 and print room"]
  kept:
    "kit/kitchen": "yes"
    "kit/store cupboard 1": "no"
    "kit/store cupboard 2": "no"
    "kit/print room": "no"
  max_time: 1500
