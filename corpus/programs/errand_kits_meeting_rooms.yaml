about: >-
  Every meeting room, nearest first from the start (4, 3, 1, 2), looked round for a first-aid kit: the
  world file puts kits in meeting rooms 1 and 3 and none in 2 and 4.
program: errand_kits_meeting_rooms.ig
tags: [errand, navigate, lookfor, kit, every, keep, which, count, hole, say, run]
traces:
  - input: ["no", "yes", "yes", "no"]
    ends: terminated
    vertex: 12
    actions:
      - Navigate("meeting room 4")
      - LookFor("first-aid kit")
      - Navigate("meeting room 3")
      - LookFor("first-aid kit")
      - Navigate("meeting room 1")
      - LookFor("first-aid kit")
      - Navigate("meeting room 2")
      - LookFor("first-aid kit")
      - Navigate("home")
      - Say("No first-aid kit in meeting room 4 and meeting room 2")
      - Say("2 of the 4 meeting rooms have one")
  - input: ["yes", "yes", "yes", "yes"]
    ends: terminated
    vertex: 12
    actions:
      - Navigate("meeting room 4")
      - LookFor("first-aid kit")
      - Navigate("meeting room 3")
      - LookFor("first-aid kit")
      - Navigate("meeting room 1")
      - LookFor("first-aid kit")
      - Navigate("meeting room 2")
      - LookFor("first-aid kit")
      - Navigate("home")
      - Say("No first-aid kit in none")
      - Say("4 of the 4 meeting rooms have one")
run:
  world: building
  status: terminated
  vertex: 12
  said:
    - "No first-aid kit in meeting room 4 and meeting room 2"
    - "2 of the 4 meeting rooms have one"
  kept:
    "kit/meeting room 4": "no"
    "kit/meeting room 3": "yes"
    "kit/meeting room 1": "yes"
    "kit/meeting room 2": "no"
  asked: []
  max_time: 1500
